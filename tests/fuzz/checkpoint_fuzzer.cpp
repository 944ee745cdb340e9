// Fuzzes the checkpoint reader (agents/checkpoint.cpp, state_archive.cpp, the loops' and agents' load, the
// replay buffer's load, VectorEnv::restore) the way an attacker would: the input is a state.pt, and the
// harness writes a checkpoint directory around it whose meta.yaml carries its correct size and CRC-32C, so
// the bytes reach ivrl's archive parser (agents/archive.cpp) and our loaders. Any input either loads or is an
// ivrl::Error, and a loop that loads trains on for a few steps. The first byte picks the loop: even, DQN on CartPole;
// odd, A2C on CartPole (both with small networks).

#include <stdlib.h>
#include <unistd.h>

#include <torch/torch.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <system_error>

#include "agents/checkpoint.h"
#include "agents/training_loop.h"
#include "core/config.h"
#include "core/crc32c.h"
#include "core/error.h"
#include "core/files.h"
#include "envs/cartpole.h"
#include "tools/presets.h"

namespace {

using namespace ivrl;

// The config the seed checkpoints were written with: the tuned CartPole preset, then the overrides of the
// commands in tests/fuzz/README.md.
agents::TrainConfig seed_config(const std::string& algo) {
  agents::TrainConfig config;
  ConfigSchema schema;
  config.describe(schema);
  config.algo = algo;
  config.env.name = "cartpole";
  tools::load_preset(tools::preset_layers("tuned", algo, "cartpole"), schema);
  load_yaml_string(algo == "dqn"
                       ? "num_envs: 2\ndqn: {mlp_hidden: [8], hidden: 0, buffer_size: 64, learning_starts: 16}\n"
                       : "num_envs: 2\nac: {mlp_hidden: [8], hidden: 0}\n",
                   "fuzz", schema);
  config.apply_algorithm();
  return config;
}

struct Harness {
  std::string dir;
  envs::EnvSpec spec = envs::CartPole().spec();
  agents::TrainConfig dqn = seed_config("dqn");
  agents::TrainConfig a2c = seed_config("a2c");
  std::unique_ptr<agents::TrainingLoop> dqn_loop = agents::make_training_loop(dqn, spec, torch::kCPU);
  std::unique_ptr<agents::TrainingLoop> a2c_loop = agents::make_training_loop(a2c, spec, torch::kCPU);

  Harness() {
    torch::set_num_threads(1);
    std::string base = (std::filesystem::temp_directory_path() / "ivrl-fuzz-checkpoint-XXXXXX").string();
    if (::mkdtemp(base.data()) == nullptr) std::abort();
    dir = base;
  }
  ~Harness() {  // at a normal end (the time limit); a crash keeps it, with the input that crashed
    std::error_code ignored;
    std::filesystem::remove_all(dir, ignored);
  }
  Harness(const Harness&) = delete;
  Harness& operator=(const Harness&) = delete;
};

// A checkpoint that loads must also train on: a few more agent steps from its state (acting, the buffer,
// the updates), where values the loaders let through would index out of bounds, hang or throw.
void train_on(agents::TrainingLoop& loop) {
  const std::int64_t start = loop.steps();
  int boundaries = 0;
  agents::LoopHooks hooks;
  hooks.at_boundary = [&](std::int64_t steps) { return ++boundaries < 2 || steps < start + 64; };
  loop.run(hooks);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static Harness harness;
  if (size == 0) return 0;
  const bool use_dqn = data[0] % 2 == 0;
  const std::string state(reinterpret_cast<const char*>(data + 1), size - 1);
  const agents::TrainConfig& config = use_dqn ? harness.dqn : harness.a2c;
  agents::TrainingLoop& loop = use_dqn ? *harness.dqn_loop : *harness.a2c_loop;

  agents::CheckpointMeta meta;
  meta.version = "fuzz";
  meta.algo = config.algo;
  meta.set_spec(harness.spec);
  meta.state_bytes = static_cast<std::int64_t>(state.size());
  meta.state_crc32c = crc32c(state);
  const std::string config_yaml = "algo: \"" + config.algo + "\"\n";
  meta.config_bytes = static_cast<std::int64_t>(config_yaml.size());
  meta.config_crc32c = crc32c(config_yaml);
  ConfigSchema schema;
  meta.describe(schema);
  write_file_atomic(harness.dir + "/state.pt", state);
  write_file_atomic(harness.dir + "/config.yaml", config_yaml);
  write_file_atomic(harness.dir + "/meta.yaml", to_yaml(schema));
  try {
    agents::load_checkpoint(harness.dir, loop, config.algo, harness.spec);
    train_on(loop);
  } catch (const Error&) {
    return 0;
  }
  return 0;
}

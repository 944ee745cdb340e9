// ivrl-train: resolves the config from its flags (defaults < preset < --config < flags < --set), checks it
// (settings that apply, the scenario, the memory the run needs) and hands it to agents::Trainer, which writes
// the run directory: config.yaml, progress.csv, events.out.tfevents.*, checkpoints/{latest,best}, model.pt and
// eval.json. Rerunning the same command with the same --run-dir resumes from checkpoints/latest; SIGINT/SIGTERM
// finish the current update, write latest and exit 130.

#include <fmt/format.h>
#include <torch/types.h>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "agents/run_memory.h"
#include "agents/train_config.h"
#include "agents/trainer.h"
#include "core/config.h"
#include "core/memory.h"
#include "core/signals.h"
#include "envs/registry.h"
#include "networks/device.h"
#include "tools/cli.h"
#include "tools/openmp_policy.h"
#include "tools/train_flags.h"

namespace {

using namespace ivrl;

struct RunFlags {
  std::string run_dir, stop_at;
};

int train(const tools::TrainFlags& flags, const RunFlags& run) {
  agents::TrainConfig config;
  ConfigSchema schema;
  config.describe(schema);
  flags.resolve(config, schema);
  std::int64_t stop_at = 0;
  if (!run.stop_at.empty()) {
    ConfigSchema stop_schema;
    stop_schema.add("stop_at", &stop_at, "agent steps after which this session stops").min(1);
    set_field(stop_schema, "stop_at", run.stop_at, "--stop-at " + run.stop_at);
  }

  // Everything the flags name is validated before the run directory is claimed.
  const torch::Device device = networks::resolve_device(config.device);
  networks::configure_torch(config.torch_threads);
  config.env.scenario_text = envs::scenario_text_of(config.env);  // the scenario file is read once, here
  envs::EnvSpec spec = envs::make_env_factory(config.env)(0)->spec();
  agents::check_run_memory(config, spec, available_memory_bytes());
  agents::TrainSession session;
  session.config_yaml = to_yaml(schema);
  session.run_path =
      run.run_dir.empty() ? fmt::format("runs/{}-{}-seed{}", config.algo, spec.name, config.seed) : run.run_dir;
  session.config = std::move(config);
  session.spec = std::move(spec);
  session.device = device;
  session.stop_at = stop_at;
  agents::Trainer trainer(std::move(session));
  return trainer.run() == agents::TrainOutcome::kInterrupted ? kExitInterrupted : kExitSuccess;
}

}  // namespace

int main(int argc, char** argv) {
  ivrl::tools::choose_openmp_wait_policy(argv);
  return ivrl::tools::run_tool("ivrl-train", [&] {
    CLI::App app("ivrl-train: train an agent and write its run directory (rerun to resume)", "ivrl-train");
    tools::TrainFlags flags;
    RunFlags run;
    flags.add_to(app, "total agent steps of the run (a rerun may raise it)");
    app.add_option("--run-dir", run.run_dir, "run directory (default runs/ALGO-ENV-seedS); an existing one resumes");
    app.add_option("--stop-at", run.stop_at, "stop this session after N agent steps, writing latest (rerun to go on)");
    if (const int code = ivrl::tools::parse_command_line(app, argc, argv); code >= 0) return code;
    flags.preset_named = app.count("--preset") > 0;
    return train(flags, run);
  });
}

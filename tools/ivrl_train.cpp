// ivrl-train: resolves the config from its flags (defaults < preset < --config < flags < --set), checks it
// (settings that apply, the scenario, the memory the run needs) and hands it to agents::Trainer, which writes
// the run directory: config.yaml, progress.csv, events.out.tfevents.*, checkpoints/{latest,best}, model.pt and
// eval.json. Rerunning the same command with the same --run-dir resumes from checkpoints/latest; SIGINT/SIGTERM
// finish the current update, write latest and exit 130. Data-parallel: `--nproc N` starts N ranks of itself on
// this machine (core/rank_launcher.h); a process that finds WORLD_SIZE > 1 in its environment (from --nproc,
// torchrun or a Slurm wrapper) joins that world (agents/distributed.h) and trains as one of its ranks.

#include <fmt/format.h>
#include <torch/types.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "agents/distributed.h"
#include "agents/run_memory.h"
#include "agents/train_config.h"
#include "agents/trainer.h"
#include "core/config.h"
#include "core/memory.h"
#include "core/rank_launcher.h"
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
  std::string nproc;                  ///< ranks to start on this machine (empty: none, join WORLD_SIZE's world)
  std::string dist_backend = "auto";  ///< gloo, nccl or auto
  std::string dist_timeout = "300";   ///< seconds for the rendezvous and each collective
};

// This program's command line without --nproc and its value: what each rank runs.
std::vector<std::string> rank_command_line(int argc, char** argv) {
  std::error_code error;
  const std::string self = std::filesystem::read_symlink("/proc/self/exe", error).string();
  std::vector<std::string> args = {error || self.empty() ? std::string("/proc/self/exe") : self};
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--nproc") == 0) {
      ++i;
      continue;
    }
    if (std::strncmp(argv[i], "--nproc=", 8) == 0) continue;
    args.emplace_back(argv[i]);
  }
  return args;
}

// The flags' world settings, checked (ConfigError / UsageError naming the flag).
struct WorldFlags {
  int nproc = 0;
  double timeout_s = 300;
  agents::DistBackend backend = agents::DistBackend::kGloo;
};

WorldFlags world_flags(const RunFlags& run, const torch::Device& device) {
  WorldFlags world;
  ConfigSchema schema;
  schema.add("nproc", &world.nproc, "ranks started on this machine").min(1).max(256);
  schema.add("dist_timeout", &world.timeout_s, "seconds for the rendezvous and each collective").min(1).max(86400);
  if (!run.nproc.empty()) set_field(schema, "nproc", run.nproc, "--nproc " + run.nproc);
  set_field(schema, "dist_timeout", run.dist_timeout, "--dist-timeout " + run.dist_timeout);
  world.backend = agents::choose_backend(run.dist_backend, device.is_cuda());
  return world;
}

// The ranks that share this machine's memory: --nproc's N (rank 0 among them), else this process's world
// place (torchrun's LOCAL_WORLD_SIZE; rank 0 is here when this machine's first rank is rank 0).
agents::MachineShare machine_share(const WorldFlags& world, const agents::WorldPlace& place) {
  agents::MachineShare share;
  if (world.nproc > 0) {
    share.world_size = world.nproc;
    share.ranks_here = world.nproc;
    return share;
  }
  share.world_size = place.world_size;
  share.ranks_here = place.local_world_size;
  share.rank0_here = place.rank - place.local_rank == 0;
  return share;
}

int train(const tools::TrainFlags& flags, const RunFlags& run, const std::vector<std::string>& rank_argv, char** argv) {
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

  // Everything the flags name is validated before the run directory is claimed (and before ranks start).
  const agents::WorldPlace place = agents::world_place_from([](const char* name) { return std::getenv(name); });
  const torch::Device device = networks::device_for_rank(networks::resolve_device(config.device), place.local_rank);
  networks::make_current(device);
  const WorldFlags world = world_flags(run, device);
  networks::configure_torch(config.torch_threads);
  config.env.scenario_text = envs::scenario_text_of(config.env);  // the scenario file is read once, here
  envs::EnvSpec spec = envs::make_env_factory(config.env)(0)->spec();
  // The ranks of this machine share its memory: --nproc's (rank 0 among them), or torchrun's LOCAL_WORLD_SIZE.
  agents::check_run_memory(config, spec, available_memory_bytes(), machine_share(world, place));
  agents::TrainSession session;
  session.config_yaml = to_yaml(schema);
  session.run_path =
      run.run_dir.empty() ? fmt::format("runs/{}-{}-seed{}", config.algo, spec.name, config.seed) : run.run_dir;
  session.config = std::move(config);
  session.spec = std::move(spec);
  session.device = device;
  session.stop_at = stop_at;
  if (world.nproc > 0) {
    if (place.world_size > 1) {
      throw UsageError(
          fmt::format("--nproc {}: this process is already rank {} of a world of {} (WORLD_SIZE is set); "
                      "drop --nproc or unset WORLD_SIZE",
                      world.nproc, place.rank, place.world_size));
    }
    RankLaunch launch;
    launch.argv = rank_argv;
    launch.nproc = world.nproc;
    if (const char* port = std::getenv("MASTER_PORT")) launch.master_port = agents::master_port_from(port);
    // Ranks share this machine's cores: OpenMP threads that spin at barriers would take each other's.
    if (std::getenv("OMP_WAIT_POLICY") == nullptr && world.nproc > 1)
      launch.env.emplace_back("OMP_WAIT_POLICY", "PASSIVE");
    return launch_ranks(launch);
  }
  // Only a run that will train measures the load (0.1 s) and may re-execute itself to wait passively: bad
  // input is refused by the first process, without a second start of LibTorch. Nothing is claimed yet.
  tools::choose_openmp_wait_policy(argv);
  std::unique_ptr<agents::ProcessGroup> group;
  if (place.world_size > 1) {
    agents::ProcessGroupOptions options;
    options.timeout = std::chrono::milliseconds(static_cast<std::int64_t>(world.timeout_s * 1000));
    options.backend = world.backend;
    group = std::make_unique<agents::ProcessGroup>(place, options);
    session.group = group.get();
  }
  agents::Trainer trainer(std::move(session));
  return trainer.run() == agents::TrainOutcome::kInterrupted ? kExitInterrupted : kExitSuccess;
}

}  // namespace

int main(int argc, char** argv) {
  return ivrl::tools::run_tool("ivrl-train", [&] {
    CLI::App app("ivrl-train: train an agent and write its run directory (rerun to resume)", "ivrl-train");
    tools::TrainFlags flags;
    RunFlags run;
    flags.add_to(app, "total agent steps of the run (a rerun may raise it)");
    app.add_option("--run-dir", run.run_dir, "run directory (default runs/ALGO-ENV-seedS); an existing one resumes");
    app.add_option("--stop-at", run.stop_at,
                   "stop this session once the run has N agent steps in all, writing latest (rerun to go on)");
    app.add_option("--nproc", run.nproc, "start N data-parallel ranks on this machine (as torchrun; see README)");
    app.add_option("--dist-backend", run.dist_backend, "ranks' collectives: gloo, nccl or auto (default)");
    app.add_option("--dist-timeout", run.dist_timeout, "seconds a rank waits for the others (default 300)");
    if (const int code = ivrl::tools::parse_command_line(app, argc, argv); code >= 0) return code;
    flags.preset_named = app.count("--preset") > 0;
    return train(flags, run, rank_command_line(argc, argv), argv);
  });
}

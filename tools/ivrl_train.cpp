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
#include "tools/presets.h"

namespace {

using namespace ivrl;

struct TrainFlags {
  std::string algo, env, preset = "tuned", config, steps, seed, num_envs, device, run_dir, stop_at;
  std::vector<std::string> sets;
};

/// Loads the preset for (algo, env): a named preset must exist; the default "tuned" may be absent.
void apply_preset(ConfigSchema& schema, const TrainFlags& flags, bool preset_named) {
  const std::vector<tools::PresetLayer> layers = tools::preset_layers(flags.preset, flags.algo, flags.env);
  if (!layers.empty()) {
    tools::load_preset(layers, schema);
    return;
  }
  if (!preset_named) return;
  const std::vector<std::string> names = tools::presets_for(flags.algo, flags.env);
  throw UsageError(fmt::format("--preset {}: none shipped for --algo {} --env {}; available: {}", flags.preset,
                               flags.algo, flags.env,
                               names.empty() ? "none (defaults apply)" : fmt::format("{}", fmt::join(names, ", "))));
}

int train(const TrainFlags& flags, bool preset_named) {
  agents::TrainConfig config;
  ConfigSchema schema;
  config.describe(schema);
  tools::apply_flag(schema, "algo", "--algo", flags.algo);
  tools::apply_flag(schema, "env.name", "--env", flags.env);
  apply_preset(schema, flags, preset_named);
  forget_assignments(schema);  // from here on, what is set is the user's
  if (!flags.config.empty()) load_yaml_file(flags.config, schema);
  tools::apply_flag(schema, "steps", "--steps", flags.steps);
  tools::apply_flag(schema, "seed", "--seed", flags.seed);
  tools::apply_flag(schema, "num_envs", "--num-envs", flags.num_envs);
  tools::apply_flag(schema, "device", "--device", flags.device);
  for (const std::string& assignment : flags.sets) apply_override(schema, assignment);
  config.apply_algorithm();
  agents::check_settings_apply(config, schema);
  std::int64_t stop_at = 0;
  if (!flags.stop_at.empty()) {
    ConfigSchema stop_schema;
    stop_schema.add("stop_at", &stop_at, "agent steps after which this session stops").min(1);
    set_field(stop_schema, "stop_at", flags.stop_at, "--stop-at " + flags.stop_at);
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
      flags.run_dir.empty() ? fmt::format("runs/{}-{}-seed{}", config.algo, spec.name, config.seed) : flags.run_dir;
  session.config = std::move(config);
  session.spec = std::move(spec);
  session.device = device;
  session.stop_at = stop_at;
  agents::Trainer trainer(std::move(session));
  return trainer.run() == agents::TrainOutcome::kInterrupted ? kExitInterrupted : kExitSuccess;
}

}  // namespace

int main(int argc, char** argv) {
  return ivrl::tools::run_tool("ivrl-train", [&] {
    CLI::App app("ivrl-train: train an agent and write its run directory (rerun to resume)", "ivrl-train");
    TrainFlags flags;
    app.add_option("--algo", flags.algo, "dqn, double-dqn, dueling-dqn, iv-dqn, a2c, ppo, iv-a2c, iv-ppo")->required();
    app.add_option("--env", flags.env,
                   "cartpole, lure, defend_the_center, defend_the_line, deadly_corridor, arena, or a "
                   "scenario .yaml")
        ->required();
    app.add_option("--preset", flags.preset, "shipped settings for (algo, env): tuned (default) or paper");
    app.add_option("--config", flags.config, "YAML overlaid on the preset");
    app.add_option("--steps", flags.steps, "total agent steps of the run (a rerun may raise it)");
    app.add_option("--seed", flags.seed, "run seed");
    app.add_option("--num-envs", flags.num_envs, "envs stepped together");
    app.add_option("--device", flags.device, "cpu, cuda or auto");
    app.add_option("--run-dir", flags.run_dir, "run directory (default runs/ALGO-ENV-seedS); an existing one resumes");
    app.add_option("--stop-at", flags.stop_at,
                   "stop this session after N agent steps, writing latest (rerun to go on)");
    app.add_option("--set", flags.sets, "key=value override, applied last (repeatable)");
    if (const int code = ivrl::tools::parse_command_line(app, argc, argv); code >= 0) return code;
    return train(flags, app.count("--preset") > 0);
  });
}

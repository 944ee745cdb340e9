// ivrl-train: trains an agent (DESIGN.md's command line) and writes the run directory: config.yaml,
// progress.csv, model.pt and eval.json. Config resolution: defaults < preset < --config < flags < --set.

#include <fmt/format.h>
#include <torch/torch.h>

#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "agents/actor_critic_training.h"
#include "agents/dqn_training.h"
#include "core/config.h"
#include "core/csv_writer.h"
#include "core/files.h"
#include "core/json_writer.h"
#include "core/progress.h"
#include "core/run_dir.h"
#include "networks/device.h"
#include "tools/cli.h"
#include "tools/presets.h"

namespace {

using namespace ivrl;

struct TrainFlags {
  std::string algo, env, preset = "tuned", config, steps, seed, num_envs, device, run_dir;
  std::vector<std::string> sets;
};

/// Loads the preset for (algo, env): a named preset must exist; the default "tuned" may be absent.
void apply_preset(ConfigSchema& schema, const TrainFlags& flags, bool preset_named) {
  const auto text = tools::preset_text(flags.preset, flags.algo, flags.env);
  if (text) {
    load_yaml_string(*text, "tools/presets/" + flags.preset + "__" + flags.algo + "__" + flags.env + ".yaml", schema);
    return;
  }
  if (!preset_named) return;
  const std::vector<std::string> names = tools::presets_for(flags.algo, flags.env);
  throw UsageError(fmt::format("--preset {}: none shipped for --algo {} --env {}; available: {}", flags.preset,
                               flags.algo, flags.env,
                               names.empty() ? "none (defaults apply)" : fmt::format("{}", fmt::join(names, ", "))));
}

std::vector<std::string> progress_columns(const envs::EnvSpec& spec, const std::vector<std::string>& metrics) {
  std::vector<std::string> columns = {
      "env_steps", "frames", "episodes", "score_mean", "innate_return_mean", "episode_tics_mean", "agent_steps_per_s"};
  columns.insert(columns.end(), metrics.begin(), metrics.end());
  for (const std::string& name : spec.utility_names()) columns.push_back("needs_" + name);
  return columns;
}

/// The progress.csv values of `row`, in progress_columns' order.
std::vector<double> progress_values(const agents::ProgressRow& row) {
  std::vector<double> values = {static_cast<double>(row.env_steps),
                                static_cast<double>(row.frames),
                                static_cast<double>(row.episodes),
                                row.score_mean,
                                row.innate_return_mean,
                                row.episode_tics_mean,
                                row.agent_steps_per_s};
  values.insert(values.end(), row.metrics.begin(), row.metrics.end());
  values.insert(values.end(), row.needs.begin(), row.needs.end());
  return values;
}

/// One algorithm family behind one interface: train, save, evaluate greedily.
struct Trainer {
  std::vector<std::string> metrics;
  std::function<agents::TrainResult(const std::function<void(const agents::ProgressRow&)>&)> train;
  std::function<void(const std::string&)> save;
  std::function<envs::EpisodeLog(int episodes)> evaluate;
};

Trainer make_trainer(const agents::TrainConfig& config, const envs::EnvSpec& spec, torch::Device device) {
  if (agents::is_dqn_family(config.algo)) {
    auto agent = std::make_shared<agents::DqnAgent>(spec, config.dqn, device, config.seed);
    return Trainer{
        agents::dqn_metric_names(),
        [agent, &config](const auto& log) { return agents::train_dqn(config, *agent, log); },
        [agent](const std::string& path) { agent->save(path); },
        [agent, &config](int episodes) { return agents::evaluate(*agent, config.env, episodes, 0.0, config.seed); }};
  }
  auto agent = std::make_shared<agents::ActorCriticAgent>(spec, config.ac, device, config.seed);
  return Trainer{agents::actor_critic_metric_names(),
                 [agent, &config](const auto& log) { return agents::train_actor_critic(config, *agent, log); },
                 [agent](const std::string& path) { agent->save(path); },
                 [agent, &config](int episodes) {
                   return agents::evaluate(*agent, config.env, episodes, /*greedy=*/true, config.seed);
                 }};
}

int train(const TrainFlags& flags, bool preset_named) {
  agents::TrainConfig config;
  ConfigSchema schema;
  config.describe(schema);
  tools::apply_flag(schema, "algo", "--algo", flags.algo);
  tools::apply_flag(schema, "env.name", "--env", flags.env);
  apply_preset(schema, flags, preset_named);
  if (!flags.config.empty()) load_yaml_file(flags.config, schema);
  tools::apply_flag(schema, "steps", "--steps", flags.steps);
  tools::apply_flag(schema, "seed", "--seed", flags.seed);
  tools::apply_flag(schema, "num_envs", "--num-envs", flags.num_envs);
  tools::apply_flag(schema, "device", "--device", flags.device);
  for (const std::string& assignment : flags.sets) apply_override(schema, assignment);
  config.apply_algorithm();

  // Everything is validated and built before the run directory is touched.
  const torch::Device device = networks::resolve_device(config.device);
  networks::configure_torch(config.torch_threads);
  const auto probe = envs::make_env_factory(config.env)(0);
  const envs::EnvSpec spec = probe->spec();
  Trainer trainer = make_trainer(config, spec, device);
  const std::string run_path =
      flags.run_dir.empty() ? fmt::format("runs/{}-{}-seed{}", config.algo, spec.name, config.seed) : flags.run_dir;
  if (std::filesystem::exists(std::filesystem::path(run_path) / "config.yaml")) {
    throw UsageError(
        fmt::format("--run-dir {}: already holds a run; resuming arrives with checkpoints, so choose a "
                    "new --run-dir",
                    run_path));
  }
  fmt::print(stderr, "ivrl-train: {} on {} ({} actions, {} utilities), device {}{}, {} agent steps -> {}\n",
             config.algo, spec.name, spec.num_actions, spec.num_utilities(), device.str(),
             config.device == "auto" ? " (auto)" : "", format_count(config.steps), run_path);

  const RunDir run = RunDir::open(run_path);
  write_file_atomic(run.config_path(), to_yaml(schema));
  CsvWriter csv(run.progress_path(), progress_columns(spec, trainer.metrics));
  ProgressLine progress(stderr, ProgressOptions{config.steps, 0, is_terminal(stderr), 0.1, 10.0});
  std::optional<double> last_score;
  const agents::TrainResult result = trainer.train([&](const agents::ProgressRow& row) {
    csv.write_row(progress_values(row));
    if (row.episodes > 0) last_score = row.score_mean;
    progress.update(ProgressSnapshot{row.env_steps, row.frames, last_score});
  });
  progress.finish(ProgressSnapshot{result.steps, result.steps * spec.frame_skip, last_score});
  const std::string model_tmp = run.file("model.pt.tmp");
  trainer.save(model_tmp);
  std::filesystem::rename(model_tmp, run.file("model.pt"));

  JsonObject json;
  json.add("algo", config.algo).add("env", spec.name).add("steps", static_cast<double>(result.steps));
  json.add("train_seconds", result.seconds);
  if (config.eval_episodes > 0) {
    const envs::EpisodeLog eval = trainer.evaluate(config.eval_episodes);
    for (const envs::MetricSummary& m : eval.summarize())
      json.add(m.name + "_mean", m.mean).add(m.name + "_std", m.std);
    json.add("episodes", static_cast<double>(eval.size()));
    if (eval.size() < static_cast<std::size_t>(config.eval_episodes)) {
      fmt::print("greedy evaluation: only {} of {} episodes ended within the step cap\n", eval.size(),
                 config.eval_episodes);
    }
    fmt::print("greedy evaluation over {} episodes: score {:.2f} +- {:.2f}\n", eval.size(), eval.summarize()[0].mean,
               eval.summarize()[0].std);
  }
  json.write(run.file("eval.json"));
  fmt::print("results: {}/ (config.yaml, progress.csv, model.pt, eval.json)\n", run.path());
  return kExitSuccess;
}

}  // namespace

int main(int argc, char** argv) {
  return ivrl::tools::run_tool("ivrl-train", [&] {
    CLI::App app("ivrl-train: train an agent and write its run directory", "ivrl-train");
    TrainFlags flags;
    app.add_option("--algo", flags.algo, "dqn, double-dqn, dueling-dqn, iv-dqn, a2c, ppo, iv-a2c, iv-ppo")->required();
    app.add_option("--env", flags.env,
                   "cartpole, defend_the_center, defend_the_line, deadly_corridor, arena, or a "
                   "scenario .yaml")
        ->required();
    app.add_option("--preset", flags.preset, "shipped settings for (algo, env): tuned (default) or paper");
    app.add_option("--config", flags.config, "YAML overlaid on the preset");
    app.add_option("--steps", flags.steps, "total agent steps");
    app.add_option("--seed", flags.seed, "run seed");
    app.add_option("--num-envs", flags.num_envs, "envs stepped together");
    app.add_option("--device", flags.device, "cpu, cuda or auto");
    app.add_option("--run-dir", flags.run_dir, "run directory (default runs/ALGO-ENV-seedS)");
    app.add_option("--set", flags.sets, "key=value override, applied last (repeatable)");
    if (const int code = ivrl::tools::parse_command_line(app, argc, argv); code >= 0) return code;
    return train(flags, app.count("--preset") > 0);
  });
}

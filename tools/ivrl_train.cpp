// ivrl-train: trains an agent (DESIGN.md's command line) and writes the run directory: config.yaml,
// progress.csv, events.out.tfevents.*, checkpoints/{latest,best}, model.pt and eval.json. Config resolution:
// defaults < preset < --config < flags < --set. Rerunning the same command with the same --run-dir resumes
// from checkpoints/latest; SIGINT/SIGTERM finish the current update, write latest and exit 130.

#include <fmt/format.h>
#include <torch/torch.h>

#include <filesystem>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "agents/checkpoint.h"
#include "agents/run_memory.h"
#include "agents/training_loop.h"
#include "core/config.h"
#include "core/csv_reader.h"
#include "core/csv_writer.h"
#include "core/files.h"
#include "core/json_writer.h"
#include "core/memory.h"
#include "core/progress.h"
#include "core/run_dir.h"
#include "core/signals.h"
#include "core/tfevents.h"
#include "core/version.h"
#include "envs/game/scenario.h"
#include "networks/device.h"
#include "tools/cli.h"
#include "tools/presets.h"

namespace {

using namespace ivrl;
namespace fs = std::filesystem;

struct TrainFlags {
  std::string algo, env, preset = "tuned", config, steps, seed, num_envs, device, run_dir, stop_at;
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

/// The lines of a config as plain YAML (no doc comments, so rewording a doc line changes nothing), without
/// the top-level steps (the total may change between sessions).
std::vector<std::string> comparable_lines(const std::string& yaml, const std::string& source) {
  agents::TrainConfig config;
  ConfigSchema schema;
  config.describe(schema);
  load_yaml_string(yaml, source, schema);
  std::vector<std::string> lines;
  std::istringstream in(to_plain_yaml(schema));
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("steps:", 0) != 0) lines.push_back(line);
  }
  return lines;
}

/// Throws UsageError naming the first setting in which `now` differs from the run's stored config.
void check_same_run(const RunDir& run, const std::string& now) {
  const std::vector<std::string> a =
      comparable_lines(read_file(run.config_path(), kMaxConfigFileBytes), run.config_path());
  const std::vector<std::string> b = comparable_lines(now, "the resolved config");
  for (std::size_t i = 0; i < std::max(a.size(), b.size()); ++i) {
    const std::string was = i < a.size() ? a[i] : "";
    const std::string is = i < b.size() ? b[i] : "";
    if (was != is) {
      throw UsageError(
          fmt::format("--run-dir {}: holds a run with another config (stored '{}', now '{}'); rerun "
                      "with its settings to resume, or choose a new --run-dir",
                      run.path(), was, is));
    }
  }
}

/// Keeps progress.csv's header and the rows up to `steps` (those after the checkpoint come again).
void truncate_progress(const std::string& path, std::int64_t steps) {
  if (!fs::exists(path)) return;
  const std::string text = read_file(path);
  const CsvTable table = parse_csv_numbers(text, path);
  std::size_t keep = table.header_end;
  for (std::size_t i = 0; i < table.rows.size() && table.rows[i][0] <= static_cast<double>(steps); ++i) {
    keep = table.row_ends[i];
  }
  std::string kept = text.substr(0, keep);
  if (!kept.empty() && kept.back() != '\n') kept += '\n';
  write_file_atomic(path, kept);
}

/// Throws EnvError when two progress.csv columns would share a name (a utility named like a metric).
void check_columns(const std::vector<std::string>& columns, const agents::TrainConfig& config) {
  std::set<std::string> seen;
  for (const std::string& column : columns) {
    if (!seen.insert(column).second) {
      throw EnvError(
          fmt::format("env {}: its utility '{}' makes the progress.csv column '{}', which {} also logs; "
                      "rename the utility in the scenario file",
                      config.env.name, column.substr(6), column, config.algo));
    }
  }
}

/// A run directory claimed by this session; until commit(), a failure removes what the claim created, so
/// bad input found after the claim leaves no half-made directory behind.
class ClaimedRun {
 public:
  explicit ClaimedRun(const std::string& path)
      : created_((RunDir::check_path(path), !fs::exists(path))),
        marker_existed_(fs::exists(fs::symlink_status(fs::path(path) / RunDir::kMarker))),
        run_(RunDir::claim(path)) {}
  ~ClaimedRun() {
    if (committed_) return;
    std::error_code ignored;
    if (created_) {
      fs::remove_all(run_.path(), ignored);
    } else if (!marker_existed_) {
      fs::remove(run_.file(RunDir::kMarker), ignored);
    }
  }
  ClaimedRun(const ClaimedRun&) = delete;
  ClaimedRun& operator=(const ClaimedRun&) = delete;

  const RunDir& run() const { return run_; }
  /// The run now exists (its config.yaml is written): keep it whatever happens next.
  void commit() { committed_ = true; }

 private:
  bool created_;
  bool marker_existed_;
  RunDir run_;
  bool committed_ = false;
};

/// Removes checkpoint staging directories (`NAME.tmp-PID`) a killed session left behind.
void remove_staging_leftovers(const std::string& checkpoints) {
  if (!fs::is_directory(checkpoints)) return;
  for (const auto& entry : fs::directory_iterator(checkpoints)) {
    if (entry.path().filename().string().find(".tmp-") != std::string::npos) {
      std::error_code ignored;
      fs::remove_all(entry.path(), ignored);
    }
  }
}

/// A checkpoint's meta for `loop` now.
agents::CheckpointMeta meta_of(const agents::TrainConfig& config, const envs::EnvSpec& spec,
                               const agents::TrainingLoop& loop) {
  agents::CheckpointMeta meta;
  meta.version = kVersion;
  meta.algo = config.algo;
  meta.set_spec(spec);
  meta.steps = loop.steps();
  return meta;
}

/// The next multiple of `interval` after `steps`.
std::int64_t next_multiple(std::int64_t steps, std::int64_t interval) {
  return (steps / interval + 1) * interval;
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
  const std::string run_path =
      flags.run_dir.empty() ? fmt::format("runs/{}-{}-seed{}", config.algo, spec.name, config.seed) : flags.run_dir;

  // The run directory, locked for this session; what it holds decides between a new run and a resume.
  ClaimedRun claimed(run_path);
  const RunDir& run = claimed.run();
  const bool resume = run.has("config.yaml");
  if (!resume && !run.contents().empty()) {
    throw UsageError(
        fmt::format("--run-dir {}: holds {} but no config.yaml, so the run is damaged; restore "
                    "config.yaml (checkpoints/latest/config.yaml is a copy) or choose a new --run-dir",
                    run_path, fmt::join(run.contents(), ", ")));
  }
  if (resume && run.has("scenario.yaml")) {
    // An existing run goes on with the scenario it started with, whatever the file holds now.
    const std::string stored = envs::game::read_scenario_file(run.scenario_path());
    if (stored != config.env.scenario_text) {
      fmt::print(stderr, "ivrl-train: note: {} differs from the run's copy; resuming with {}\n", config.env.name,
                 run.scenario_path());
      config.env.scenario_text = stored;
      spec = envs::make_env_factory(config.env)(0)->spec();
    }
  }
  const std::string config_yaml = to_yaml(schema);
  if (resume) check_same_run(run, config_yaml);
  const std::unique_ptr<agents::TrainingLoop> loop = agents::make_training_loop(config, spec, device);
  const std::vector<std::string> columns_wanted = progress_columns(spec, loop->metric_names());
  check_columns(columns_wanted, config);
  const fs::path latest = fs::path(run_path) / "checkpoints" / "latest";
  const fs::path best = fs::path(run_path) / "checkpoints" / "best";
  const agents::CheckpointTexts texts{config_yaml, config.env.scenario_text};
  double best_score = -1e300;
  if (resume) {
    if (fs::exists(latest)) {
      agents::CheckpointTexts stored;
      agents::load_checkpoint(latest.string(), *loop, config.algo, spec, &stored);
      if (stored.scenario_yaml != texts.scenario_yaml) {
        throw CheckpointError(fmt::format("{}: was written for another scenario than the run's {}; use a new --run-dir",
                                          latest.string(), run.scenario_path()));
      }
    }
    if (fs::exists(best)) best_score = agents::read_checkpoint_meta(best.string()).eval_score;
  }
  fmt::print(stderr,
             "ivrl-train: {} on {} ({} actions, {} utilities), device {}{}, about {} of memory, {} agent steps "
             "-> {}{}\n",
             config.algo, spec.name, spec.num_actions, spec.num_utilities(), device.str(),
             config.device == "auto" ? " (auto)" : "", format_bytes(agents::estimate_run_memory(config, spec).total()),
             format_count(config.steps), run_path,
             resume ? fmt::format(" (resuming at step {})", format_count(loop->steps())) : "");

  if (resume) {
    truncate_progress(run.progress_path(), loop->steps());
    remove_staging_leftovers(run.checkpoints_path());
  }
  if (!texts.scenario_yaml.empty() && !run.has("scenario.yaml")) {
    write_file_atomic(run.scenario_path(), texts.scenario_yaml);
  }
  write_file_atomic(run.config_path(), config_yaml);
  claimed.commit();
  CsvWriter csv(run.progress_path(), columns_wanted);
  const std::vector<std::string> columns = csv.columns();
  TfEventWriter events(run.path());
  ProgressLine progress(stderr, ProgressOptions{config.steps, loop->steps(), is_terminal(stderr), 0.1, 10.0});
  std::optional<double> last_score;
  const auto write_latest = [&] {
    agents::write_checkpoint(latest.string(), *loop, texts, meta_of(config, spec, *loop));
  };

  agents::LoopHooks hooks;
  hooks.log = [&](const agents::ProgressRow& row) {
    const std::vector<double> values = progress_values(row);
    csv.write_row(values);
    std::vector<std::pair<std::string, float>> scalars;
    for (std::size_t i = 1; i < columns.size(); ++i) scalars.emplace_back(columns[i], static_cast<float>(values[i]));
    events.write_scalars(row.env_steps, scalars);
    if (row.episodes > 0) last_score = row.score_mean;
    progress.update(ProgressSnapshot{row.env_steps, row.frames, last_score});
  };
  std::int64_t next_checkpoint = next_multiple(loop->steps(), config.checkpoint_interval);
  std::int64_t next_eval = config.eval_interval > 0 ? next_multiple(loop->steps(), config.eval_interval) : 0;
  hooks.at_boundary = [&](std::int64_t steps) {
    if (StopSignals::requested() || (stop_at > 0 && steps >= stop_at)) return false;
    if (steps >= next_checkpoint) {
      next_checkpoint = next_multiple(steps, config.checkpoint_interval);
      write_latest();
    }
    if (next_eval > 0 && steps >= next_eval) {
      next_eval = next_multiple(steps, config.eval_interval);
      const envs::EpisodeLog log = loop->evaluate(config.eval_periodic_episodes, derive_seed(config.seed, "periodic"));
      const double score = log.size() > 0 ? log.summarize()[0].mean : -1e300;
      if (score > best_score) {
        best_score = score;
        agents::CheckpointMeta meta = meta_of(config, spec, *loop);
        meta.eval_score = score;
        agents::write_checkpoint(best.string(), *loop, texts, meta);
      }
    }
    return true;
  };

  StopSignals::install();
  agents::TrainResult result;
  try {
    result = loop->run(hooks);
  } catch (const agents::NonFiniteError& e) {
    const fs::path diagnostic = fs::path(run_path) / "checkpoints" / fmt::format("nonfinite-step{}", e.step());
    agents::write_checkpoint(diagnostic.string(), *loop, texts, meta_of(config, spec, *loop));
    throw Error(fmt::format("{} [diagnostic checkpoint: {}]", e.what(), diagnostic.string()), kExitFailure);
  }
  write_latest();
  progress.finish(ProgressSnapshot{loop->steps(), loop->steps() * spec.frame_skip, last_score});
  if (StopSignals::requested()) {
    fmt::print(stderr, "ivrl-train: interrupted at step {}; {} written; rerun the same command to resume\n",
               loop->steps(), latest.string());
    return kExitInterrupted;
  }
  if (loop->steps() < config.steps) {
    fmt::print(stderr, "ivrl-train: stopped at step {} (--stop-at); rerun the same command to resume\n", loop->steps());
    return kExitSuccess;
  }
  const std::string model_tmp = run.file("model.pt.tmp");
  loop->save_model(model_tmp);
  fs::rename(model_tmp, run.file("model.pt"));

  JsonObject json;
  json.add("algo", config.algo).add("env", spec.name).add("steps", static_cast<double>(loop->steps()));
  json.add("train_seconds", result.seconds);
  if (config.eval_episodes > 0) {
    const envs::EpisodeLog eval = loop->evaluate(config.eval_episodes, config.seed);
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
  fmt::print("results: {}/ (config.yaml, progress.csv, events.out.tfevents.*, checkpoints/, model.pt, eval.json)\n",
             run.path());
  return kExitSuccess;
}

}  // namespace

int main(int argc, char** argv) {
  return ivrl::tools::run_tool("ivrl-train", [&] {
    CLI::App app("ivrl-train: train an agent and write its run directory (rerun to resume)", "ivrl-train");
    TrainFlags flags;
    app.add_option("--algo", flags.algo, "dqn, double-dqn, dueling-dqn, iv-dqn, a2c, ppo, iv-a2c, iv-ppo")->required();
    app.add_option("--env", flags.env,
                   "cartpole, defend_the_center, defend_the_line, deadly_corridor, arena, or a "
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

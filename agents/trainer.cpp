#include "agents/trainer.h"

#include <fmt/format.h>
#include <torch/torch.h>

#include <filesystem>
#include <optional>
#include <sstream>
#include <vector>

#include "agents/checkpoint.h"
#include "agents/progress_columns.h"
#include "agents/run_memory.h"
#include "agents/training_loop.h"
#include "core/config.h"
#include "core/csv_reader.h"
#include "core/csv_writer.h"
#include "core/files.h"
#include "core/json_writer.h"
#include "core/memory.h"
#include "core/progress.h"
#include "core/rng.h"
#include "core/run_claim.h"
#include "core/signals.h"
#include "core/tfevents.h"
#include "core/version.h"
#include "envs/game/scenario.h"
#include "envs/registry.h"

namespace ivrl::agents {

namespace fs = std::filesystem;

namespace {

// Throws UsageError naming the first setting in which `now` differs from the run's stored config.
void check_same_config(const RunDir& run, const std::string& now) {
  const std::optional<ConfigDifference> d = config_difference(read_file(run.config_path(), kMaxConfigFileBytes),
                                                              run.config_path(), now, "the resolved config", {"steps"});
  if (d) {
    throw UsageError(
        fmt::format("--run-dir {}: holds a run with another config (stored '{}', now '{}'); rerun "
                    "with its settings to resume, or choose a new --run-dir",
                    run.path(), d->stored, d->now));
  }
}

// Keeps progress.csv's header and the rows up to `steps` (those after the checkpoint come again).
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

// Removes checkpoint staging directories (`NAME.tmp-PID`) a killed session left behind.
void remove_staging_leftovers(const std::string& checkpoints) {
  if (!fs::is_directory(checkpoints)) return;
  for (const auto& entry : fs::directory_iterator(checkpoints)) {
    if (entry.path().filename().string().find(".tmp-") != std::string::npos) {
      std::error_code ignored;
      fs::remove_all(entry.path(), ignored);
    }
  }
}

// The next multiple of `interval` after `steps`.
std::int64_t next_multiple(std::int64_t steps, std::int64_t interval) {
  return (steps / interval + 1) * interval;
}

}  // namespace

struct Trainer::State {
  TrainSession session;
  RunClaim claim;
  bool resume = false;
  std::unique_ptr<TrainingLoop> loop;
  std::vector<std::string> columns;
  CheckpointTexts texts;
  std::string latest;
  std::string best;
  double best_score = -1e300;

  explicit State(TrainSession s) : session(std::move(s)), claim(session.run_path) {}

  const TrainConfig& config() const { return session.config; }
  const RunDir& run() const { return claim.run(); }

  // A checkpoint's meta for the loop now.
  CheckpointMeta meta() const {
    CheckpointMeta meta;
    meta.version = kVersion;
    meta.algo = config().algo;
    meta.set_spec(session.spec);
    meta.steps = loop->steps();
    return meta;
  }

  // Decides between a new run and a resume; a resume goes on with the run's own scenario copy.
  void inspect_directory() {
    resume = run().has("config.yaml");
    if (!resume && !run().contents().empty()) {
      throw UsageError(
          fmt::format("--run-dir {}: holds {} but no config.yaml, so the run is damaged; restore "
                      "config.yaml (checkpoints/latest/config.yaml is a copy) or choose a new --run-dir",
                      run().path(), fmt::join(run().contents(), ", ")));
    }
    if (resume && run().has("scenario.yaml")) {
      const std::string stored = envs::game::read_scenario_file(run().scenario_path());
      if (stored != session.config.env.scenario_text) {
        fmt::print(stderr, "ivrl-train: note: {} differs from the run's copy; resuming with {}\n", config().env.name,
                   run().scenario_path());
        session.config.env.scenario_text = stored;
        session.spec = envs::make_env_factory(session.config.env)(0)->spec();
      }
    }
    if (resume) check_same_config(run(), session.config_yaml);
  }

  // Restores checkpoints/latest and the best score so far.
  void restore() {
    if (fs::exists(latest)) {
      CheckpointTexts stored;
      load_checkpoint(latest, *loop, config().algo, session.spec, &stored);
      if (stored.scenario_yaml != texts.scenario_yaml) {
        throw CheckpointError(fmt::format("{}: was written for another scenario than the run's {}; use a new --run-dir",
                                          latest, run().scenario_path()));
      }
    }
    if (fs::exists(best)) best_score = read_checkpoint_meta(best).eval_score;
  }

  void print_banner() const {
    const TrainConfig& c = config();
    const envs::EnvSpec& spec = session.spec;
    fmt::print(stderr,
               "ivrl-train: {} on {} ({} actions, {} utilities), device {}{}, about {} of memory, {} agent steps "
               "-> {}{}\n",
               c.algo, spec.name, spec.num_actions, spec.num_utilities(), session.device.str(),
               c.device == "auto" ? " (auto)" : "", format_bytes(estimate_run_memory(c, spec).total()),
               format_count(c.steps), run().path(),
               resume ? fmt::format(" (resuming at step {})", format_count(loop->steps())) : "");
  }

  // Writes what makes the directory a run (the scenario copy, config.yaml); from here on it is kept.
  void commit_run() {
    if (resume) {
      truncate_progress(run().progress_path(), loop->steps());
      remove_staging_leftovers(run().checkpoints_path());
    }
    if (!texts.scenario_yaml.empty() && !run().has("scenario.yaml")) {
      write_file_atomic(run().scenario_path(), texts.scenario_yaml);
    }
    write_file_atomic(run().config_path(), session.config_yaml);
    claim.commit();
  }

  // Runs the periodic greedy evaluation; a new best score writes checkpoints/best.
  void evaluate_for_best() {
    const TrainConfig& c = config();
    const envs::EpisodeLog log = loop->evaluate(c.eval_periodic_episodes, derive_seed(c.seed, "periodic"));
    const double score = log.size() > 0 ? log.summarize()[0].mean : -1e300;
    if (score > best_score) {
      best_score = score;
      CheckpointMeta m = meta();
      m.eval_score = score;
      write_checkpoint(best, *loop, texts, m);
    }
  }

  // Trains until the loop ends or a hook stops it; a non-finite value writes a diagnostic checkpoint.
  TrainResult train(const LoopHooks& hooks) {
    StopSignals::install();
    try {
      return loop->run(hooks);
    } catch (const NonFiniteError& e) {
      const fs::path diagnostic = fs::path(run().checkpoints_path()) / fmt::format("nonfinite-step{}", e.step());
      write_checkpoint(diagnostic.string(), *loop, texts, meta());
      throw Error(fmt::format("{} [diagnostic checkpoint: {}]", e.what(), diagnostic.string()), kExitFailure);
    }
  }

  // model.pt, the final greedy evaluation and eval.json.
  void finish(const TrainResult& result) {
    const TrainConfig& c = config();
    const std::string model_tmp = run().file("model.pt.tmp");
    loop->save_model(model_tmp);
    fs::rename(model_tmp, run().file("model.pt"));

    JsonObject json;
    json.add("algo", c.algo).add("env", session.spec.name).add("steps", static_cast<double>(loop->steps()));
    json.add("train_seconds", result.seconds);
    if (c.eval_episodes > 0) {
      const envs::EpisodeLog eval = loop->evaluate(c.eval_episodes, c.seed);
      for (const envs::MetricSummary& m : eval.summarize()) {
        json.add(m.name + "_mean", m.mean).add(m.name + "_std", m.std);
      }
      json.add("episodes", static_cast<double>(eval.size()));
      if (eval.size() < static_cast<std::size_t>(c.eval_episodes)) {
        fmt::print("greedy evaluation: only {} of {} episodes ended within the step cap\n", eval.size(),
                   c.eval_episodes);
      }
      fmt::print("greedy evaluation over {} episodes: score {:.2f} +- {:.2f}\n", eval.size(), eval.summarize()[0].mean,
                 eval.summarize()[0].std);
    }
    json.write(run().file("eval.json"));
    fmt::print("results: {}/ (config.yaml, progress.csv, events.out.tfevents.*, checkpoints/, model.pt, eval.json)\n",
               run().path());
  }
};

Trainer::Trainer(TrainSession session) : state_(std::make_unique<State>(std::move(session))) {
  State& s = *state_;
  s.inspect_directory();
  s.loop = make_training_loop(s.config(), s.session.spec, s.session.device);
  s.columns = progress_columns(s.session.spec, s.loop->metric_names(), s.config().env.name, s.config().algo);
  s.latest = (fs::path(s.run().checkpoints_path()) / "latest").string();
  s.best = (fs::path(s.run().checkpoints_path()) / "best").string();
  s.texts = CheckpointTexts{s.session.config_yaml, s.config().env.scenario_text};
  if (s.resume) s.restore();
  s.print_banner();
}

Trainer::~Trainer() = default;

TrainOutcome Trainer::run() {
  State& s = *state_;
  const TrainConfig& config = s.config();
  s.commit_run();
  CsvWriter csv(s.run().progress_path(), s.columns);
  const std::vector<std::string> columns = csv.columns();
  TfEventWriter events(s.run().path());
  TrainingLoop& loop = *s.loop;
  ProgressLine progress(stderr, ProgressOptions{config.steps, loop.steps(), is_terminal(stderr), 0.1, 10.0});
  std::optional<double> last_score;

  LoopHooks hooks;
  hooks.log = [&](const ProgressRow& row) {
    const std::vector<double> values = progress_values(row);
    csv.write_row(values);
    std::vector<std::pair<std::string, float>> scalars;
    for (std::size_t i = 1; i < columns.size(); ++i) scalars.emplace_back(columns[i], static_cast<float>(values[i]));
    events.write_scalars(row.env_steps, scalars);
    if (row.episodes > 0) last_score = row.score_mean;
    progress.update(ProgressSnapshot{row.env_steps, row.frames, last_score});
  };
  std::int64_t next_checkpoint = next_multiple(loop.steps(), config.checkpoint_interval);
  std::int64_t next_eval = config.eval_interval > 0 ? next_multiple(loop.steps(), config.eval_interval) : 0;
  hooks.at_boundary = [&](std::int64_t steps) {
    if (StopSignals::requested() || (s.session.stop_at > 0 && steps >= s.session.stop_at)) return false;
    if (steps >= next_checkpoint) {
      next_checkpoint = next_multiple(steps, config.checkpoint_interval);
      write_checkpoint(s.latest, loop, s.texts, s.meta());
    }
    if (next_eval > 0 && steps >= next_eval) {
      next_eval = next_multiple(steps, config.eval_interval);
      s.evaluate_for_best();
    }
    return true;
  };

  const TrainResult result = s.train(hooks);
  write_checkpoint(s.latest, loop, s.texts, s.meta());
  progress.finish(ProgressSnapshot{loop.steps(), loop.steps() * s.session.spec.frame_skip, last_score});
  if (StopSignals::requested()) {
    fmt::print(stderr, "ivrl-train: interrupted at step {}; {} written; rerun the same command to resume\n",
               loop.steps(), s.latest);
    return TrainOutcome::kInterrupted;
  }
  if (loop.steps() < config.steps) {
    fmt::print(stderr, "ivrl-train: stopped at step {} (--stop-at); rerun the same command to resume\n", loop.steps());
    return TrainOutcome::kStopped;
  }
  s.finish(result);
  return TrainOutcome::kFinished;
}

}  // namespace ivrl::agents

#include "agents/trainer.h"

#include <fmt/format.h>
#include <torch/torch.h>

#include <filesystem>
#include <optional>
#include <sstream>
#include <string_view>
#include <vector>

#include "agents/archive.h"
#include "agents/checkpoint.h"
#include "agents/distributed.h"
#include "agents/progress_columns.h"
#include "agents/run_memory.h"
#include "agents/training_loop.h"
#include "agents/world_row.h"
#include "core/config.h"
#include "core/crc32c.h"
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

// A CRC-32C of `tensors`' bytes, in order (on the CPU: a CUDA tensor is copied).
std::uint32_t crc_of(const std::vector<torch::Tensor>& tensors) {
  std::uint32_t crc = 0;
  for (const torch::Tensor& t : tensors) {
    const torch::Tensor bytes = t.detach().to(torch::kCPU).contiguous();
    crc = crc32c(bytes.data_ptr(), static_cast<std::size_t>(bytes.numel()) * bytes.element_size(), crc);
  }
  return crc;
}

// Throws UsageError naming the first setting in which `now` differs from the run's stored config.
void check_same_config(const RunDir& run, const std::string& now) {
  const std::optional<ConfigDifference> d =
      config_difference(read_file(run.config_path(), kMaxConfigFileBytes), run.config_path(), now,
                        "the resolved config", {"steps", "device"});  // checkpoints load on any
  if (d) {
    throw UsageError(
        fmt::format("--run-dir {}: holds a run with another config (stored '{}', now '{}'); rerun "
                    "with its settings to resume, or choose a new --run-dir",
                    run.path(), d->stored, d->now));
  }
}

// progress.csv's complete lines: up to its last newline (a last line without one was cut short); "" when
// there is no file or no complete line.
std::string complete_lines(const std::string& path) {
  if (!fs::exists(path)) return "";
  std::string text = read_file(path);
  const std::size_t last_newline = text.rfind('\n');
  text.resize(last_newline == std::string::npos ? 0 : last_newline + 1);
  return text;
}

// Keeps progress.csv's header and the rows up to `steps` (those after the checkpoint come again). A last
// line without its newline is a row cut short (a full disk, the file size limit) and is dropped with them;
// a file without a complete header is emptied, and the log writes the header again.
void truncate_progress(const std::string& path, std::int64_t steps) {
  if (!fs::exists(path)) return;
  const std::string text = complete_lines(path);
  if (text.empty()) {
    write_file_atomic(path, "");
    return;
  }
  const CsvTable table = parse_csv_numbers(text, path);
  std::size_t keep = table.header_end;
  for (std::size_t i = 0; i < table.rows.size() && table.rows[i][0] <= static_cast<double>(steps); ++i) {
    keep = table.row_ends[i];
  }
  std::string kept = text.substr(0, keep);
  if (!kept.empty() && kept.back() != '\n') kept += '\n';
  write_file_atomic(path, kept);
}

// True when `text` is one or more decimal digits.
bool all_digits(std::string_view text) {
  return !text.empty() && text.find_first_not_of("0123456789") == std::string_view::npos;
}

// True for the name of a checkpoint's staging directory, `NAME.tmp-PID`, where NAME is one of the checkpoints
// a run writes (latest, best, nonfinite-stepN): what write_checkpoint stages in and a killed session may leave.
bool is_staging_name(std::string_view name) {
  const std::size_t mark = name.find(".tmp-");
  if (mark == std::string_view::npos || !all_digits(name.substr(mark + 5))) return false;
  const std::string_view stem = name.substr(0, mark);
  constexpr std::string_view kNonfinite = "nonfinite-step";
  return stem == "latest" || stem == "best" ||
         (stem.substr(0, kNonfinite.size()) == kNonfinite && all_digits(stem.substr(kNonfinite.size())));
}

// The largest env_steps that the complete rows of progress.csv at `path` log (0 when none or no file).
double last_logged_step(const std::string& path) {
  const std::string text = complete_lines(path);
  if (text.empty()) return 0;
  const CsvTable table = parse_csv_numbers(text, path);
  double last = 0;
  for (const auto& row : table.rows) last = std::max(last, row[0]);
  return last;
}

// Removes checkpoint staging directories a killed session left behind (nothing else: other names stay).
void remove_staging_leftovers(const std::string& checkpoints) {
  if (!fs::is_directory(fs::symlink_status(checkpoints))) return;
  for (const auto& entry : fs::directory_iterator(checkpoints)) {
    if (is_staging_name(entry.path().filename().string())) {
      std::error_code ignored;
      fs::remove_all(entry.path(), ignored);
    }
  }
}

// Refuses a run whose checkpoints/ is a symbolic link or not a directory: a run writes and removes its
// checkpoints only in a directory of its own, never through a link into another.
void check_checkpoints_directory(const RunDir& run) {
  const fs::file_status status = fs::symlink_status(run.checkpoints_path());
  if (fs::exists(status) && !fs::is_directory(status)) {
    throw UsageError(
        fmt::format("{}: is {}; a run keeps its checkpoints in a directory of its own: put a "
                    "directory there (move what it holds into it) or choose a new --run-dir",
                    run.checkpoints_path(), fs::is_symlink(status) ? "a symbolic link" : "not a directory"));
  }
}

// The next multiple of `interval` after `steps`.
std::int64_t next_multiple(std::int64_t steps, std::int64_t interval) {
  return (steps / interval + 1) * interval;
}

// A world's ranks agree on stopping at least this often (in each rank's agent steps).
constexpr std::int64_t kStopAgreementSteps = 64;

}  // namespace

struct Trainer::State {
  TrainSession session;
  std::optional<RunClaim> claim;  ///< rank 0's (or a lone process's)
  bool resume = false;
  std::unique_ptr<TrainingLoop> loop;
  std::vector<std::string> columns;
  CheckpointTexts texts;
  std::string latest;
  std::string best;
  double best_score = -1e300;

  explicit State(TrainSession s) : session(std::move(s)) {}

  const TrainConfig& config() const { return session.config; }
  const RunDir& run() const { return claim->run(); }
  ProcessGroup* group() const { return session.group; }
  int rank() const { return group() != nullptr ? group()->rank() : 0; }
  int world_size() const { return group() != nullptr ? group()->world_size() : 1; }
  /// Rank 0, or a lone process: the one that owns the run directory and prints.
  bool leader() const { return rank() == 0; }

  // Runs `step` on every rank; when it fails on any, it fails on all: with its own error where it failed,
  // elsewhere with one naming the failure as another rank's.
  template <class Step>
  void on_every_rank(Step&& step, const char* what) {
    if (group() == nullptr) {
      step();
      return;
    }
    std::exception_ptr failure;
    try {
      step();
    } catch (...) {
      failure = std::current_exception();
    }
    if (group()->any(failure != nullptr)) {
      if (failure) std::rethrow_exception(failure);
      throw Error(
          fmt::format("rank {} of {}: another rank could not {} (its message says why)", rank(), world_size(), what),
          kExitFailure);
    }
  }

  // The config this rank trains with: rank 0 keeps the run's seed, rank r draws its envs and RNGs from its own.
  TrainConfig rank_config() const {
    TrainConfig c = config();
    if (rank() > 0) c.seed = derive_seed(c.seed, fmt::format("rank{}", rank()));
    return c;
  }

  // The other ranks take rank 0's scenario text (a resume's run copy) and check that they resolved its config.
  void share_run_texts() {
    std::string scenario = config().env.scenario_text;
    std::string config_yaml = session.config_yaml;
    std::string stop_at = std::to_string(session.stop_at);  // not in the config, yet every rank must stop together
    group()->broadcast_bytes(scenario);
    group()->broadcast_bytes(config_yaml);
    group()->broadcast_bytes(stop_at);
    on_every_rank(
        [&] {
          if (leader()) return;
          if (scenario != config().env.scenario_text) {
            session.config.env.scenario_text = scenario;
            session.spec = envs::make_env_factory(session.config.env)(0)->spec();
          }
          const std::optional<ConfigDifference> d =
              config_difference(config_yaml, "rank 0's config", session.config_yaml, "this rank's", {});
          if (d) {
            throw UsageError(
                fmt::format("rank {}: its resolved config differs from rank 0's ('{}' there, '{}' here); "
                            "launch every rank with the same command",
                            rank(), d->stored, d->now));
          }
          if (stop_at != std::to_string(session.stop_at)) {
            const auto shown = [](const std::string& steps) { return steps == "0" ? std::string("none") : steps; };
            throw UsageError(
                fmt::format("rank {}: --stop-at {} where rank 0 has {}; launch every rank with the same "
                            "command",
                            rank(), shown(std::to_string(session.stop_at)), shown(stop_at)));
          }
        },
        "resolve the run's config");
  }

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
    check_checkpoints_directory(run());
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

  // Refuses a resume without checkpoints/latest in a run that has trained past its first checkpoint: it would
  // start again from step 0 and drop the run's history (a run stopped before its first checkpoint restarts).
  void check_latest_not_lost() const {
    std::string evidence;
    if (run().has("model.pt")) {
      evidence = "model.pt is there";
    } else if (fs::exists(best)) {
      evidence = "checkpoints/best is there";
    } else {
      const double logged = last_logged_step(run().progress_path());
      if (logged >= static_cast<double>(config().checkpoint_interval) * world_size()) {
        evidence = fmt::format("progress.csv logs it to step {}", format_count(static_cast<std::int64_t>(logged)));
      }
    }
    if (evidence.empty()) return;
    throw UsageError(
        fmt::format("{}: missing, yet the run trained past its first checkpoint ({}); put latest back "
                    "to resume, or choose a new --run-dir",
                    latest, evidence));
  }

  // Restores rank 0's part of checkpoints/latest and the best score so far; returns the other ranks' states
  // (empty when there is no checkpoint). Throws UsageError for a checkpoint of another world size.
  std::vector<std::string> restore() {
    std::vector<std::string> others;
    if (!fs::exists(latest)) check_latest_not_lost();
    if (fs::exists(latest)) {
      const CheckpointMeta stored_meta = read_checkpoint_meta(latest);
      if (stored_meta.world_size != world_size()) {
        throw UsageError(
            fmt::format("--run-dir {}: {} holds the states of {} rank(s) and this run has {}; resume with "
                        "the same world size (--nproc {} or WORLD_SIZE={}) or choose a new --run-dir",
                        run().path(), latest, stored_meta.world_size, world_size(), stored_meta.world_size,
                        stored_meta.world_size));
      }
      CheckpointTexts stored;
      const CheckpointMeta meta = load_checkpoint(latest, *loop, config().algo, session.spec, &stored);
      if (stored.scenario_yaml != texts.scenario_yaml) {
        throw CheckpointError(fmt::format("{}: was written for another scenario than the run's {}; use a new --run-dir",
                                          latest, run().scenario_path()));
      }
      others = read_rank_states(latest, meta);
      others.insert(others.begin(), std::string());  // rank 0's own part is loaded
    }
    if (fs::exists(best)) best_score = read_checkpoint_meta(best).eval_score;
    return others;
  }

  // Every rank starts from rank 0's parameters: a resume's own states, else rank 0's initial ones.
  void start_world_alike(const std::vector<std::string>& states) {
    if (!group()->any(leader() && !states.empty())) {
      group()->broadcast(loop->replicated_tensors());
      return;
    }
    const std::string mine = group()->scatter_bytes(states);
    on_every_rank(
        [&] {
          if (!leader()) load_rank_state(session.run_path + "/checkpoints/latest", rank(), mine, *loop);
        },
        "load its part of checkpoints/latest");
  }

  // Before each write into the run: throws Error (exit 1) when the run directory was removed, moved or
  // replaced while this process trains (writing on would recreate a directory without config.yaml or
  // progress.csv that no rerun can resume), UsageError when its checkpoints/ was swapped for a link.
  void check_run_dir() const {
    if (!run().intact()) {
      throw Error(fmt::format("{}: the run directory was removed or replaced while training in it; stopped "
                              "without writing there (rerun the command to start the run again)",
                              run().path()),
                  kExitFailure);
    }
    check_checkpoints_directory(run());
  }

  // Throws Error (exit 1) on every rank unless all hold rank 0's parameters (a CRC-32C of what they must
  // hold alike): every update applies the same averaged gradient, so a difference is a fault (a rank's
  // hardware, or settings that differ outside the compared config), and a checkpoint of it would resume wrong.
  void check_ranks_alike() {
    const std::string mine = fmt::format("{:08x}", crc_of(loop->replicated_tensors()));
    std::string first = mine;
    group()->broadcast_bytes(first);
    if (group()->any(mine != first)) {
      throw Error(fmt::format("rank {}: the ranks' parameters differ at step {} (this rank's CRC-32C {}, rank 0's "
                              "{}); checkpoints/latest was not written: rerun to resume from the last one",
                              rank(), loop->steps() * world_size(), mine, first),
                  kExitFailure);
    }
  }

  // checkpoints/latest with every rank's state (rank 0 writes it).
  void write_latest() {
    if (group() == nullptr) {
      check_run_dir();
      write_checkpoint(latest, *loop, texts, meta());
      return;
    }
    check_ranks_alike();
    std::string mine;
    if (!leader()) {
      Archive archive;
      loop->save(archive);
      mine = archive.to_bytes();
    }
    std::vector<std::string> parts = group()->gather_bytes(mine);
    if (!leader()) return;
    check_run_dir();
    parts.erase(parts.begin());
    write_checkpoint(latest, *loop, texts, meta(), parts);
  }

  void print_banner() const {
    const TrainConfig& c = config();
    const envs::EnvSpec& spec = session.spec;
    fmt::print(stderr,
               "ivrl-train: {} on {} ({} actions, {} utilities), device {}{}, about {} of memory, {} agent steps "
               "-> {}{}\n",
               c.algo, spec.name, spec.num_actions, spec.num_utilities(), session.device.str(),
               c.device == "auto" ? " (auto)" : "", format_bytes(estimate_run_memory(c, spec).total()),
               format_count(c.steps * world_size()), run().path(),
               resume ? fmt::format(" (resuming at step {})", format_count(loop->steps() * world_size())) : "");
    if (world_size() > 1) {
      fmt::print(stderr, "ivrl-train: {} ranks, each {} agent steps on {} env(s); gradients averaged over the ranks\n",
                 world_size(), format_count(c.steps), c.num_envs);
    }
    print_note_without_updates();
  }

  // A run too short for its first update trains nothing: said, not refused (a smoke test may want exactly
  // that).
  void print_note_without_updates() const {
    const TrainConfig& c = config();
    const bool dqn = is_dqn_family(c.algo);
    // The first update: at the vector step that reaches learning_starts, or after one full rollout.
    const std::int64_t first = dqn ? std::max<std::int64_t>(c.dqn.learning_starts, 1) : c.ac.n_steps * c.num_envs;
    if (c.steps >= first) return;
    fmt::print(stderr,
               "ivrl-train: note: {} agent steps end before the first update (after {}: {}); the network will not "
               "learn\n",
               format_count(c.steps), format_count(first),
               dqn ? fmt::format("dqn.learning_starts {}", c.dqn.learning_starts)
                   : fmt::format("ac.n_steps {} x num_envs {}", c.ac.n_steps, c.num_envs));
  }

  // Writes what makes the directory a run (the scenario copy, config.yaml); from here on it is kept.
  void commit_run() {
    check_run_dir();  // the directory claimed is still the one at the path: nothing is written elsewhere
    if (resume) {
      truncate_progress(run().progress_path(), loop->steps() * world_size());
      remove_staging_leftovers(run().checkpoints_path());
    }
    if (!texts.scenario_yaml.empty() && !run().has("scenario.yaml")) {
      write_file_atomic(run().scenario_path(), texts.scenario_yaml);
    }
    write_file_atomic(run().config_path(), session.config_yaml);
    claim->commit();
  }

  // Runs the periodic greedy evaluation; a new best score writes checkpoints/best.
  void evaluate_for_best() {
    const TrainConfig& c = config();
    const envs::EpisodeLog log = loop->evaluate(c.eval_periodic_episodes, derive_seed(c.seed, "periodic"));
    if (StopSignals::requested()) return;  // cut short by the stop: not a score
    const double score = log.size() > 0 ? log.summarize()[0].mean : -1e300;
    if (score > best_score) {
      best_score = score;
      CheckpointMeta m = meta();
      m.eval_score = score;
      check_run_dir();
      write_checkpoint(best, *loop, texts, m);
    }
  }

  // Trains until the loop ends or a hook stops it; a non-finite value writes a diagnostic checkpoint.
  TrainResult train(const LoopHooks& hooks) {
    StopSignals::install();
    try {
      return loop->run(hooks);
    } catch (const NonFiniteError& e) {
      if (!leader()) throw;  // rank 0 owns the run directory; this rank's message names the value
      const fs::path diagnostic = fs::path(run().checkpoints_path()) / fmt::format("nonfinite-step{}", e.step());
      try {
        check_run_dir();
        write_checkpoint(diagnostic.string(), *loop, texts, meta());
      } catch (const Error& failed) {  // the value and the step come first; then why there is no checkpoint
        throw Error(fmt::format("{} [no diagnostic checkpoint: {}]", e.what(), failed.what()), failed.exit_code());
      }
      throw Error(fmt::format("{} [diagnostic checkpoint: {}]", e.what(), diagnostic.string()), kExitFailure);
    }
  }

  // model.pt, the final greedy evaluation and eval.json; false when a stop signal cut the evaluation short
  // (no eval.json: the run is unfinished, and a rerun evaluates again).
  bool finish(const TrainResult& result) {
    const TrainConfig& c = config();
    check_run_dir();
    const std::string model_tmp = run().file("model.pt.tmp");
    loop->save_model(model_tmp);
    fs::rename(model_tmp, run().file("model.pt"));

    JsonObject json;
    json.add("algo", c.algo).add("env", session.spec.name);
    json.add("steps", static_cast<double>(loop->steps() * world_size()));
    json.add("train_seconds", result.seconds).add("update_seconds", loop->times().update);
    if (group() != nullptr) {
      json.add("world_size", static_cast<double>(world_size()));
      json.add("gradient_allreduce_seconds", group()->gradient_seconds());
      fmt::print("{} ranks: rank 0 spent {:.1f} s of its {:.1f} s of updates averaging gradients ({:.0f}%)\n",
                 world_size(), group()->gradient_seconds(), loop->times().update,
                 100.0 * group()->gradient_seconds() / std::max(loop->times().update, 1e-9));
    }
    if (c.eval_episodes > 0) {
      const envs::EpisodeLog eval = loop->evaluate(c.eval_episodes, c.seed);
      if (StopSignals::requested()) {
        fmt::print(stderr,
                   "ivrl-train: interrupted during the final evaluation (no eval.json); rerun the same command to "
                   "evaluate again\n");
        return false;
      }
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
    check_run_dir();  // the evaluation can take minutes
    json.write(run().file("eval.json"));
    fmt::print("results: {}/ (config.yaml, progress.csv, events.out.tfevents.*, checkpoints/, model.pt, eval.json)\n",
               run().path());
    return true;
  }
};

Trainer::Trainer(TrainSession session) : state_(std::make_unique<State>(std::move(session))) {
  State& s = *state_;
  s.on_every_rank(
      [&] {
        if (!s.leader()) return;
        s.claim.emplace(s.session.run_path);
        s.inspect_directory();
      },
      "open the run directory");
  if (s.group() != nullptr) s.share_run_texts();
  std::vector<std::string> states;
  s.on_every_rank(
      [&] {
        s.loop = make_training_loop(s.rank_config(), s.session.spec, s.session.device);
        s.loop->set_gradient_reducer(s.group());
        s.texts = CheckpointTexts{s.session.config_yaml, s.config().env.scenario_text};
        if (!s.leader()) return;
        s.columns = progress_columns(s.session.spec, s.loop->metric_names(), s.config().env.name, s.config().algo);
        s.latest = (fs::path(s.run().checkpoints_path()) / "latest").string();
        s.best = (fs::path(s.run().checkpoints_path()) / "best").string();
        if (s.resume) states = s.restore();
      },
      "build its training loop or restore checkpoints/latest");
  if (s.group() != nullptr) s.start_world_alike(states);
  if (s.leader()) s.print_banner();
}

Trainer::~Trainer() = default;

TrainOutcome Trainer::run() {
  State& s = *state_;
  const TrainConfig& config = s.config();
  const std::int64_t world = s.world_size();
  TrainingLoop& loop = *s.loop;
  std::optional<CsvWriter> csv;
  std::optional<TfEventWriter> events;
  std::optional<ProgressLine> progress;
  std::vector<std::string> columns;
  if (s.leader()) {
    s.commit_run();
    csv.emplace(s.run().progress_path(), s.columns);
    columns = csv->columns();
    events.emplace(s.run().path());
    progress.emplace(stderr,
                     ProgressOptions{config.steps * world, loop.steps() * world, is_terminal(stderr), 0.1, 10.0});
  }
  std::optional<double> last_score;

  LoopHooks hooks;
  hooks.log = [&](const ProgressRow& own) {
    ProgressRow row = own;
    if (s.group() != nullptr) {
      std::vector<double> sums = row_sums(own);
      s.group()->sum(sums);
      row = world_row(sums, s.world_size(), own.metrics.size(), own.needs.size());
    }
    if (!s.leader()) return;
    s.check_run_dir();
    const std::vector<double> values = progress_values(row);
    csv->write_row(values);
    std::vector<std::pair<std::string, float>> scalars;
    for (std::size_t i = 1; i < columns.size(); ++i) scalars.emplace_back(columns[i], static_cast<float>(values[i]));
    events->write_scalars(row.env_steps, scalars);
    if (row.episodes > 0) last_score = row.score_mean;
    progress->update(ProgressSnapshot{row.env_steps, row.frames, last_score});
  };
  std::int64_t next_checkpoint = next_multiple(loop.steps(), config.checkpoint_interval);
  std::int64_t next_eval = config.eval_interval > 0 ? next_multiple(loop.steps(), config.eval_interval) : 0;
  std::int64_t next_agreement = next_multiple(loop.steps(), kStopAgreementSteps);
  hooks.at_boundary = [&](std::int64_t steps) {
    const bool checkpoint_due = steps >= next_checkpoint;
    const bool eval_due = next_eval > 0 && steps >= next_eval;
    const bool at_stop_at = s.session.stop_at > 0 && steps >= s.session.stop_at;
    bool stop = StopSignals::requested() || at_stop_at;
    if (s.group() != nullptr) {
      // The ranks reach the same boundaries; they agree at those where any of them could stop or write.
      if (!checkpoint_due && !eval_due && !at_stop_at && steps < next_agreement) return true;
      next_agreement = next_multiple(steps, kStopAgreementSteps);
      stop = s.group()->any(stop);
    }
    if (stop) return false;
    if (checkpoint_due) {
      next_checkpoint = next_multiple(steps, config.checkpoint_interval);
      s.write_latest();
    }
    if (eval_due) {
      next_eval = next_multiple(steps, config.eval_interval);
      if (s.leader()) s.evaluate_for_best();
    }
    return true;
  };

  const TrainResult result = s.train(hooks);
  s.write_latest();
  const bool interrupted = s.group() != nullptr ? s.group()->any(StopSignals::requested()) : StopSignals::requested();
  if (!s.leader()) {
    if (interrupted) return TrainOutcome::kInterrupted;
    return loop.steps() < config.steps ? TrainOutcome::kStopped : TrainOutcome::kFinished;
  }
  progress->finish(
      ProgressSnapshot{loop.steps() * world, loop.steps() * world * s.session.spec.frame_skip, last_score});
  if (interrupted) {
    fmt::print(stderr, "ivrl-train: interrupted at step {}; {} written; rerun the same command to resume\n",
               loop.steps() * world, s.latest);
    return TrainOutcome::kInterrupted;
  }
  if (loop.steps() < config.steps) {
    fmt::print(stderr, "ivrl-train: stopped at step {}{} (--stop-at); rerun the same command to resume\n",
               loop.steps() * world, world > 1 ? fmt::format(", {} per rank", loop.steps()) : "");
    return TrainOutcome::kStopped;
  }
  return s.finish(result) ? TrainOutcome::kFinished : TrainOutcome::kInterrupted;
}

}  // namespace ivrl::agents

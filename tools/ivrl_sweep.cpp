// ivrl-sweep GRID.yaml [--root DIR] [--jobs N] [--export DIR] [--stop-grace S] [--dry-run]: runs a grid of ordinary
// ivrl-train runs (one run directory ROOT/ENV/ALGO[@VARIANT]/seedS per cell, core/sweep_grid.h), at most N at a time,
// each a separate process. Every cell is resolved and checked before anything is written. The cores are split between
// the jobs: a job's torch and env threads are capped at cores / N (a cell resumed keeps the threads it started with, so
// its config still matches). Rerunning the same command resumes unfinished runs and skips finished ones (eval.json at
// the grid's steps); a failing run is reported and the others go on; SIGINT/SIGTERM stop every run at its next update
// (each writes checkpoints/latest; one still running S seconds later is killed) and exit 130. One sweep per root at a
// time. Nothing is written through a link put below --root or --export.

#include <fcntl.h>
#include <limits.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <string>
#include <thread>
#include <tuple>
#include <utility>
#include <vector>

#include "agents/train_config.h"
#include "core/config.h"
#include "core/csv_reader.h"
#include "core/files.h"
#include "core/job_pool.h"
#include "core/json_reader.h"
#include "core/lock_file.h"
#include "core/open_directory.h"
#include "core/progress.h"
#include "core/run_dir.h"
#include "core/signals.h"
#include "core/sweep_grid.h"
#include "core/text.h"
#include "core/usable_cores.h"
#include "core/yaml_document.h"
#include "envs/registry.h"
#include "tools/cli.h"
#include "tools/train_flags.h"

namespace {

using namespace ivrl;
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr const char* kRootMarker = ".ivrl-sweep";

struct SweepFlags {
  std::string grid, root, export_dir;
  int jobs = 0;
  double stop_grace_s = 300;  ///< after a stop, how long runs may take to write latest before SIGKILL
  bool dry_run = false;
};

/// Where a cell stands before this session.
enum class CellState { kNew, kPartial, kDone, kExported };

struct Cell {
  SweepCell cell;
  std::string run_dir;
  CellState state = CellState::kNew;
  bool export_finished = false;  ///< the export directory holds this cell's finished run: it is not overwritten
  std::vector<std::string> argv;
  std::string settings;  ///< the cell's resolved config (YAML) that stored runs and exports must match
};

const char* state_name(CellState s) {
  switch (s) {
    case CellState::kDone:
      return "done";
    case CellState::kExported:
      return "exported";
    case CellState::kPartial:
      return "resume";
    case CellState::kNew:
      break;
  }
  return "new";
}

/// ivrl-train next to this executable.
std::string train_program() {
  std::error_code error;
  const fs::path self = fs::read_symlink("/proc/self/exe", error);
  const fs::path train = (error ? fs::path(".") : self.parent_path()) / "ivrl-train";
  if (!fs::exists(train)) {
    throw IoError(
        fmt::format("{}: ivrl-train is not installed beside ivrl-sweep; build both (scripts/setup.sh)", train.string()),
        kExitFailure);
  }
  return train.string();
}

/// The steps eval.json records, when the run finished (ivrl-train writes eval.json last).
std::optional<double> finished_steps(const std::string& run_dir) {
  const std::string path = (fs::path(run_dir) / "eval.json").string();
  std::error_code error;
  if (!fs::is_regular_file(path, error)) return std::nullopt;
  try {
    const std::map<std::string, double> eval = read_json_numbers(path);
    if (const auto steps = eval.find("steps"); steps != eval.end()) return steps->second;
  } catch (const std::exception&) {  // ivrl's errors and the filesystem's
  }
  return std::nullopt;  // damaged: the run is redone from its checkpoint
}

/// The resolved TrainConfig of a cell with `sets` applied; errors name the cell.
agents::TrainConfig resolve_cell(const SweepGrid& grid, const SweepCell& cell, const std::vector<std::string>& sets,
                                 const std::string& source) {
  tools::TrainFlags flags;
  flags.algo = cell.algo;
  flags.env = cell.env;
  flags.steps = std::to_string(grid.steps);
  flags.seed = std::to_string(cell.seed);
  if (!grid.preset.empty()) {
    flags.preset = grid.preset;
    flags.preset_named = true;
  }
  flags.sets = sets;
  agents::TrainConfig config;
  ConfigSchema schema;
  config.describe(schema);
  try {
    flags.resolve(config, schema);
    envs::check_env_config(config.env);  // a known env, or a scenario file that parses
  } catch (const Error& e) {
    throw ConfigError(fmt::format("{}: run {}: {}", source, cell.dir, tools::one_line(e.what())));
  }
  return config;
}

/// The threads a cell runs with: those it started with when it resumes, else the preset's capped at `share`,
/// unless the grid (or the cell's variant) sets them.
std::vector<std::string> thread_sets(const agents::TrainConfig& resolved, const Cell& cell, int share) {
  const std::vector<std::string>& grid_sets = cell.cell.sets;
  const auto user_sets = [&](const std::string& key) {
    return std::any_of(grid_sets.begin(), grid_sets.end(),
                       [&](const std::string& s) { return s.rfind(key + "=", 0) == 0; });
  };
  int torch_threads = std::min(resolved.torch_threads, share);
  int env_threads = std::min(resolved.env_threads, share);
  if (cell.state == CellState::kPartial) {
    agents::TrainConfig stored;
    ConfigSchema schema;
    stored.describe(schema);
    load_yaml_file((fs::path(cell.run_dir) / "config.yaml").string(), schema);
    torch_threads = stored.torch_threads;
    env_threads = stored.env_threads;
    // A run resumes with the threads it started with (its config must match); a grid that sets others
    // now would fail the run only once its turn came.
    for (const auto& [key, was, now] : {std::tuple{"torch_threads", stored.torch_threads, resolved.torch_threads},
                                        std::tuple{"env_threads", stored.env_threads, resolved.env_threads}}) {
      if (user_sets(key) && was != now) {
        throw UsageError(
            fmt::format("{}: was started with {}={} and the grid sets {}; a resumed run keeps its "
                        "threads: set {}={} in the grid, or choose another --root",
                        cell.run_dir, key, was, now, key, was));
      }
    }
  }
  std::vector<std::string> sets;
  if (!user_sets("torch_threads")) sets.push_back(fmt::format("torch_threads={}", torch_threads));
  if (!user_sets("env_threads")) sets.push_back(fmt::format("env_threads={}", env_threads));
  return sets;
}

/// A resolved config as the YAML that check_same_settings compares.
std::string settings_yaml(const agents::TrainConfig& resolved) {
  agents::TrainConfig copy = resolved;
  ConfigSchema schema;
  copy.describe(schema);
  return to_yaml(schema);
}

/// Throws UsageError when the run directory `dir` holds a run made with other settings than `settings` (the
/// threads aside, which the sweep chooses): rerunning a changed grid on the same root must not mix settings.
void check_same_settings(const std::string& settings, const std::string& dir, const std::string& fix) {
  const std::string path = (fs::path(dir) / "config.yaml").string();
  const std::optional<agents::ConfigDifference> d = agents::config_difference(
      read_file(path, kMaxConfigFileBytes), path, settings, "the grid", {"steps", "torch_threads", "env_threads"});
  if (d) {
    throw UsageError(
        fmt::format("{}: holds a run made with other settings than the grid's (stored '{}', grid '{}'); "
                    "rerun the grid it was made with, or {}",
                    dir, d->stored, d->now, fix));
  }
}

/// Throws UsageError when a path the sweep would write for cell directory `dir` below `root` (the ENV and ALGO
/// directories, the run directory, and with `log` its .log beside it) is a symbolic link or the wrong kind of
/// file: a sweep writes only into directories of its own, never through a link.
void check_cell_paths(const std::string& root, const std::string& dir, bool log, const std::string& flag) {
  fs::path at = root;
  for (const fs::path& part : fs::path(dir)) {
    at /= part;
    const fs::file_status status = fs::symlink_status(at);
    if (!fs::exists(status)) break;
    if (fs::is_symlink(status) || !fs::is_directory(status)) {
      throw UsageError(fmt::format("{}: is {}, where the sweep keeps a run directory; remove it or choose another {}",
                                   at.string(), fs::is_symlink(status) ? "a symbolic link" : "not a directory", flag));
    }
  }
  if (!log) return;
  const fs::path log_path = fs::path(root) / (dir + ".log");
  const fs::file_status status = fs::symlink_status(log_path);
  if (fs::exists(status) && (fs::is_symlink(status) || !fs::is_regular_file(status))) {
    throw UsageError(fmt::format("{}: is {}, where the sweep writes the run's log; remove it or choose another {}",
                                 log_path.string(), fs::is_symlink(status) ? "a symbolic link" : "not a regular file",
                                 flag));
  }
}

/// Every cell resolved and checked, with its state and command; throws on the first bad one. A cell that
/// finished in `export_dir` (a run exported by an earlier sweep, maybe on another machine) is not run again,
/// and an exported run made with other settings than the grid's is refused, never overwritten.
std::vector<Cell> plan_cells(const SweepGrid& grid, const std::string& root, const std::string& source, int share,
                             const std::string& train, const std::string& export_dir) {
  std::vector<Cell> cells;
  for (const SweepCell& c : sweep_cells(grid)) {
    Cell cell{c, (fs::path(root) / c.dir).string(), CellState::kNew, false, {}, {}};
    const agents::TrainConfig resolved = resolve_cell(grid, c, c.sets, source);
    cell.settings = settings_yaml(resolved);
    check_cell_paths(root, c.dir, true, "--root");
    const std::optional<double> done = finished_steps(cell.run_dir);
    std::optional<double> exported;
    if (!export_dir.empty()) {
      check_cell_paths(export_dir, c.dir, false, "--export");
      const std::string exported_dir = (fs::path(export_dir) / c.dir).string();
      std::error_code error;
      if (fs::exists(fs::path(exported_dir) / "config.yaml")) {
        check_same_settings(cell.settings, exported_dir, "choose another --export");
      } else if (fs::exists(exported_dir) && !fs::is_empty(exported_dir, error)) {
        throw UsageError(
            fmt::format("{}: holds files but no config.yaml, so not a run that a sweep exported; an "
                        "export writes only into its own directories: move them, or choose "
                        "another --export",
                        exported_dir));
      }
      exported = finished_steps(exported_dir);
    }
    cell.export_finished = exported && *exported >= static_cast<double>(grid.steps);
    if (done && *done >= static_cast<double>(grid.steps)) {
      cell.state = CellState::kDone;
    } else if (cell.export_finished) {
      cell.state = CellState::kExported;
    } else if (fs::exists(fs::path(cell.run_dir) / "config.yaml")) {
      cell.state = CellState::kPartial;
    }
    if (cell.state == CellState::kDone || cell.state == CellState::kPartial) {
      check_same_settings(cell.settings, cell.run_dir, "choose another --root");
    }
    std::vector<std::string> sets = thread_sets(resolved, cell, share);
    sets.insert(sets.end(), c.sets.begin(), c.sets.end());
    resolve_cell(grid, c, sets, source);  // the threads are valid too
    cell.argv = {train,
                 "--algo",
                 c.algo,
                 "--env=" + c.env,  // one argument, whatever the name starts with
                 "--steps",
                 std::to_string(grid.steps),
                 "--seed",
                 std::to_string(c.seed),
                 "--run-dir",
                 cell.run_dir};
    if (!grid.preset.empty()) cell.argv.insert(cell.argv.end(), {"--preset", grid.preset});
    for (const std::string& s : sets) cell.argv.push_back("--set=" + s);
    cells.push_back(std::move(cell));
  }
  return cells;
}

/// The argv as one shell-readable line (for --dry-run and the log).
std::string command_line(const std::vector<std::string>& argv) {
  std::string line;
  for (const std::string& a : argv) {
    const bool plain = !a.empty() && std::all_of(a.begin(), a.end(), [](char c) {
      return std::isalnum(static_cast<unsigned char>(c)) || std::string_view("._-/=+,:@").find(c) != std::string::npos;
    });
    std::string quoted = "'";
    for (const char c : printable(a)) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
    line += (line.empty() ? "" : " ") + (plain ? a : quoted + "'");
  }
  return line;
}

/// Up to `bytes` of the regular file `path`, its last ones with `from_end`, else its first ("" when it is
/// missing, a link, or not a regular file): opened without following links or blocking (a FIFO planted at a
/// log's name would hang the sweep).
std::string file_part(const std::string& path, std::size_t bytes, bool from_end) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return "";
  struct stat info {};
  std::string part;
  if (::fstat(fd, &info) == 0 && S_ISREG(info.st_mode)) {
    const auto size = static_cast<std::size_t>(info.st_size);
    const std::size_t from = from_end && size > bytes ? size - bytes : 0;
    part.resize(std::min(bytes, size - from));
    const ssize_t got = ::pread(fd, part.data(), part.size(), static_cast<off_t>(from));
    part.resize(got > 0 ? static_cast<std::size_t>(got) : 0);
  }
  ::close(fd);
  return part;
}

/// The last non-empty line of a log (its last 4 KiB), printable.
std::string last_log_line(const std::string& path) {
  std::string tail = file_part(path, 4096, /*from_end=*/true);
  while (!tail.empty() && (tail.back() == '\n' || tail.back() == '\r')) tail.pop_back();
  const std::size_t cut = tail.find_last_of("\r\n");
  return printable(cut == std::string::npos ? tail : tail.substr(cut + 1));
}

/// "45,000/1,000,000 steps, 1,234 steps/s, score 5.20" from a running cell's progress.csv: its header and last
/// complete row only (the file grows for hours), values that are not finite counts shown as "?".
std::string progress_of(const Cell& cell, std::int64_t total) {
  const std::string path = (fs::path(cell.run_dir) / "progress.csv").string();
  std::string head = file_part(path, 64 << 10, /*from_end=*/false);
  if (const std::size_t newline = head.find('\n'); newline != std::string::npos) head.resize(newline + 1);
  if (head.empty() || head.back() != '\n') return "starting";
  std::string tail = file_part(path, 64 << 10, /*from_end=*/true);
  const std::size_t end = tail.find_last_of('\n');
  if (end == std::string::npos) return "starting";
  tail.resize(end);
  const std::size_t begin = tail.find_last_of('\n');
  const std::string row = begin == std::string::npos ? tail : tail.substr(begin + 1);
  if (row + "\n" == head || row.empty()) return "starting";
  try {
    const CsvTable table = parse_csv_numbers(head + row + "\n", path);
    if (table.rows.empty()) return "starting";
    const auto value = [&](const char* name) {
      const int col = table.column(name);
      return col < 0 ? std::nan("") : table.rows.back()[static_cast<std::size_t>(col)];
    };
    const auto count = [](double v) {  // a count in int64's range, else "?"
      return std::isfinite(v) && std::abs(v) < 9e18 ? format_count(static_cast<std::int64_t>(v)) : std::string("?");
    };
    std::string text = fmt::format("{}/{} steps", count(value("env_steps")), format_count(total));
    if (std::isfinite(value("agent_steps_per_s")))
      text += fmt::format(", {} steps/s", count(value("agent_steps_per_s")));
    if (std::isfinite(value("score_mean"))) text += fmt::format(", score {:.2f}", value("score_mean"));
    return text;
  } catch (const Error&) {
    return "progress.csv unreadable";
  }
}

/// What the sweep reports as it goes: event lines, and a status screen (a terminal) or a periodic summary.
class StatusBoard {
 public:
  StatusBoard(const std::vector<Cell>& cells, std::int64_t steps, const std::string& root)
      : cells_(cells), steps_(steps), root_(root), terminal_(is_terminal(stdout)), start_(Clock::now()) {}

  void event(const std::string& line) {
    const std::string stamped = fmt::format("[{}] {}", format_duration(elapsed()), line);
    if (terminal_) {
      recent_.push_back(stamped);
      if (recent_.size() > 8) recent_.erase(recent_.begin());
    } else {
      fmt::print("{}\n", stamped);
      std::fflush(stdout);
    }
  }

  /// Redraws the screen (a terminal: every 2 s and when `changed`) or prints a summary (otherwise: every
  /// 60 s); `running` are cell indices.
  void refresh(const std::vector<std::size_t>& running, const std::string& counts, bool changed) {
    if (terminal_ ? !changed && elapsed() - last_ < 2.0 : elapsed() - last_ < 60.0) return;
    print(running, counts);
  }

  /// The summary and the running cells, now.
  void print(const std::vector<std::size_t>& running, const std::string& counts) {
    last_ = elapsed();
    std::string text;
    if (terminal_) text += "\x1b[H\x1b[J";
    text += fmt::format("ivrl-sweep {}: {} ({})\n", root_, counts, format_duration(elapsed()));
    for (const std::size_t i : running) {
      text += fmt::format("  running  {:<40} {}\n", cells_[i].cell.dir, progress_of(cells_[i], steps_));
    }
    if (terminal_) {
      for (const std::string& r : recent_) text += "  " + r + "\n";
    }
    fmt::print("{}", text);
    std::fflush(stdout);
  }

 private:
  double elapsed() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }

  const std::vector<Cell>& cells_;
  std::int64_t steps_;
  std::string root_;
  bool terminal_;
  Clock::time_point start_;
  double last_ = -1e9;
  std::vector<std::string> recent_;
};

/// Copies a finished run's small outputs (config.yaml, progress.csv, eval.json) to `export_root`/ENV/ALGO/seedS,
/// each file atomically: what can be committed, and what ivrl-report reads. What another sweep exported there
/// since the plan is checked again: a finished export of the same settings is kept as it is, one of other
/// settings is refused. Returns the reason it could not ("" on success, or when kept): a failed export is
/// reported like a failed run and stops nothing.
std::string export_cell(const Cell& cell, const std::string& export_root, std::int64_t steps) {
  try {
    const fs::path to = fs::path(export_root) / cell.cell.dir;
    // Reached without following links, whatever was put below the export root since the plan, and locked:
    // another sweep exporting this cell now finishes first, and what it wrote is checked below.
    const OpenDirectory target(export_root, cell.cell.dir, /*create=*/true);
    target.lock_exclusive();
    if (fs::exists(to / "config.yaml")) {
      check_same_settings(cell.settings, to.string(), "choose another --export");
      const std::optional<double> finished = finished_steps(to.string());
      if (finished && *finished >= static_cast<double>(steps)) return "";
    }
    for (const char* name : {"config.yaml", "progress.csv", "eval.json"}) {
      const fs::path from = fs::path(cell.run_dir) / name;
      // The export is committed: a link's target (any file this user reads) must not end up there.
      if (fs::symlink_status(from).type() == fs::file_type::symlink)
        throw UsageError(fmt::format("{}: is a symbolic link; a run's files are its own", from.string()));
      target.write_file_atomic(name, read_file(from.string(), 64 << 20));
    }
    return "";
  } catch (const std::exception& e) {
    return fmt::format("export to {} failed: {}", printable(export_root), tools::one_line(e.what()));
  }
}

/// True when `inner` lies strictly inside `outer` (both as they resolve now, links followed).
bool strictly_inside(const fs::path& inner, const fs::path& outer) {
  std::error_code error;
  const fs::path a = fs::weakly_canonical(fs::absolute(inner), error);
  const fs::path b = fs::weakly_canonical(fs::absolute(outer), error);
  auto ai = a.begin();
  for (auto bi = b.begin(); bi != b.end(); ++bi, ++ai) {
    if (bi->empty()) continue;  // a trailing separator
    if (ai == a.end() || *ai != *bi) return false;
  }
  return ai != a.end() && !ai->empty();
}

/// Throws UsageError unless --export names a directory that can be made and written: no control characters,
/// not a file, its nearest existing folder writable (checked before any run, not after the first finishes).
void check_export_dir(const std::string& export_dir) {
  const std::string shown = printable(export_dir);
  if (has_control_characters(export_dir)) {
    throw UsageError(fmt::format("--export {}: contains a control character; choose another name", shown));
  }
  if (export_dir.size() >= PATH_MAX) {
    throw UsageError(
        fmt::format("--export: a path of {} bytes; at most {} are allowed", export_dir.size(), PATH_MAX - 1));
  }
  std::error_code error;
  if (fs::exists(export_dir, error) && !fs::is_directory(export_dir, error)) {
    throw UsageError(fmt::format("--export {}: exists and is not a directory; choose a directory", shown));
  }
  fs::path existing = fs::absolute(export_dir, error);
  while (!fs::exists(existing, error) && existing.has_relative_path()) existing = existing.parent_path();
  if (!fs::is_directory(existing, error) || ::access(existing.c_str(), W_OK) != 0) {
    throw UsageError(fmt::format("--export {}: {} is not a writable directory; choose another --export", shown,
                                 printable(existing.string())));
  }
}

/// Throws UsageError when --root or --export cannot be a directory of runs, or when one lies inside the other
/// (an export would land in a run directory, or runs among the exports); checked before anything is written.
void check_output_dirs(const std::string& root, const std::string& export_dir) {
  RunDir::check_path(root);
  if (fs::exists(root) && !fs::is_directory(root)) {
    throw UsageError(fmt::format("--root {}: exists and is not a directory; choose another --root", printable(root)));
  }
  if (export_dir.empty()) return;
  check_export_dir(export_dir);
  if (strictly_inside(export_dir, root) || strictly_inside(root, export_dir)) {
    throw UsageError(
        fmt::format("--export {} and --root {}: one lies inside the other; choose directories apart "
                    "(or the same one)",
                    printable(export_dir), printable(root)));
  }
}

/// Claims the sweep root: creates it, or accepts an empty directory or an earlier sweep's root, and locks it.
LockFile claim_root(const std::string& root) {
  const fs::path marker = fs::path(root) / kRootMarker;
  std::error_code error;
  if (fs::exists(root) && !fs::exists(fs::symlink_status(marker)) && !fs::is_empty(root, error)) {
    throw UsageError(
        fmt::format("--root {}: is not empty and is not a sweep root (it has no {}); choose a new or "
                    "empty --root",
                    root, kRootMarker));
  }
  fs::create_directories(root);
  std::string holder;
  std::optional<LockFile> lock = LockFile::try_lock(marker.string(), "ivrl sweep root", "sweep root's marker", &holder);
  if (!lock) {
    throw UsageError(
        fmt::format("--root {}: another ivrl-sweep{} is running on it; wait for it to end or choose "
                    "another --root",
                    root, holder.empty() ? "" : " (pid " + holder + ")"));
  }
  return std::move(*lock);
}

/// Waits (up to a minute) for runs that another process still holds, e.g. a killed sweep's runs writing
/// their last checkpoint; throws naming one that stays held.
void wait_for_busy_runs(const std::vector<Cell>& cells) {
  const auto deadline = Clock::now() + std::chrono::seconds(60);
  for (const Cell& cell : cells) {
    if (cell.state == CellState::kDone) continue;
    bool told = false;
    while (RunDir::busy(cell.run_dir)) {
      if (Clock::now() > deadline) {
        throw UsageError(
            fmt::format("{}: another process is still training in it; stop it or wait, then rerun", cell.run_dir));
      }
      if (!told) fmt::print("waiting for {} (another process is finishing in it)\n", cell.run_dir);
      told = true;
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
    }
  }
}

/// Throws UsageError when torchrun's world variables are set: every cell would inherit them and wait for a
/// rendezvous with ranks that never come (a sweep's runs are single processes).
// What a job's environment gets beyond ours: jobs that share the cores by design wait passively at OpenMP
// barriers (tools/openmp_policy.h), so none measures the load and starts LibTorch a second time to choose it;
// an OMP_WAIT_POLICY set already is kept, and one job at a time keeps libgomp's default.
std::vector<std::pair<std::string, std::string>> job_environment(int jobs) {
  if (jobs <= 1 || std::getenv("OMP_WAIT_POLICY") != nullptr) return {};
  return {{"OMP_WAIT_POLICY", "PASSIVE"}};
}

// Refuses a torchrun world in the environment: WORLD_SIZE other than 1, or RANK or LOCAL_RANK other than 0
// (a world of one is harmless; anything else would make every run fail its own check or wait for ranks).
void check_no_world() {
  for (const auto& [name, alone] :
       {std::pair<const char*, const char*>{"WORLD_SIZE", "1"}, {"RANK", "0"}, {"LOCAL_RANK", "0"}}) {
    const char* value = std::getenv(name);
    if (value == nullptr || std::string(value) == alone) continue;
    throw UsageError(
        fmt::format("environment variable {}={} is set (a torchrun world): a sweep's runs are single "
                    "processes that would inherit it; unset WORLD_SIZE, RANK and LOCAL_RANK",
                    name, printable(value)));
  }
}

int sweep(const SweepFlags& flags) {
  check_no_world();
  const std::string grid_text = read_file(flags.grid, kMaxConfigFileBytes);
  const SweepGrid grid = parse_sweep_grid(grid_text, flags.grid);
  const std::string stem = fs::path(flags.grid).stem().string();
  if (flags.root.empty() && !is_safe_name(stem)) {
    throw UsageError(
        fmt::format("{}: its name '{}' cannot name the default root runs/sweeps/NAME; rename the "
                    "file or pass --root DIR",
                    printable(flags.grid), printable(stem)));
  }
  const std::string root = flags.root.empty() ? (fs::path("runs/sweeps") / stem).string() : flags.root;
  const int cores = usable_cores();  // a container's CPU quota included
  const int jobs = flags.jobs > 0 ? flags.jobs : std::max(1, cores / 2);
  const int share = std::max(1, cores / jobs);
  const std::string train = train_program();
  check_output_dirs(root, flags.export_dir);
  // Planned before anything is written (bad input leaves no root), and again under the root's lock: a sweep
  // that held it until now may have finished or exported cells since.
  std::vector<Cell> cells = plan_cells(grid, root, flags.grid, share, train, flags.export_dir);
  std::optional<LockFile> lock;
  if (!flags.dry_run) {
    lock.emplace(claim_root(root));
    // Planned once the runs a killed sweep left behind have ended (they write their latest checkpoint).
    wait_for_busy_runs(plan_cells(grid, root, flags.grid, share, train, flags.export_dir));
    cells = plan_cells(grid, root, flags.grid, share, train, flags.export_dir);
  }
  const auto count = [&](CellState s) {
    return std::count_if(cells.begin(), cells.end(), [&](const Cell& c) { return c.state == s; });
  };
  fmt::print("ivrl-sweep {}: {} runs ({} done, {} to resume, {} new), {} at a time, {} of {} cores each\n", root,
             cells.size(), count(CellState::kDone) + count(CellState::kExported), count(CellState::kPartial),
             count(CellState::kNew), jobs, share, cores);
  const std::vector<std::pair<std::string, std::string>> job_env = job_environment(jobs);
  if (flags.dry_run) {
    std::string variables;  // as a shell line would set them
    for (const auto& [name, value] : job_env) variables += name + "=" + value + " ";
    for (const Cell& cell : cells) {
      fmt::print("{:<6} {}{}\n", state_name(cell.state), variables, command_line(cell.argv));
    }
    return kExitSuccess;
  }

  std::vector<JobSpec> specs;
  std::vector<std::size_t> cell_of;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (cells[i].state == CellState::kDone || cells[i].state == CellState::kExported) continue;
    fs::create_directories(fs::path(cells[i].run_dir).parent_path());
    JobSpec spec{cells[i].argv, cells[i].run_dir + ".log", job_env};
    spec.before_start = [&root, &cell = cells[i]]() -> std::string {  // a link put in since the plan
      try {
        check_cell_paths(root, cell.cell.dir, true, "--root");
      } catch (const Error& e) {
        return e.what();
      }
      return "";
    };
    specs.push_back(std::move(spec));
    cell_of.push_back(i);
  }
  write_file_atomic((fs::path(root) / "grid.yaml").string(), grid_text);
  std::vector<std::string> failures;
  if (!flags.export_dir.empty()) {
    for (const Cell& cell : cells) {
      if (cell.state != CellState::kDone || cell.export_finished) continue;
      const std::string why = export_cell(cell, flags.export_dir, grid.steps);
      if (!why.empty()) failures.push_back(fmt::format("{}: {}", cell.cell.dir, why));
    }
  }

  StopSignals::install();
  StatusBoard board(cells, grid.steps, root);
  JobPool pool(std::move(specs), jobs);
  std::size_t done = static_cast<std::size_t>(count(CellState::kDone) + count(CellState::kExported));
  std::size_t failed = failures.size(), stopped = 0;
  std::vector<std::size_t> started;
  const auto counts = [&] {
    return fmt::format("{} runs: {} done, {} running, {} failed, {} waiting", cells.size(), done, pool.running().size(),
                       failed, pool.waiting());
  };
  std::optional<Clock::time_point> stop_deadline;
  bool killed = false;
  while (!pool.finished()) {
    const std::vector<JobEnd> ends = pool.step(0.5);
    // After the step: a terminal's Ctrl-C reaches the runs too, and those that end at once are stopped runs.
    if (StopSignals::requested() && !pool.stopped()) {
      board.event("stopping: every run writes checkpoints/latest and exits");
      pool.stop(SIGTERM);
      stop_deadline =
          Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(flags.stop_grace_s));
    }
    if (stop_deadline && !killed && Clock::now() >= *stop_deadline && !pool.running().empty()) {
      std::string names;  // a run that hangs (or was stopped with SIGSTOP) must not hold the sweep for ever
      for (const std::size_t j : pool.running()) names += (names.empty() ? "" : ", ") + cells[cell_of[j]].cell.dir;
      board.event(
          fmt::format("still running {:.0f} s after the stop: {}; killing (SIGKILL): rerun to resume "
                      "from their last checkpoint",
                      flags.stop_grace_s, names));
      pool.stop(SIGKILL);
      killed = true;
    }
    for (const std::size_t j : pool.running()) {
      if (std::find(started.begin(), started.end(), j) == started.end()) {
        started.push_back(j);
        board.event(fmt::format("start {} ({})", cells[cell_of[j]].cell.dir, state_name(cells[cell_of[j]].state)));
      }
    }
    for (const JobEnd& end : ends) {
      const Cell& cell = cells[cell_of[end.index]];
      const std::optional<double> steps = finished_steps(cell.run_dir);
      const bool interrupted = (end.exit.exited && end.exit.status == kExitInterrupted) ||
                               (!end.exit.exited && (end.exit.signal == SIGINT || end.exit.signal == SIGTERM));
      if (end.ok() && steps && *steps >= static_cast<double>(grid.steps)) {
        const std::string why = flags.export_dir.empty() ? "" : export_cell(cell, flags.export_dir, grid.steps);
        if (why.empty()) {
          ++done;
        } else {  // finished, but not where it was asked to be: a rerun exports it
          ++failed;
          failures.push_back(fmt::format("{}: {}", cell.cell.dir, why));
        }
        board.event(fmt::format("done  {}{}", cell.cell.dir, why.empty() ? "" : " (" + why + ")"));
      } else if (pool.stopped() && (interrupted || (killed && !end.exit.exited && end.exit.signal == SIGKILL))) {
        ++stopped;
        board.event(fmt::format("stopped {} (rerun to resume)", cell.cell.dir));
      } else {
        ++failed;
        const std::string why = !end.start_error.empty() ? end.start_error
                                : end.ok()               ? "ended without eval.json"
                                           : end.exit.describe() + ": " + last_log_line(cell.run_dir + ".log");
        failures.push_back(fmt::format("{}: {} (log: {}.log)", cell.cell.dir, why, cell.run_dir));
        board.event(fmt::format("FAILED {}: {}", cell.cell.dir, why));
      }
    }
    std::vector<std::size_t> running_cells;
    for (const std::size_t j : pool.running()) running_cells.push_back(cell_of[j]);
    board.refresh(running_cells, counts(), !ends.empty());
  }
  board.print({}, counts());
  for (const std::string& f : failures) fmt::print(stderr, "ivrl-sweep: failed: {}\n", f);
  if (StopSignals::requested()) {
    fmt::print(stderr, "ivrl-sweep: interrupted ({} runs stopped); rerun the same command to resume\n", stopped);
    return kExitInterrupted;
  }
  if (failed == 0)
    fmt::print("results: {}/ENV/ALGO/seedS/ (a table with confidence intervals: ivrl-report {} --out DIR)\n", root,
               root);
  return failed > 0 ? kExitFailure : kExitSuccess;
}

}  // namespace

int main(int argc, char** argv) {
  return ivrl::tools::run_tool("ivrl-sweep", [&] {
    CLI::App app("ivrl-sweep: a grid of ordinary ivrl-train runs, N at a time (rerun resumes)", "ivrl-sweep");
    SweepFlags flags;
    app.add_option("grid", flags.grid, "the grid YAML: algos, envs, seeds, steps, optional preset, set and variants")
        ->required();
    app.add_option("--root", flags.root, "the sweep root (default runs/sweeps/GRID-NAME); one run dir per cell");
    app.add_option("--jobs", flags.jobs, "runs at a time (default: half the cores, at least 1)")
        ->check(CLI::Range(1, 256));
    app.add_option("--export", flags.export_dir,
                   "copy each finished run's config.yaml, progress.csv and eval.json to DIR/ENV/ALGO/seedS");
    app.add_option("--stop-grace", flags.stop_grace_s,
                   "after SIGINT/SIGTERM, seconds the runs get to write checkpoints/latest before SIGKILL (default "
                   "300)")
        ->check(CLI::Validator(
            [](std::string& text) {
              // CLI::Range lets "nan" through (no comparison fails): it meant SIGKILL at once
              const double value = std::strtod(text.c_str(), nullptr);
              return std::isfinite(value) ? std::string() : "give a number of seconds, 0 to 86400";
            },
            "FINITE"))
        ->check(CLI::Range(0.0, 86400.0));
    app.add_flag("--dry-run", flags.dry_run, "list the runs, their state and commands; write nothing");
    if (const int code = ivrl::tools::parse_command_line(app, argc, argv); code >= 0) return code;
    return sweep(flags);
  });
}

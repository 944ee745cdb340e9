#include "core/sweep_runs.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <optional>
#include <set>
#include <system_error>

#include "core/config.h"
#include "core/error.h"
#include "core/files.h"
#include "core/json_reader.h"
#include "core/memory.h"
#include "core/progress.h"
#include "core/sweep_grid.h"
#include "core/text.h"
#include "core/yaml_document.h"

namespace ivrl {

namespace {

namespace fs = std::filesystem;

/// The longest reason a damaged run is skipped for, in bytes of its message.
constexpr std::size_t kMaxReasonBytes = 300;

/// Whether `name` is a directory name a sweep makes: ENV, or ALGO[@VARIANT] (letters, digits, '_', '.', '-';
/// at most 100 characters each). Others (a newline, a 240-character name) would go raw into the report's
/// Markdown and figure names.
bool sweep_made_name(const std::string& name) {
  const std::size_t at = name.find('@');
  return is_safe_name(name.substr(0, at), 100) && (at == std::string::npos || is_safe_name(name.substr(at + 1), 100));
}

/// Refuses a run file that is a symbolic link: its target (anything this user can read) would end up in the
/// report or an export.
void check_not_a_link(const fs::path& file, const std::string& dir) {
  std::error_code error;
  if (fs::symlink_status(file, error).type() == fs::file_type::symlink) {
    throw UsageError(
        fmt::format("{}/{}: is a symbolic link; a run's files are its own", dir, file.filename().string()));
  }
}

/// The eval.json members the report reads.
constexpr const char* kEvalKeys[] = {
    "steps", "score_mean", "kills_mean", "episode_tics_mean", "final_health_mean", "final_ammo_mean", "goal_mean"};

/// Whether `column` of progress.csv is one the report averages (the others are not read).
bool reported_column(const std::string& column) {
  return column == "score_mean" || column == "innate_return_mean" || column.rfind("needs_", 0) == 0;
}

/// What read_sweep_runs has found so far: damaged runs are named as they are found.
class Findings {
 public:
  Findings(SweepRuns* sweep, const std::function<void(const std::string&)>& on_skipped)
      : sweep_(sweep), on_skipped_(on_skipped) {}
  void skip(const std::string& what, const std::string& why) {
    // One line of at most kMaxReasonBytes: a damaged file's first line can be megabytes long.
    const std::string line = why.substr(0, std::min(why.find('\n'), kMaxReasonBytes));
    sweep_->skipped.push_back(fmt::format("{}: {}", printable(what), printable(line)));
    if (on_skipped_) on_skipped_(sweep_->skipped.back());
  }

 private:
  SweepRuns* sweep_;
  const std::function<void(const std::string&)>& on_skipped_;
};

/// The subdirectories of `dir`, sorted. Symbolic links to directories are named in `links` (as `prefix` +
/// their name) and left out: a report reads only a sweep's own directories, as ivrl-sweep writes only into its
/// own. A directory that cannot be listed is named in `findings` (as `name`) and has none.
std::vector<fs::path> subdirectories(const fs::path& dir, const std::string& name, const std::string& prefix,
                                     std::vector<std::string>* links, Findings* findings) {
  std::vector<fs::path> dirs;
  std::error_code listing;
  fs::directory_iterator it(dir, listing);
  if (listing) {
    findings->skip(name, "cannot be listed: " + listing.message());
    return dirs;
  }
  for (const auto& entry : it) {
    std::error_code error;
    if (entry.symlink_status().type() == fs::file_type::directory) {
      dirs.push_back(entry.path());
    } else if (entry.is_symlink() && fs::is_directory(entry.path(), error)) {
      links->push_back(prefix + entry.path().filename().string());
    }
  }
  std::sort(dirs.begin(), dirs.end());
  return dirs;
}

/// What the report needs from a run's config.yaml, read leniently (keys other versions add or drop are
/// ignored), so that committed outputs stay readable.
struct RunIdentity {
  std::string env;  ///< env.name ("" in a config without it)
  std::string algo;
  std::int64_t seed = -1;
  std::int64_t steps = 0;
};

RunIdentity read_identity(const fs::path& path, const std::string& dir) {
  const std::string file = (path / "config.yaml").string();
  check_not_a_link(file, dir);
  const YAML::Node yaml = parse_yaml_document(read_file(file, kMaxConfigFileBytes), file);
  RunIdentity id;
  try {
    id.algo = yaml["algo"].as<std::string>();
    id.seed = yaml["seed"].as<std::int64_t>();
    id.steps = yaml["steps"].as<std::int64_t>();
    if (yaml["env"] && yaml["env"]["name"]) id.env = yaml["env"]["name"].as<std::string>();
  } catch (const YAML::Exception&) {
    throw UsageError(fmt::format("{}/config.yaml: needs algo, seed and steps", dir));
  }
  if (id.steps < 1) {  // ivrl-train refuses such a config; a run with one would count as finished at any step
    throw UsageError(fmt::format("{}/config.yaml: steps is {}; a run trains at least 1 step", dir, id.steps));
  }
  const std::string algo_dir = path.parent_path().filename().string();
  if (id.algo != sweep_algo_of(algo_dir) || fmt::format("seed{}", id.seed) != path.filename().string()) {
    throw UsageError(
        fmt::format("{}/config.yaml: is algo {} seed {}, which is not where it lies; move it to "
                    "ENV/{}[@VARIANT]/seed{}",
                    dir, printable(id.algo), id.seed, printable(id.algo), id.seed));
  }
  const std::string env_dir = path.parent_path().parent_path().filename().string();
  if (!id.env.empty() && sweep_env_dir_name(id.env) != env_dir) {
    throw UsageError(fmt::format("{}/config.yaml: is a run on env {}, which is not where it lies; move it to {}/{}/{}",
                                 dir, printable(id.env), printable(sweep_env_dir_name(id.env)), algo_dir,
                                 path.filename().string()));
  }
  return id;
}

}  // namespace

void check_progress(const CsvTable& table, const std::string& dir) {
  if (table.columns.empty() || table.columns[0] != "env_steps") {
    throw UsageError(fmt::format("{}/progress.csv: not a progress.csv (its first column is not env_steps)", dir));
  }
  double last = -1;
  for (std::size_t i = 0; i < table.rows.size(); ++i) {
    const double steps = table.rows[i][0];
    if (!std::isfinite(steps) || steps <= last || steps > 1e15) {
      throw UsageError(fmt::format("{}/progress.csv:{}: env_steps is not increasing; the file is damaged", dir, i + 2));
    }
    last = steps;
  }
  for (std::size_t c = 0; c < table.columns.size(); ++c) {
    if (!reported_column(table.columns[c])) continue;
    for (std::size_t i = 0; i < table.rows.size(); ++i) {
      const double v = table.rows[i][c];
      if (std::isfinite(v) && std::abs(v) > kMaxReportedMagnitude) {
        throw UsageError(fmt::format("{}/progress.csv:{}: {} is {}, beyond any score; the file is damaged", dir, i + 2,
                                     table.columns[c], v));
      }
    }
  }
}

namespace {

/// eval.json's numbers; throws naming the member when one the report reads is not a number or is out of range.
std::map<std::string, double> read_eval(const fs::path& file, const std::string& dir) {
  std::set<std::string> others;
  std::map<std::string, double> eval = read_json_numbers(file.string(), &others);
  for (const char* key : kEvalKeys) {
    if (others.count(key) != 0) {
      throw UsageError(fmt::format("{}/eval.json: '{}' is not a number; the file is damaged", dir, key));
    }
    const auto it = eval.find(key);
    if (it != eval.end() && !(std::abs(it->second) <= kMaxReportedMagnitude)) {
      throw UsageError(
          fmt::format("{}/eval.json: '{}' is {}, out of range; the file is damaged", dir, key, it->second));
    }
  }
  return eval;
}

/// The sweep root's runs exceed a bound: the report stops (unlike a damaged run, which is left out).
class SweepTooLarge : public UsageError {
 public:
  using UsageError::UsageError;
};

/// Reads one run directory (its parsed table's estimated memory added to `table_bytes`); nothing when it has
/// not finished: no eval.json, or one from fewer steps than the
/// run's total (a run resumed to a larger total keeps its old eval.json until it ends); then `unfinished`
/// names it.
std::optional<SweepRun> read_run(const fs::path& path, const std::string& dir, std::string* unfinished,
                                 std::uintmax_t* table_bytes) {
  const RunIdentity id = read_identity(path, dir);
  check_not_a_link(path / "progress.csv", dir);
  const std::string progress = (path / "progress.csv").string();
  const std::string text = read_file(progress, kMaxRunProgressBytes);
  *table_bytes += csv_table_bytes(text);
  if (*table_bytes > kMaxSweepTableBytes) {
    throw SweepTooLarge(
        fmt::format("its progress tables would take more than {} of memory (at {}); report on a "
                    "smaller sweep",
                    format_bytes(kMaxSweepTableBytes), dir));
  }
  SweepRun run{dir, parse_csv_numbers(text, progress), std::nan(""), {}};
  check_progress(run.progress, dir);
  const fs::path eval = path / "eval.json";
  check_not_a_link(eval, dir);
  std::error_code error;
  if (fs::is_regular_file(eval, error)) run.eval = read_eval(eval, dir);
  const auto steps = run.eval.find("steps");
  if (steps == run.eval.end() || !(steps->second >= static_cast<double>(id.steps))) {
    const double last_step = run.progress.rows.empty() ? 0 : run.progress.rows.back()[0];
    *unfinished = fmt::format("{} ({} of {} steps)", dir, format_count(static_cast<std::int64_t>(last_step)),
                              format_count(id.steps));
    return std::nullopt;
  }
  run.train_score = last_finite_value(run.progress, "score_mean");
  return run;
}

}  // namespace

SweepRuns read_sweep_runs(const std::string& root, const std::function<void(const std::string&)>& on_skipped) {
  if (!fs::is_directory(root)) {
    throw UsageError(fmt::format("{}: not a directory; give an ivrl-sweep root (its --root)", root));
  }
  SweepRuns sweep;
  Findings findings(&sweep, on_skipped);
  std::size_t seen = 0;
  std::uintmax_t bytes = 0;        // of the progress files read: the tables are kept in memory
  std::uintmax_t table_bytes = 0;  // their estimated memory
  std::vector<std::string> links;
  const auto has_run_file = [](const fs::path& seed, std::error_code& error) {
    for (const char* file : {"config.yaml", "eval.json", "progress.csv"}) {
      if (fs::exists(seed / file, error)) return true;
      if (error) return false;
    }
    return false;
  };
  std::error_code unlisted;
  if (fs::directory_iterator(root, unlisted); unlisted) {
    throw UsageError(fmt::format("{}: cannot be listed: {}", root, unlisted.message()));
  }
  const std::string odd_name = "is not a directory name a sweep makes (letters, digits, '_', '.', '-')";
  for (const fs::path& env : subdirectories(root, root, "", &links, &findings)) {
    const std::string env_name = env.filename().string();
    if (!sweep_made_name(env_name) || env_name.find('@') != std::string::npos) {
      findings.skip(env_name.substr(0, 100), odd_name);
      continue;
    }
    for (const fs::path& algo : subdirectories(env, env_name, env_name + "/", &links, &findings)) {
      const std::string algo_name = env_name + "/" + algo.filename().string();
      if (!sweep_made_name(algo.filename().string())) {
        findings.skip(algo_name.substr(0, 200), odd_name);
        continue;
      }
      for (const fs::path& seed : subdirectories(algo, algo_name, algo_name + "/", &links, &findings)) {
        const std::string dir = algo_name + "/" + seed.filename().string();
        std::error_code error;
        if (!has_run_file(seed, error)) {
          if (error) findings.skip(dir, "cannot be read: " + error.message());
          continue;
        }
        if (++seen > kMaxSweepCells) {
          throw UsageError(fmt::format("{}: holds more than {} runs; report on a smaller sweep", root, kMaxSweepCells));
        }
        const std::uintmax_t size = fs::file_size(seed / "progress.csv", error);
        const bool oversized = !error && size > kMaxRunProgressBytes;  // left out below, unread
        bytes += error || oversized ? 0 : size;
        if (bytes > kMaxSweepProgressBytes) {
          throw UsageError(fmt::format("{}: its progress.csv files exceed {} in all; report on a smaller sweep", root,
                                       format_bytes(kMaxSweepProgressBytes)));
        }
        try {
          if (oversized) {
            throw UsageError(fmt::format("{}/progress.csv: is larger than {}, more than any run logs", dir,
                                         format_bytes(kMaxRunProgressBytes)));
          }
          std::string unfinished;
          std::optional<SweepRun> run = read_run(seed, dir, &unfinished, &table_bytes);
          if (!run) {
            sweep.unfinished.push_back(unfinished);
            continue;
          }
          sweep.envs[env.filename().string()][algo.filename().string()].push_back(std::move(*run));
          ++sweep.finished;
        } catch (const SweepTooLarge& e) {
          throw UsageError(fmt::format("{}: {}", root, e.what()));
        } catch (const std::exception& e) {  // ivrl's errors and the filesystem's (a permission, say)
          findings.skip(dir, e.what());
        }
      }
    }
  }
  for (const std::string& link : links) {
    findings.skip(link, "is a symbolic link (a report reads only the sweep's own directories)");
  }
  return sweep;
}

std::uintmax_t csv_table_bytes(std::string_view text) {
  const auto rows = static_cast<std::uintmax_t>(std::count(text.begin(), text.end(), '\n')) + 1;
  return 4 * static_cast<std::uintmax_t>(text.size()) + 64 * rows;
}

double last_finite_value(const CsvTable& table, const std::string& column) {
  const int col = table.column(column);
  for (auto row = table.rows.rbegin(); col >= 0 && row != table.rows.rend(); ++row) {
    if (std::isfinite((*row)[static_cast<std::size_t>(col)])) return (*row)[static_cast<std::size_t>(col)];
  }
  return std::nan("");
}

}  // namespace ivrl

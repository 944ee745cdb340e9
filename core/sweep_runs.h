#pragma once
// The runs of a sweep root (ivrl-sweep's ROOT/ENV/ALGO[@VARIANT]/seedS run directories) as a report reads them:
// each finished run's progress table, last training score and eval.json numbers; unfinished runs listed; damaged
// ones (unreadable or missing files or directories, a config that is not where it lies, non-number or out-of-range
// values, an oversized progress.csv, a symbolic link) named with the reason and left out. Sizes are bounded before
// reading.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "core/csv_reader.h"

namespace ivrl {

/// One finished run of a sweep.
struct SweepRun {
  std::string dir;  ///< ENV/ALGO/seedS
  CsvTable progress;
  double train_score = std::numeric_limits<double>::quiet_NaN();  ///< the last finite score_mean (last 100 episodes)
  std::map<std::string, double> eval;                             ///< eval.json's numbers
};

/// The finished runs of one env, by algo directory name (ALGO or ALGO@VARIANT).
using AlgoRuns = std::map<std::string, std::vector<SweepRun>>;

/// What a sweep root holds.
struct SweepRuns {
  std::map<std::string, AlgoRuns> envs;  ///< by env directory name
  std::vector<std::string> unfinished;   ///< "ENV/ALGO/seedS (N of M steps)"
  std::vector<std::string> skipped;      ///< "ENV/ALGO/seedS: reason", damaged runs left out
  std::size_t finished = 0;
};

/// The most progress.csv bytes read from one root in all (the tables are kept in memory: kMaxSweepTableBytes
/// bounds that), and from one run (what ivrl-sweep --export copies).
inline constexpr std::uintmax_t kMaxSweepProgressBytes = std::uintmax_t{256} << 20;
inline constexpr std::uintmax_t kMaxRunProgressBytes = std::uintmax_t{64} << 20;
/// The most memory the parsed progress tables of one root may take, as estimated from each file before it is
/// parsed (a row costs ~64 bytes besides its values: a damaged file of short rows takes 30x its size).
inline constexpr std::uintmax_t kMaxSweepTableBytes = std::uintmax_t{2} << 30;

/// An upper bound of the memory parse_csv_numbers takes for `text`: 8 bytes per value (a value and its comma
/// take at least 2 bytes of text) and 64 per row.
std::uintmax_t csv_table_bytes(std::string_view text);

/// The largest magnitude a value a report averages may have (scores, kills, tics, health, ammo and needs
/// weights are far below it): a run with a larger one is damaged, not an outlier to average into infinity.
inline constexpr double kMaxReportedMagnitude = 1e12;

/// Every ENV/ALGO/seedS run directory under `root` (directories without config.yaml, progress.csv or eval.json
/// are not runs); `on_skipped` (if given) is told each damaged run as it is found, so what was found before a
/// refusal is still said. Throws UsageError when `root` is not a directory that can be listed or holds more
/// than kMaxSweepCells runs, kMaxSweepProgressBytes of progress files or tables of kMaxSweepTableBytes.
SweepRuns read_sweep_runs(const std::string& root, const std::function<void(const std::string&)>& on_skipped = {});

/// Throws UsageError naming `dir`/progress.csv and the line unless `table` is a run's progress: env_steps
/// first, finite, strictly increasing and at most 1e15; scores, innate returns and needs weights within
/// kMaxReportedMagnitude.
void check_progress(const CsvTable& table, const std::string& dir);

/// The last finite value of `column` in `table` (NaN when there is none or no such column).
double last_finite_value(const CsvTable& table, const std::string& column);

}  // namespace ivrl

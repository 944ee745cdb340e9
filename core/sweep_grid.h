#pragma once
// A sweep grid (DESIGN.md): algos x envs x seeds of ordinary training runs, read from YAML
//   algos: [ppo, iv-ppo]      envs: [defend_the_center]      seeds: [1, 2, 3]
//   steps: 1000000            preset: tuned (optional)        set: ["key=value", ...] (optional)
// and the cells it names, each with its own run directory ENV/ALGO/seedS under the sweep root.

#include <cstdint>
#include <string>
#include <vector>

namespace ivrl {

class ConfigSchema;

/// The grid file's fields.
struct SweepGrid {
  std::vector<std::string> algos;
  std::vector<std::string> envs;
  std::vector<std::int64_t> seeds;
  std::int64_t steps = 0;
  std::string preset;             ///< empty: ivrl-train's default (tuned)
  std::vector<std::string> sets;  ///< key=value overrides for every cell, applied last

  void describe(ConfigSchema& schema);
};

/// One run of the grid.
struct SweepCell {
  std::string algo;
  std::string env;  ///< as the grid names it (a built-in name or a scenario path)
  std::int64_t seed = 0;
  std::string dir;  ///< the run directory relative to the root: ENV/ALGO/seedS (ENV: a path's file stem)
};

/// The most cells one grid may name.
inline constexpr std::size_t kMaxSweepCells = 10000;

/// Parses grid YAML `text`; `source` names it in errors. Throws ConfigError (exit 2) naming the source and
/// the key for an unknown key, a missing or empty list, a repeated entry, steps < 1, an env whose directory
/// name would not be a plain name, two envs with the same directory name, a `set` of algo, env.name, seed or
/// steps (the grid's own axes), or more than kMaxSweepCells cells.
SweepGrid parse_sweep_grid(const std::string& text, const std::string& source);

/// The grid's cells, env-major then algo then seed, in the grid's order.
std::vector<SweepCell> sweep_cells(const SweepGrid& grid);

/// The directory name of an env entry: a built-in name as it is, a scenario path's file stem.
std::string sweep_env_dir_name(const std::string& env);

}  // namespace ivrl

#pragma once
// A sweep grid (DESIGN.md): algos x envs x seeds (x variants) of ordinary training runs, read from YAML
//   algos: [ppo, iv-ppo]      envs: [defend_the_center]      seeds: [1, 2, 3]
//   steps: 1000000            preset: tuned (optional)        set: ["key=value", ...] (optional)
//   variants:                 (optional: named override sets, one run each per algo, env and seed)
//     base: []
//     lr3e-4: ["ac.lr=0.0003", "ac.ent_coef=0.02"]
// and the cells it names, each with its own run directory ENV/ALGO/seedS under the sweep root, or
// ENV/ALGO@VARIANT/seedS when the grid has variants.

#include <cstdint>
#include <string>
#include <vector>

namespace ivrl {

class ConfigSchema;

/// One named set of overrides of a grid's variants axis.
struct SweepVariant {
  std::string name;               ///< a plain name (letters, digits, '.', '_', '-')
  std::vector<std::string> sets;  ///< key=value overrides, applied after the grid's `set`
};

/// The grid file's fields.
struct SweepGrid {
  std::vector<std::string> algos;
  std::vector<std::string> envs;
  std::vector<std::int64_t> seeds;
  std::int64_t steps = 0;
  std::string preset;                  ///< empty: ivrl-train's default (tuned)
  std::vector<std::string> sets;       ///< key=value overrides for every cell
  std::vector<SweepVariant> variants;  ///< in the file's order; empty: no variants axis

  /// The fields other than `variants` (a mapping of names, which the schema cannot describe).
  void describe(ConfigSchema& schema);
};

/// One run of the grid.
struct SweepCell {
  std::string algo;
  std::string env;  ///< as the grid names it (a built-in name or a scenario path)
  std::int64_t seed = 0;
  std::string variant;            ///< empty without a variants axis
  std::vector<std::string> sets;  ///< the grid's `set`, then the variant's
  std::string dir;  ///< the run directory relative to the root: ENV/ALGO[@VARIANT]/seedS (ENV: a path's stem)
};

/// The most variants one grid may name.
inline constexpr std::size_t kMaxSweepVariants = 64;

/// The most cells one grid may name.
inline constexpr std::size_t kMaxSweepCells = 10000;

/// Parses grid YAML `text`; `source` names it in errors. Throws ConfigError (exit 2) naming the source and
/// the key for an unknown key, a missing or empty list, a repeated entry, steps < 1, an env whose directory
/// name would not be a plain name, two envs with the same directory name, a `set` (or a variant's) of algo,
/// env.name, seed or steps (the grid's own axes), a variant name that is not a plain name, more than
/// kMaxSweepVariants variants, or more than kMaxSweepCells cells.
SweepGrid parse_sweep_grid(const std::string& text, const std::string& source);

/// The grid's cells, env-major then algo then variant then seed, in the grid's order.
std::vector<SweepCell> sweep_cells(const SweepGrid& grid);

/// The algorithm of a sweep's ALGO or ALGO@VARIANT directory name.
std::string sweep_algo_of(const std::string& dir_name);

/// The directory name of an env entry: a built-in name as it is, a scenario path's file stem.
std::string sweep_env_dir_name(const std::string& env);

}  // namespace ivrl

#include "core/sweep_grid.h"

#include <fmt/format.h>

#include <filesystem>
#include <set>

#include "core/config.h"
#include "core/error.h"
#include "core/text.h"

namespace ivrl {

namespace {

template <class T>
void check_list(const std::vector<T>& values, const std::string& key, const std::string& source) {
  if (values.empty()) {
    throw ConfigError(fmt::format("{}: '{}' is missing or empty; list at least one, e.g. {}: [{}]", source, key, key,
                                  key == "seeds"   ? "1"
                                  : key == "algos" ? "ppo"
                                                   : "defend_the_center"));
  }
  std::set<T> seen;
  for (const T& v : values) {
    if (!seen.insert(v).second) {
      throw ConfigError(
          fmt::format("{}: '{}' lists {} twice; list each once", source, key, printable(fmt::format("{}", v))));
    }
  }
}

}  // namespace

void SweepGrid::describe(ConfigSchema& schema) {
  schema.add("algos", &algos, "algorithms, one run each per env and seed").max_items(64);
  schema.add("envs", &envs, "environments: built-in names or scenario .yaml paths").max_items(64);
  schema.add("seeds", &seeds, "run seeds").min(0).max_items(1000);
  schema.add("steps", &steps, "agent steps of every run").min(1);
  schema.add("preset", &preset, "ivrl-train --preset for every run (empty: tuned)");
  schema.add("set", &sets, "key=value overrides for every run, applied last").max_items(256);
}

std::string sweep_env_dir_name(const std::string& env) {
  const bool path = env.find('/') != std::string::npos || (env.size() > 5 && env.rfind(".yaml") == env.size() - 5);
  return path ? std::filesystem::path(env).stem().string() : env;
}

SweepGrid parse_sweep_grid(const std::string& text, const std::string& source) {
  SweepGrid grid;
  ConfigSchema schema;
  grid.describe(schema);
  load_yaml_string(text, source, schema);
  check_list(grid.algos, "algos", source);
  check_list(grid.envs, "envs", source);
  check_list(grid.seeds, "seeds", source);
  if (grid.steps < 1)
    throw ConfigError(
        fmt::format("{}: 'steps' is missing; give the agent steps of every run, e.g. steps: 1000000", source));
  std::set<std::string> dirs;
  for (const std::string& env : grid.envs) {
    const std::string dir = sweep_env_dir_name(env);
    if (!is_safe_name(dir, 100)) {
      throw ConfigError(
          fmt::format("{}: envs: '{}' gives the directory name '{}'; name scenario files with letters, "
                      "digits, '.', '_' and '-', starting with a letter or digit",
                      source, printable(env), printable(dir)));
    }
    if (!dirs.insert(dir).second) {
      throw ConfigError(
          fmt::format("{}: envs: two entries share the directory name '{}'; rename one scenario file", source, dir));
    }
  }
  for (const std::string& algo : grid.algos) {
    if (!is_safe_name(algo, 100)) {
      throw ConfigError(fmt::format("{}: algos: '{}' is not an algorithm name", source, printable(algo)));
    }
  }
  for (const std::string& assignment : grid.sets) {
    const std::string key = assignment.substr(0, assignment.find('='));
    for (const char* axis : {"algo", "env.name", "seed", "steps"}) {
      if (key == axis) {
        throw ConfigError(
            fmt::format("{}: set: '{}' overrides what the grid itself sets; use algos, envs, seeds "
                        "or steps",
                        source, printable(assignment)));
      }
    }
  }
  const std::size_t cells = grid.algos.size() * grid.envs.size() * grid.seeds.size();
  if (cells > kMaxSweepCells) {
    throw ConfigError(fmt::format("{}: the grid names {} runs; at most {} are allowed, split it into several grids",
                                  source, cells, kMaxSweepCells));
  }
  return grid;
}

std::vector<SweepCell> sweep_cells(const SweepGrid& grid) {
  std::vector<SweepCell> cells;
  for (const std::string& env : grid.envs) {
    for (const std::string& algo : grid.algos) {
      for (const std::int64_t seed : grid.seeds) {
        cells.push_back(SweepCell{algo, env, seed, fmt::format("{}/{}/seed{}", sweep_env_dir_name(env), algo, seed)});
      }
    }
  }
  return cells;
}

}  // namespace ivrl

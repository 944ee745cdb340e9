#include "core/sweep_grid.h"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <set>

#include "core/config.h"
#include "core/error.h"
#include "core/text.h"
#include "core/yaml_document.h"

namespace ivrl {

namespace {

/// The most key=value overrides a grid's `set` or one variant may list.
constexpr std::size_t kMaxOverrides = 256;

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

// Refuses an override of the grid's own axes; `key` names where it was listed ("set", "variants: NAME").
void check_not_an_axis(const std::vector<std::string>& sets, const std::string& key, const std::string& source) {
  for (const std::string& assignment : sets) {
    const std::string field = assignment.substr(0, assignment.find('='));
    for (const char* axis : {"algo", "env.name", "seed", "steps"}) {
      if (field == axis) {
        throw ConfigError(
            fmt::format("{}: {}: '{}' overrides what the grid itself sets; use algos, envs, seeds "
                        "or steps",
                        source, key, printable(assignment)));
      }
    }
  }
}

// The variants mapping NAME: [key=value, ...] (a name with nothing after it has no overrides).
std::vector<SweepVariant> parse_variants(const YAML::Node& node, const std::string& source) {
  const std::string where = fmt::format("{}:{}", source, node.Mark().line + 1);
  if (!node.IsMap() || node.size() == 0) {
    throw ConfigError(
        fmt::format("{}: 'variants' must map names to override lists, e.g. variants: {{base: [], "
                    "lr3e-4: [\"ac.lr=0.0003\"]}}",
                    where));
  }
  if (node.size() > kMaxSweepVariants) {
    throw ConfigError(fmt::format("{}: 'variants' names {} variants; at most {} are allowed, split the grid", where,
                                  node.size(), kMaxSweepVariants));
  }
  std::vector<SweepVariant> variants;
  for (const auto& pair : node) {
    SweepVariant variant{pair.first.Scalar(), {}};
    const std::string at = fmt::format("{}:{}", source, pair.first.Mark().line + 1);
    if (!is_safe_name(variant.name, 64)) {
      throw ConfigError(
          fmt::format("{}: variants: '{}' is not a plain name; use letters, digits, '.', '_' and '-', "
                      "starting with a letter or digit",
                      at, printable(variant.name)));
    }
    const YAML::Node& list = pair.second;
    if (!list.IsNull() && !list.IsSequence()) {
      throw ConfigError(fmt::format("{}: variants: {}: give a list of key=value overrides, e.g. [\"ac.lr=0.0003\"]", at,
                                    variant.name));
    }
    if (list.size() > kMaxOverrides) {
      throw ConfigError(
          fmt::format("{}: variants: {}: {} overrides; at most {}", at, variant.name, list.size(), kMaxOverrides));
    }
    for (const auto& item : list) {
      if (!item.IsScalar()) {
        throw ConfigError(
            fmt::format("{}: variants: {}: every override is one \"key=value\" string", at, variant.name));
      }
      variant.sets.push_back(item.Scalar());
    }
    check_not_an_axis(variant.sets, "variants: " + variant.name, source);
    variants.push_back(std::move(variant));
  }
  return variants;
}

// `variants` is read by parse_variants before the schema loads the rest; an empty section names it among the
// allowed keys of an unknown-key message.
struct VariantsKey {
  void describe(ConfigSchema& /*schema*/) {}
};

}  // namespace

void SweepGrid::describe(ConfigSchema& schema) {
  schema.add("algos", &algos, "algorithms, one run each per env and seed").max_items(64);
  schema.add("envs", &envs, "environments: built-in names or scenario .yaml paths").max_items(64);
  schema.add("seeds", &seeds, "run seeds").min(0).max_items(1000);
  schema.add("steps", &steps, "agent steps of every run").min(1);
  schema.add("preset", &preset, "ivrl-train --preset for every run (empty: tuned)");
  schema.add("set", &sets, "key=value overrides for every run, applied last").max_items(kMaxOverrides);
  VariantsKey variants_key;
  schema.section("variants", &variants_key, "named override sets, one run each per algo, env and seed");
}

std::string sweep_env_dir_name(const std::string& env) {
  const bool path = env.find('/') != std::string::npos || (env.size() > 5 && env.rfind(".yaml") == env.size() - 5);
  return path ? std::filesystem::path(env).stem().string() : env;
}

SweepGrid parse_sweep_grid(const std::string& text, const std::string& source) {
  SweepGrid grid;
  ConfigSchema schema;
  grid.describe(schema);
  YAML::Node document = parse_yaml_document(text, source);
  if (document.IsMap()) {
    const YAML::Node& read = document;  // reading through a const node adds no key
    if (read["variants"]) {
      grid.variants = parse_variants(read["variants"], source);
      document.remove("variants");
    }
  }
  load_yaml_node(document, source, schema);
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
  check_not_an_axis(grid.sets, "set", source);
  const std::size_t cells =
      grid.algos.size() * grid.envs.size() * grid.seeds.size() * std::max<std::size_t>(1, grid.variants.size());
  if (cells > kMaxSweepCells) {
    throw ConfigError(fmt::format("{}: the grid names {} runs; at most {} are allowed, split it into several grids",
                                  source, cells, kMaxSweepCells));
  }
  return grid;
}

std::vector<SweepCell> sweep_cells(const SweepGrid& grid) {
  std::vector<SweepVariant> variants = grid.variants;
  if (variants.empty()) variants.push_back(SweepVariant{});  // no axis: one unnamed variant without overrides
  std::vector<SweepCell> cells;
  for (const std::string& env : grid.envs) {
    for (const std::string& algo : grid.algos) {
      for (const SweepVariant& variant : variants) {
        std::vector<std::string> sets = grid.sets;
        sets.insert(sets.end(), variant.sets.begin(), variant.sets.end());
        const std::string group = variant.name.empty() ? algo : algo + "@" + variant.name;
        for (const std::int64_t seed : grid.seeds) {
          cells.push_back(SweepCell{algo, env, seed, variant.name, sets,
                                    fmt::format("{}/{}/seed{}", sweep_env_dir_name(env), group, seed)});
        }
      }
    }
  }
  return cells;
}

std::string sweep_algo_of(const std::string& dir_name) {
  return dir_name.substr(0, dir_name.find('@'));
}

}  // namespace ivrl

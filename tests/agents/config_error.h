#pragma once
// A training config loaded from a user's YAML text and run through a check, for tests of config checks.

#include <string>

#include "agents/train_config.h"
#include "core/config.h"
#include "core/error.h"

namespace ivrl::agents {

/// Loads `yaml` as the user's file "user.yaml" for `algo`, applies the algorithm's switches and returns the
/// message of the ConfigError `check` throws ("" if none).
inline std::string config_error(const std::string& algo, const std::string& yaml,
                                void (*check)(const TrainConfig&, const ConfigSchema&)) {
  TrainConfig config;
  ConfigSchema schema;
  config.describe(schema);
  config.algo = algo;
  load_yaml_string(yaml, "user.yaml", schema);
  config.apply_algorithm();
  try {
    check(config, schema);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

}  // namespace ivrl::agents

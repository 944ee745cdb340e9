#pragma once
// Builds envs by name (DESIGN.md's ENV values) from one EnvConfig.

#include <string>
#include <vector>

#include "envs/cartpole.h"
#include "envs/vector_env.h"

namespace ivrl {
class ConfigSchema;
}

namespace ivrl::envs {

/// Which env to build and its per-env settings.
struct EnvConfig {
  std::string name = "cartpole";  ///< a built-in env name
  CartPoleConfig cartpole;        ///< settings used when name is cartpole

  void describe(ConfigSchema& schema);
};

/// The names `EnvConfig::name` accepts.
std::vector<std::string> builtin_env_names();

/// A factory for the env `config` names. Throws EnvError naming the value and the choices if unknown.
EnvFactory make_env_factory(const EnvConfig& config);

}  // namespace ivrl::envs

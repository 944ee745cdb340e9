#pragma once
// Builds envs by name (DESIGN.md's ENV values: cartpole, a built-in scenario, or a scenario file path)
// from one EnvConfig.

#include <string>
#include <vector>

#include "envs/cartpole.h"
#include "envs/frame_pipeline.h"
#include "envs/game/game_env.h"
#include "envs/vector_env.h"

namespace ivrl {
class ConfigSchema;
}

namespace ivrl::envs {

/// Which env to build and its per-env settings.
struct EnvConfig {
  std::string name = "cartpole";  ///< a built-in env, a built-in scenario, or a path to a scenario .yaml
  CartPoleConfig cartpole;        ///< used when name is cartpole
  game::GameEnvConfig game;       ///< used for scenarios
  FramePipelineConfig frames;     ///< preprocessing of pixel observations (off by default)

  void describe(ConfigSchema& schema);
};

/// The built-in names `EnvConfig::name` accepts (a scenario file path is accepted too).
std::vector<std::string> builtin_env_names();

/// A factory for the env `config` names; scenario files are parsed and art is generated once, then shared
/// by every env the factory builds. Throws EnvError naming the value and the choices if unknown.
EnvFactory make_env_factory(const EnvConfig& config);

}  // namespace ivrl::envs

#pragma once
// Builds envs by name (DESIGN.md's ENV values: cartpole, a built-in scenario, or a scenario file path)
// from one EnvConfig.

#include <string>
#include <vector>

#include "envs/cartpole.h"
#include "envs/frame_pipeline.h"
#include "envs/game/game_env.h"
#include "envs/lure.h"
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
  /// Not a config key: the scenario's YAML as captured when a run started (the run directory and every
  /// checkpoint keep a copy). When set, the env is built from it and `name`'s file is not read again, so an
  /// edited or moved scenario file changes nothing for an existing run.
  std::string scenario_text;

  void describe(ConfigSchema& schema);
};

/// The built-in names `EnvConfig::name` accepts (a scenario file path is accepted too).
std::vector<std::string> builtin_env_names();

/// True when `config` names a first-person scenario (built-in or a file), false for cartpole and lure.
bool is_scenario(const EnvConfig& config);

/// Why the env setting `key` (relative to an EnvConfig: "game.width", "cartpole.gravity") would be ignored by
/// the env `config` names, as "a CartPole setting, and the env is lure"; "" when it applies.
std::string inert_env_setting(const EnvConfig& config, const std::string& key);

/// The YAML text of the scenario `config` names: its captured scenario_text, the built-in's text, or the
/// file's contents (read once, at most 1 MiB); "" for an env without a scenario. Throws EnvError.
std::string scenario_text_of(const EnvConfig& config);

/// Checks what make_env_factory(config) checks before it builds an env (the frame pipeline's crop aside, which
/// needs a frame): the name is known or its scenario file parses, and the game settings are valid. Generates no
/// art. Throws EnvError.
void check_env_config(const EnvConfig& config);

/// A factory for the env `config` names; scenario files are parsed and art is generated once, then shared
/// by every env the factory builds. Throws EnvError naming the value and the choices if unknown.
EnvFactory make_env_factory(const EnvConfig& config);

}  // namespace ivrl::envs

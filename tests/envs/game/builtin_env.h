#pragma once
// A built-in scenario's GameEnv with its observation buffer, for tests that step the env or reach into
// its game.

#include <memory>
#include <string>
#include <vector>

#include "envs/game/game_env.h"
#include "envs/registry.h"

namespace ivrl::envs::game::testing {

struct BuiltinEnv {
  explicit BuiltinEnv(const std::string& name, std::uint64_t seed = 0) {
    EnvConfig config;
    config.name = name;
    env = make_env_factory(config)(0);
    obs.resize(env->spec().obs_bytes());
    env->reset(seed, slot());
  }
  ObsSlot slot() { return ObsSlot(obs.data(), obs.size()); }
  Game& game() { return dynamic_cast<GameEnv&>(*env).mutable_game(); }

  std::unique_ptr<Env> env;
  std::vector<std::uint8_t> obs;
};

}  // namespace ivrl::envs::game::testing

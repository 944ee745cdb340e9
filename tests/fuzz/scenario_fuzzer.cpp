// Fuzzes the scenario loader (envs/game/scenario.cpp through the strict YAML reader): any text either
// parses into a scenario whose env builds and steps, or is an EnvError. Nothing else may escape.

#include <cstddef>
#include <cstdint>
#include <string>

#include "core/error.h"
#include "envs/game/assets.h"
#include "envs/game/game_env.h"
#include "envs/game/scenario.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ivrl::envs::game;
  static const auto assets = make_assets();
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::shared_ptr<const Scenario> scenario;
  try {
    scenario = parse_scenario(text, "fuzz.yaml");
  } catch (const ivrl::EnvError&) {
    return 0;
  }
  // A scenario that loads must also build and play: a few steps with every action.
  GameEnvConfig settings;
  settings.width = 32;
  settings.height = 24;
  GameEnv env(scenario, assets, settings);
  std::vector<std::uint8_t> frame(env.spec().obs_bytes());
  env.reset(1, frame);
  for (int step = 0; step < 8; ++step) {
    if (env.step(step % env.spec().num_actions, frame).done()) env.reset(2, frame);
  }
  return 0;
}

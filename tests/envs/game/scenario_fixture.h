#pragma once
// Small hand-made scenarios for engine tests: an open square room with optional monsters, in YAML.

#include <memory>
#include <string>

#include "envs/game/game.h"
#include "envs/game/scenario.h"

namespace ivrl::envs::game::testing {

/// A 2048×2048 room centred on the origin, the player at the origin facing east with `ammo` bullets, and
/// the YAML list `monsters` (e.g. "[{class: Demon, position: [200, 0], health: 1}]").
inline std::string room_yaml(const std::string& monsters = "[]", int ammo = 50, const std::string& extra = "") {
  return "name: test_room\n"
         "buttons: [ATTACK, TURN_LEFT, TURN_RIGHT, MOVE_LEFT, MOVE_RIGHT, MOVE_FORWARD, MOVE_BACKWARD]\n"
         "map:\n  ceiling_height: 128\n  walls:\n    - loop: [[-1024, -1024], [1024, -1024], [1024, 1024], [-1024, "
         "1024]]\n"
         "player: {position: [0, 0], angle: 0, ammo: " +
         std::to_string(ammo) + "}\nrewards: {per_kill: 1, death_penalty: 1}\nmonsters: " + monsters + "\n" + extra +
         "utilities:\n  - {name: env_reward, quantity: reward, scale: 400}\n"
         "  - {name: health, quantity: health, scale: 100}\n  - {name: ammo, quantity: ammo, scale: 200}\n"
         "  - {name: kills, quantity: kills, scale: 1}\n";
}

inline std::shared_ptr<const Scenario> room(const std::string& monsters = "[]", int ammo = 50,
                                            const std::string& extra = "") {
  return parse_scenario(room_yaml(monsters, ammo, extra), "test_room.yaml");
}

/// Runs `tics` tics holding `input`.
inline void hold(Game& game, const TicInput& input, int tics) {
  for (int t = 0; t < tics; ++t) game.tick(input);
}

inline TicInput attack() {
  TicInput in;
  in.attack = true;
  return in;
}

}  // namespace ivrl::envs::game::testing

// The turret: fire at a monster in front, turn towards one to the side, scan left when none is in sight
// (a wall hides it, or it is dead), and refuse an action space without its buttons.

#include "envs/game/turret_policy.h"

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/error.h"
#include "envs/game/buttons.h"
#include "tests/envs/game/scenario_fixture.h"

namespace ivrl::envs::game {
namespace {

using testing::room;

const std::vector<std::string> kButtons = {"ATTACK", "TURN_LEFT", "TURN_RIGHT"};

/// A fresh game of `scenario`, reset and not yet ticked.
Game started(std::shared_ptr<const Scenario> scenario) {
  Game game(std::move(scenario));
  game.reset(0);
  return game;
}

std::string action_of(const Game& game) {
  return action_name(kButtons, TurretPolicy(kButtons).action(game));
}

TEST(TurretPolicy, FiresAtAMonsterInFrontAndTurnsTowardsOneToTheSide) {
  // The player at the origin faces east (angle 0); angles grow counter-clockwise, as TURN_LEFT turns.
  Game ahead = started(room("[{class: ZombieMan, position: [400, 10]}]"));
  EXPECT_EQ(action_of(ahead), "ATTACK");  // 1.4° off, inside the 3.5° floor of the tolerance
  Game left = started(room("[{class: ZombieMan, position: [300, 200]}]"));
  EXPECT_EQ(action_of(left), "TURN_LEFT");
  Game right = started(room("[{class: ZombieMan, position: [-300, -20]}]"));  // behind, a little to the right
  EXPECT_EQ(action_of(right), "TURN_RIGHT");
  // A close, wide monster is on target further off the aim than a far, thin one: 20 units of radius at 100
  // units is 11.3°, so one 10° off is hit; the same offset at 1000 units is not.
  Game near = started(room("[{class: ZombieMan, position: [98.5, 17.4]}]"));
  EXPECT_EQ(action_of(near), "ATTACK");
  Game far = started(room("[{class: ZombieMan, position: [984.8, 173.6]}]"));
  EXPECT_EQ(action_of(far), "TURN_LEFT");
}

TEST(TurretPolicy, AimsAtTheNearestVisibleMonster) {
  // One far ahead, one near on the right: the near one is the target.
  Game two = started(room("[{class: ZombieMan, position: [800, 0]}, {class: ZombieMan, position: [0, -150]}]"));
  EXPECT_EQ(action_of(two), "TURN_RIGHT");
  // A wall between the player and the near one: the far one is the target.
  const std::string wall = "    - line: [[-50, -60], [50, -60]]\n";
  std::string yaml =
      testing::room_yaml("[{class: ZombieMan, position: [800, 0]}, {class: ZombieMan, position: [0, -150]}]");
  yaml.insert(yaml.find("player:"), wall);
  Game hidden = started(parse_scenario(yaml, "wall.yaml"));
  EXPECT_EQ(action_of(hidden), "ATTACK");
}

TEST(TurretPolicy, ScansLeftWhenNothingIsInSight) {
  Game empty = started(room());
  EXPECT_EQ(action_of(empty), "TURN_LEFT");
  Game dead = started(room("[{class: ZombieMan, position: [400, 0]}]"));
  dead.damage_monster(0, 1000, kTargetPlayer);
  EXPECT_EQ(action_of(dead), "TURN_LEFT");
}

TEST(TurretPolicy, NeedsTurningAndShootingButtons) {
  EXPECT_NO_THROW(TurretPolicy({"MOVE_FORWARD", "TURN_RIGHT", "ATTACK", "TURN_LEFT"}));
  try {
    TurretPolicy({"MOVE_LEFT", "MOVE_RIGHT", "ATTACK"});
    FAIL() << "no throw";
  } catch (const EnvError& e) {
    EXPECT_NE(std::string(e.what()).find("TURN_LEFT is missing from [MOVE_LEFT, MOVE_RIGHT, ATTACK]"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace ivrl::envs::game

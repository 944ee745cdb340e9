// Player movement, turning and collision against ZDoom's constants.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>

#include "envs/game/game.h"
#include "tests/envs/game/scenario_fixture.h"

namespace ivrl::envs::game {
namespace {

using testing::hold;
using testing::room;

TEST(Player, ForwardThrustReachesTerminalSpeed) {
  Game game(room());
  game.reset(0);
  game.mutable_player().pos = {-1000, 0};
  TicInput forward;
  forward.move_forward = true;
  // velocity += 25·2048/65536 per tic, then ×0.90625: terminal 0.78125 / 0.09375 = 8.333 u/tic.
  game.tick(forward);
  EXPECT_NEAR(game.player().pos.x, -1000 + 0.78125, 1e-9);
  EXPECT_NEAR(game.player().vel.x, 0.78125 * 0.90625, 1e-9);
  hold(game, forward, 150);
  EXPECT_NEAR(game.player().vel.x / 0.90625, 25.0 / 3.0, 1e-3);
  EXPECT_NEAR(game.player().pos.y, 0.0, 1e-9);
}

// Walking from rest with MOVE_FORWARD (ViZDoom walks by default): thrust 25·2048/65536 = 0.78125 per tic,
// then friction 0.90625; the distances ZDoom's fixed-point P_MovePlayer/P_XYMovement give after N tics.
TEST(Player, WalkingFromRestCoversZDoomsDistances) {
  Game game(room());
  game.reset(0);
  TicInput forward;
  forward.move_forward = true;
  const std::pair<int, double> expected[] = {{1, 0.78}, {2, 2.27}, {5, 10.35}, {10, 32.88}, {35, 213.68}};
  int tics = 0;
  for (const auto& [n, distance] : expected) {
    hold(game, forward, n - tics);
    tics = n;
    EXPECT_NEAR(game.player().pos.x, distance, 0.01) << n << " tics";
  }
}

TEST(Player, StrafeTerminalSpeedIsEightUnitsPerTic) {
  Game game(room());
  game.reset(0);
  game.mutable_player().pos = {0, -1000};
  TicInput left;
  left.move_left = true;
  hold(game, left, 150);
  EXPECT_NEAR(game.player().vel.y / 0.90625, 8.0, 1e-3);  // facing east, left is +y
  EXPECT_GT(game.player().pos.y, -1000 + 150 * 7);
}

TEST(Player, FrictionStopsThePlayer) {
  Game game(room());
  game.reset(0);
  TicInput forward;
  forward.move_forward = true;
  hold(game, forward, 20);
  hold(game, TicInput{}, 60);
  EXPECT_EQ(game.player().vel.x, 0.0);
  const double x = game.player().pos.x;
  hold(game, TicInput{}, 5);
  EXPECT_EQ(game.player().pos.x, x);
}

// G_BuildTiccmd: turnheld grows before `turnheld < SLOWTURNTICS (6)`, so tics 1..5 turn at 320, then 640.
TEST(Player, SlowTurnForTheFirstFiveTicsThenNormal) {
  Game game(room());
  game.reset(0);
  TicInput left;
  left.turn_left = true;
  hold(game, left, 5);
  EXPECT_NEAR(radians_to_degrees(game.player().angle), 5 * 1.7578125, 1e-9);
  game.tick(left);
  EXPECT_NEAR(radians_to_degrees(game.player().angle), 5 * 1.7578125 + 3.515625, 1e-9);
  game.tick(TicInput{});  // releasing resets the rule
  game.tick(left);
  EXPECT_NEAR(radians_to_degrees(game.player().angle), 6 * 1.7578125 + 3.515625, 1e-9);
  TicInput both;
  both.turn_left = both.turn_right = true;
  const double before = game.player().angle;
  game.tick(both);
  EXPECT_EQ(game.player().angle, before);  // opposite turns cancel
}

TEST(Player, WallStopsAndSlides) {
  Game game(room());
  game.reset(0);
  game.mutable_player().pos = {1000, 0};
  game.mutable_player().angle = degrees_to_radians(30);  // into the east wall at an angle
  TicInput forward;
  forward.move_forward = true;
  hold(game, forward, 60);
  const Player& p = game.player();
  EXPECT_LE(p.pos.x, 1024 - 16 + 1e-9);  // the box never crosses the wall
  EXPECT_GT(p.pos.x, 1000);
  EXPECT_GT(p.pos.y, 150);  // slid north along the wall
}

// Only where a slide lands is checked: one longer than a direct move per axis (a diagonal knockback of
// (30, 30) along a 22.5° wall slid (36.2, 15.0)) could pass a thin wall. It is shortened along the wall.
TEST(Player, ASlideIsNoLongerPerAxisThanADirectMove) {
  Game game(
      parse_scenario("name: slide\nbuttons: [ATTACK]\nmap:\n  walls:\n"
                     "    - loop: [[-1024, -1024], [1024, -1024], [1024, 1024], [-1024, 1024]]\n"
                     // a slab whose south face is y = 30 + x tan 22.5° (closed: inside and outside stay as they are)
                     "    - loop: [[-300, -94.264068], [300, 154.264068], [300, 160.264068], [-300, -88.264068]]\n"
                     "player: {position: [0, 0]}\nutilities: [{name: kills, quantity: kills}]\n",
                     "slide.yaml"));
  game.reset(0);
  game.mutable_player().vel = {30, 30};
  const Vec2 before = game.player().pos;
  game.tick(TicInput{});
  const Vec2 moved = game.player().pos - before;
  EXPECT_NEAR(moved.x, 30, 1e-9);                                       // was 36.2
  EXPECT_NEAR(moved.y, 30 * std::tan(degrees_to_radians(22.5)), 1e-6);  // along the wall
}

// Medikits refill what damage_taken counts: in a long untimed episode it passed INT_MAX (signed overflow).
TEST(Player, TheHealthLostIsCountedPastTwoToTheThirtyOne) {
  Game game(room());
  game.reset(0);
  game.mutable_player().damage_taken = std::numeric_limits<std::int32_t>::max() - 5;
  game.damage_player(30, game.player().pos);
  EXPECT_EQ(game.player().damage_taken, std::int64_t{std::numeric_limits<std::int32_t>::max()} + 25);
}

TEST(Player, CornerStopsThePlayer) {
  Game game(room());
  game.reset(0);
  game.mutable_player().pos = {900, 900};
  game.mutable_player().angle = degrees_to_radians(45);
  TicInput forward;
  forward.move_forward = true;
  hold(game, forward, 120);
  EXPECT_NEAR(game.player().pos.x, 1024 - 16, 8.5);
  EXPECT_NEAR(game.player().pos.y, 1024 - 16, 8.5);
  EXPECT_LE(game.player().pos.x, 1024 - 16 + 1e-9);
  EXPECT_LE(game.player().pos.y, 1024 - 16 + 1e-9);
}

TEST(Player, MonstersBlockThePlayer) {
  Game game(room("[{class: Demon, position: [200, 0], speed: 0}]"));
  game.reset(0);
  TicInput forward;
  forward.move_forward = true;
  hold(game, forward, 60);
  // Demon box half-size 30 + player 16: the player's centre stops 46 units short of the demon's.
  EXPECT_LE(game.player().pos.x, 200 - 46 + 1e-9);
  EXPECT_GT(game.player().pos.x, 140);
}

}  // namespace
}  // namespace ivrl::envs::game

namespace ivrl::envs::game {
namespace {

TEST(GameVariables, ReportHealthAmmoKillsArmorPositionAndAngle) {
  Game game(testing::room("[{class: ZombieMan, position: [600, 0], health: 1, speed: 0}]"));
  game.reset(0);
  testing::hold(game, testing::attack(), 5);
  game.mutable_player().armor = 7;
  game.mutable_player().pos = {12.5, -3};
  game.mutable_player().angle = degrees_to_radians(-90);
  const GameVariables v = game.variables();
  EXPECT_EQ(v.health, 100);
  EXPECT_EQ(v.ammo2, 49);
  EXPECT_EQ(v.killcount, 1);
  EXPECT_EQ(v.armor, 7);
  EXPECT_EQ(v.position_x, 12.5);
  EXPECT_EQ(v.position_y, -3);
  EXPECT_NEAR(v.angle, 270, 1e-9);  // ViZDoom's ANGLE is in [0, 360)
}

}  // namespace
}  // namespace ivrl::envs::game

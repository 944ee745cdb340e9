// ViZDoom's other standard scenarios as shipped (envs/scenarios/): their set-up and level-script rules,
// checked against shared/reference/scenarios-standard.md.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "envs/game/game.h"
#include "tests/envs/game/builtin_env.h"
#include "tests/envs/game/scenario_fixture.h"

namespace ivrl::envs::game {
namespace {

using testing::attack;
using testing::BuiltinEnv;
using testing::hold;

int present_items(const Game& game, ItemKind kind) {
  return static_cast<int>(std::count_if(game.items().begin(), game.items().end(),
                                        [&](const Item& item) { return item.present && item.kind == kind; }));
}

// Steps `env` with `action` until the episode ends or `max_steps` pass; returns the last result.
StepResult step_until_done(BuiltinEnv& env, int action, int max_steps) {
  StepResult result;
  for (int s = 0; s < max_steps && !result.done(); ++s) result = env.env->step(action, env.slot());
  return result;
}

TEST(Basic, TheCacodemonAppearsOnTheFarWallAtARandomHeightAndNeverActs) {
  BuiltinEnv basic("basic");
  EXPECT_EQ(basic.env->spec().buttons, (std::vector<std::string>{"MOVE_LEFT", "MOVE_RIGHT", "ATTACK"}));
  Game& game = basic.game();
  EXPECT_EQ(game.scenario().skill, 5);
  EXPECT_EQ(game.scenario().episode_timeout, 300);
  EXPECT_EQ(game.tic(), 14);          // episode_start_time
  EXPECT_EQ(game.player().ammo, 50);  // the pistol's 50 bullets
  double sum = 0;
  double lowest = 1e9;
  double highest = -1e9;
  for (std::uint64_t seed = 0; seed < 400; ++seed) {
    game.reset(seed);
    ASSERT_EQ(game.monsters().size(), 1U);
    const Monster& caco = game.monsters()[0];
    EXPECT_EQ(caco.kind, MonsterKind::kCacodemon);
    EXPECT_DOUBLE_EQ(caco.pos.x, 0);
    sum += caco.pos.y;
    lowest = std::min(lowest, caco.pos.y);
    highest = std::max(highest, caco.pos.y);
  }
  EXPECT_NEAR(sum / 400, (224 - 161) / 2.0, 3 * 385 / std::sqrt(12.0 * 400));  // uniform on [-161, 224]
  EXPECT_GE(lowest, -161);
  EXPECT_LT(lowest, -140);
  EXPECT_LE(highest, 224);
  EXPECT_GT(highest, 200);
  // Idle to the timeout: it never moves, never hurts the player; every tic costs 1.
  basic.env->reset(3, basic.slot());
  const Vec2 where = game.monsters()[0].pos;
  const StepResult last = step_until_done(basic, 0, 1000);
  EXPECT_TRUE(last.truncated);
  EXPECT_EQ(last.episode.length_tics, 300);
  EXPECT_DOUBLE_EQ(last.episode.score, -(300 - 14));
  EXPECT_EQ(game.monsters()[0].pos, where);
  EXPECT_EQ(game.player().health, 100);
}

TEST(Basic, TheKillIsWorth106AndEndsTheEpisodeAndEveryBulletCostsFive) {
  BuiltinEnv basic("basic", 8);
  Game& game = basic.game();
  game.mutable_player().pos.y = game.monsters()[0].pos.y;  // line up with it
  const int fire = 1;                                      // ATTACK, the last button, is the lowest bit
  const StepResult last = step_until_done(basic, fire, 20);
  ASSERT_TRUE(last.terminated);
  EXPECT_TRUE(last.episode.goal);
  EXPECT_FALSE(last.episode.died);
  EXPECT_EQ(last.episode.kills, 1);
  const int shots = game.player().shots_fired;
  EXPECT_EQ(shots, 1);  // the first shot is accurate
  EXPECT_DOUBLE_EQ(last.episode.score, 106 - (game.tic() - 14) - 5.0 * shots);
}

TEST(TakeCover, ImpsStandOnTheEastWallAndOneMoreComesEverySixtyTics) {
  BuiltinEnv cover("take_cover");
  EXPECT_EQ(cover.env->spec().buttons, (std::vector<std::string>{"MOVE_LEFT", "MOVE_RIGHT"}));
  Game& game = cover.game();
  EXPECT_EQ(game.scenario().skill, 4);
  EXPECT_EQ(game.scenario().episode_timeout, 0);
  ASSERT_EQ(game.monsters_alive(), 3);
  EXPECT_DOUBLE_EQ(game.monsters()[0].pos.y, 20);
  EXPECT_DOUBLE_EQ(game.monsters()[1].pos.y, 278);
  EXPECT_DOUBLE_EQ(game.monsters()[2].pos.y, 652);
  game.mutable_player().health = 1000000;
  hold(game, TicInput{}, 60 - game.tic());  // tics 1..59
  EXPECT_EQ(game.monsters_alive(), 3);
  game.tick(TicInput{});  // tic 60: the first spawn (the spot is free this early)
  EXPECT_EQ(game.monsters_alive(), 4);
  // Tics 61..600: 9 more tries; a spot an imp already covers spawns nothing (ZDoom's ACS Spawn destroys a
  // thing that does not fit), so the wall fills ever more slowly.
  int alive = game.monsters_alive();
  for (int t = 61; t <= 600; ++t) {
    game.tick(TicInput{});
    EXPECT_GE(game.monsters_alive(), alive);
    EXPECT_LE(game.monsters_alive(), alive + 1);
    alive = game.monsters_alive();
  }
  EXPECT_GT(alive, 4);
  EXPECT_LE(alive, 3 + 10);
  for (std::size_t i = 0; i < game.monsters().size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      EXPECT_GE(std::abs(game.monsters()[i].pos.y - game.monsters()[j].pos.y), 40) << i << " " << j;  // no overlap
    }
  }
  for (const Monster& m : game.monsters()) {
    EXPECT_EQ(m.kind, MonsterKind::kDoomImp);
    EXPECT_DOUBLE_EQ(m.pos.x, 64);  // speed 0: they never leave the wall
    EXPECT_GE(m.pos.y, 20);
    EXPECT_LE(m.pos.y, 652);
  }
  EXPECT_LT(game.player().health, 1000000);  // and they throw fireballs
}

TEST(TakeCover, ThePlayerTakesSevenfoldDamageAndEarnsOnePerTic) {
  BuiltinEnv cover("take_cover");
  Game& game = cover.game();
  game.damage_player(10, game.player().pos);
  EXPECT_EQ(game.player().health, 100 - 70);
  EXPECT_EQ(game.player().weapon, Weapon::kNone);  // an emptied inventory: nothing to shoot with
  cover.env->reset(1, cover.slot());
  const StepResult first = cover.env->step(0, cover.slot());
  ASSERT_FALSE(first.done());
  EXPECT_FLOAT_EQ(first.reward, 4);  // +1 per tic at frame skip 4
  const StepResult last = step_until_done(cover, 0, 100000);
  EXPECT_TRUE(last.terminated);
  EXPECT_TRUE(last.episode.died);
  EXPECT_DOUBLE_EQ(last.episode.score, last.episode.length_tics - 1);  // tics after the 1 start tic
}

TEST(HealthGathering, TheAcidFloorDrainsEightEveryThirtyTwoTicsAndMedikitsKeepComing) {
  BuiltinEnv gathering("health_gathering");
  Game& game = gathering.game();
  EXPECT_EQ(gathering.env->spec().buttons, (std::vector<std::string>{"TURN_LEFT", "TURN_RIGHT", "MOVE_FORWARD"}));
  EXPECT_EQ(game.scenario().episode_timeout, 2100);
  EXPECT_EQ(game.tic(), 0);
  EXPECT_EQ(present_items(game, ItemKind::kMedkit), 16);
  std::set<std::pair<double, double>> spots;
  for (const Item& item : game.items()) {
    EXPECT_TRUE(game.map().inside(item.pos));
    spots.insert({item.pos.x, item.pos.y});
  }
  EXPECT_EQ(spots.size(), 16U);
  // Standing still (nothing spawns on the player): 8 damage on tics 0, 32, ...; a medikit on 30, 60, ...
  hold(game, TicInput{}, 31);
  EXPECT_EQ(game.player().health, 92);
  EXPECT_EQ(present_items(game, ItemKind::kMedkit), 17);
  hold(game, TicInput{}, 30);  // tics 31..60
  EXPECT_EQ(game.player().health, 84);
  EXPECT_EQ(present_items(game, ItemKind::kMedkit), 18);
  // A medikit gives 25 (up to 100).
  const Item& kit = *std::find_if(game.items().begin(), game.items().end(), [](const Item& i) { return i.present; });
  game.mutable_player().pos = kit.pos;
  game.mutable_player().health = 50;
  game.tick(TicInput{});
  EXPECT_GT(game.player().health, 50);
  EXPECT_EQ((game.player().health - 50) % 25, 0);  // 25 per medikit under the player (spots may overlap)
  // +1 per tic alive, -100 at death (13 hits from 100 health with no medikit).
  gathering.env->reset(5, gathering.slot());
  game.mutable_player().pos = {608, 608};
  const StepResult first = gathering.env->step(0, gathering.slot());
  EXPECT_FLOAT_EQ(first.reward, 4);
}

TEST(HealthGathering, DyingCostsAHundred) {
  BuiltinEnv gathering("health_gathering", 2);
  Game& game = gathering.game();
  game.mutable_player().health = 8;
  const StepResult last = step_until_done(gathering, 0, 10);  // the hit on tic 0 kills
  ASSERT_TRUE(last.terminated);
  EXPECT_TRUE(last.episode.died);
  EXPECT_EQ(last.episode.length_tics, 1);
  EXPECT_DOUBLE_EQ(last.episode.score, 1 - 100);
}

TEST(HealthGatheringSupreme, TheMazeTheSpotsTheSmallerMedikitsAndThePoison) {
  BuiltinEnv supreme("health_gathering_supreme");
  Game& game = supreme.game();
  EXPECT_EQ(game.map().walls().size(), 117U);
  EXPECT_EQ(present_items(game, ItemKind::kMedkit), 30);
  EXPECT_EQ(present_items(game, ItemKind::kPoison), 2);
  for (const Item& item : game.items()) EXPECT_TRUE(game.map().inside(item.pos));
  // Then, forever: a medikit and a vial, 25 tics, a medikit, 25 tics.
  game.mutable_player().health = 1000000;
  game.tick(TicInput{});
  EXPECT_EQ(present_items(game, ItemKind::kMedkit), 31);
  EXPECT_EQ(present_items(game, ItemKind::kPoison), 3);
  hold(game, TicInput{}, 25);
  EXPECT_EQ(present_items(game, ItemKind::kMedkit), 32);
  EXPECT_EQ(present_items(game, ItemKind::kPoison), 3);
  hold(game, TicInput{}, 25);
  EXPECT_EQ(present_items(game, ItemKind::kMedkit), 33);
  EXPECT_EQ(present_items(game, ItemKind::kPoison), 4);
  const auto& starts = game.scenario().player.starts;
  EXPECT_EQ(starts.size(), 12U);
  std::set<std::pair<double, double>> seen;
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    game.reset(seed);
    seen.insert({game.player().pos.x, game.player().pos.y});
  }
  EXPECT_EQ(seen.size(), 12U);
  // Medikits give 20 here, vials take 30.
  game.reset(0);
  game.mutable_player().health = 50;
  const auto kit = std::find_if(game.items().begin(), game.items().end(),
                                [](const Item& i) { return i.present && i.kind == ItemKind::kMedkit; });
  game.mutable_player().pos = kit->pos;
  const int before = game.player().health - 8;  // tic 0 also brings the floor's 8
  game.tick(TicInput{});
  EXPECT_GE(game.player().health, before + 20);  // 20 per medikit under the player (spots may overlap)
  EXPECT_EQ((game.player().health - before) % 20, 0);
}

TEST(MyWayHome, SeventeenStartsAndTheVestEndsTheEpisodeWithPlusOne) {
  BuiltinEnv home("my_way_home");
  Game& game = home.game();
  EXPECT_EQ(home.env->spec().num_actions, 32);
  EXPECT_EQ(game.scenario().skill, 5);
  EXPECT_EQ(game.scenario().player.starts.size(), 17U);
  for (const Vec2 start : game.scenario().player.starts) EXPECT_TRUE(game.map().inside(start));
  const StepResult idle = home.env->step(0, home.slot());
  EXPECT_FLOAT_EQ(idle.reward, -0.0004F);
  game.mutable_player().pos = {1040, -300};
  game.mutable_player().angle = -kPi / 2;
  const int forward = 1 << 2;  // MOVE_FORWARD is the third of five buttons
  const StepResult last = step_until_done(home, forward, 20);
  ASSERT_TRUE(last.terminated);
  EXPECT_TRUE(last.episode.goal);
  EXPECT_GT(last.reward, 1 - 0.0004 - 1e-6);  // +1, less 0.0001 for each tic of the step before the pickup
  EXPECT_LT(last.reward, 1.0F);
}

}  // namespace
}  // namespace ivrl::envs::game

// The shipped scenarios' rules, checked against shared/reference/scenarios.md.

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "envs/game/builtin_scenarios.h"
#include "envs/game/game.h"
#include "tests/envs/game/scenario_fixture.h"

namespace ivrl::envs::game {
namespace {

using testing::attack;
using testing::hold;

std::shared_ptr<const Scenario> builtin(const std::string& name) {
  for (const BuiltinText& s : builtin_scenarios()) {
    if (s.name == name) return parse_scenario(s.text, name + ".yaml");
  }
  return nullptr;
}

TEST(DefendTheCenter, MatchesTheReferenceSetUp) {
  const auto scenario = builtin("defend_the_center");
  ASSERT_NE(scenario, nullptr);
  EXPECT_EQ(scenario->buttons, (std::vector<std::string>{"TURN_LEFT", "TURN_RIGHT", "ATTACK"}));
  EXPECT_EQ(scenario->skill, 3);
  EXPECT_EQ(scenario->episode_start_time, 10);
  EXPECT_EQ(scenario->episode_timeout, 2100);
  EXPECT_EQ(scenario->player.ammo, 26);
  EXPECT_EQ(scenario->map->walls().size(), 16U);
  EXPECT_EQ(scenario->map->surfaces().ceiling_height, 300);
  EXPECT_EQ(scenario->map->surfaces().light, 210);
  ASSERT_EQ(scenario->monsters.size(), 5U);
  const MonsterKind kinds[] = {MonsterKind::kMarineChainsaw, MonsterKind::kDemon, MonsterKind::kMarineChainsaw,
                               MonsterKind::kDemon, MonsterKind::kMarineChainsaw};
  for (std::size_t i = 0; i < 5; ++i) {
    const MonsterSpawn& m = scenario->monsters[i];
    EXPECT_EQ(m.kind, kinds[i]);
    EXPECT_EQ(m.health, 1);
    EXPECT_NEAR(length(m.position), 735, 1e-9);
    EXPECT_NEAR(radians_to_degrees(std::atan2(m.position.y, m.position.x)), i <= 2 ? 72.0 * i : 72.0 * i - 360, 1e-9);
    EXPECT_NEAR(std::abs(wrap_angle(m.angle - angle_to(m.position, {0, 0}))), 0, 1e-9);  // facing the centre
  }
}

TEST(DefendTheCenter, KilledMonstersRespawnOnTheRingNinetyTicsLater) {
  Game game(builtin("defend_the_center"));
  game.reset(4);
  // Face the chainsaw marine at angle 0 (the player starts facing east) and shoot it.
  hold(game, attack(), 5);
  ASSERT_FALSE(game.alive(0));
  const int death = game.tic();
  EXPECT_TRUE(game.monsters()[0].present);  // it falls for kDeathTics...
  hold(game, TicInput{}, kDeathTics);
  EXPECT_FALSE(game.monsters()[0].present);  // ...then the body vanishes
  while (!game.alive(0) && game.tic() - death < 200) game.tick(TicInput{});
  ASSERT_TRUE(game.alive(0));
  EXPECT_EQ(game.tic() - death, 90);
  const Monster& back = game.monsters()[0];
  EXPECT_EQ(back.kind, MonsterKind::kMarineChainsaw);
  EXPECT_EQ(back.health, 1);
  EXPECT_NEAR(length(back.pos), 735, 1e-6);
  EXPECT_EQ(game.kills(), 1);
}

TEST(DefendTheCenter, PlayerDiesAndTheEpisodeEnds) {
  Game game(builtin("defend_the_center"));
  game.reset(1);
  int tics = 0;
  while (!game.episode_over() && tics < 5000) {
    game.tick(TicInput{});
    ++tics;
  }
  EXPECT_TRUE(game.player().dead);
  EXPECT_FALSE(game.timed_out());
  EXPECT_EQ(game.player().health, 0);
  const int tic = game.tic();
  game.tick(TicInput{});
  EXPECT_EQ(game.tic(), tic);  // nothing moves after the end
}

TEST(DefendTheLine, RespawnsGrowFourHealthPerLife) {
  Game game(builtin("defend_the_line"));
  game.reset(0);
  EXPECT_EQ(game.monsters()[0].health, 1);
  for (int life = 2; life <= 3; ++life) {
    game.damage_monster(0, 1000, kTargetPlayer);
    ASSERT_FALSE(game.alive(0));
    const int death = game.tic();
    while (!game.alive(0) && game.tic() - death < 200) game.tick(TicInput{});
    ASSERT_TRUE(game.alive(0));
    EXPECT_EQ(game.tic() - death, 91);  // killed between tics: back at the end of the 91st tic
    EXPECT_EQ(game.monsters()[0].health, 1 + 4 * (life - 1));
    EXPECT_EQ(game.monsters()[0].pos.x, 64);  // the same slot
    EXPECT_EQ(game.monsters()[0].pos.y, 90);
  }
}

TEST(DefendTheLine, AmmoRegeneratesOnePerTicUpToTwoHundred) {
  Game game(builtin("defend_the_line"));
  game.reset(0);
  const int after_start = game.player().ammo;
  EXPECT_EQ(after_start, 70 + 10);  // 50 + 20 at start, +1 for each of the 10 start tics
  game.tick(TicInput{});
  EXPECT_EQ(game.player().ammo, after_start + 1);
  game.mutable_player().ammo = 199;
  hold(game, TicInput{}, 5);
  EXPECT_EQ(game.player().ammo, 200);
}

TEST(DefendTheLine, ImpsStayAndDemonsCharge) {
  Game game(builtin("defend_the_line"));
  game.reset(0);
  hold(game, TicInput{}, 60);
  EXPECT_EQ(game.monsters()[0].pos.x, 64);
  EXPECT_LT(game.monsters()[3].pos.x, 0);
}

TEST(Timeout, EndsTheEpisodeAtTheTimeout) {
  auto scenario =
      parse_scenario(testing::room_yaml("[]", 50, "episode_timeout: 50\nepisode_start_time: 10\n"), "t.yaml");
  Game game(scenario);
  game.reset(0);
  EXPECT_EQ(game.tic(), 10);
  hold(game, TicInput{}, 39);
  EXPECT_FALSE(game.episode_over());
  game.tick(TicInput{});
  EXPECT_TRUE(game.timed_out());
  EXPECT_TRUE(game.episode_over());
}

}  // namespace
}  // namespace ivrl::envs::game

namespace ivrl::envs::game {
namespace {

std::shared_ptr<const Scenario> room_with_rewards(const std::string& rewards) {
  std::string yaml = testing::room_yaml();
  const std::string from = "rewards: {per_kill: 1, death_penalty: 1}";
  yaml.replace(yaml.find(from), from.size(), "rewards: " + rewards);
  return parse_scenario(yaml, "rewards.yaml");
}

TEST(Rewards, ProgressAlongAnAxisPaysPerUnit) {
  Game game(room_with_rewards("{progress: {axis: x, per_unit: 2}}"));
  game.reset(0);
  TicInput forward;
  forward.move_forward = true;
  testing::hold(game, forward, 30);
  EXPECT_GT(game.player().pos.x, 100);
  EXPECT_NEAR(game.scenario_reward(), 2 * game.player().pos.x, 1e-9);
  TicInput back;
  back.move_backward = true;
  testing::hold(game, back, 60);
  EXPECT_NEAR(game.scenario_reward(), 2 * game.player().pos.x, 1e-9);  // moving back costs reward
}

TEST(Rewards, ProgressTowardAPointPaysTheDistanceGained) {
  Game game(room_with_rewards("{progress: {point: [0, 500]}}"));
  game.reset(0);
  TicInput forward;
  forward.move_forward = true;
  testing::hold(game, forward, 20);  // facing east: moving across, slightly away from the point
  EXPECT_NEAR(game.scenario_reward(), 500 - distance(game.player().pos, {0, 500}), 1e-9);
  EXPECT_LT(game.scenario_reward(), 0);
}

TEST(Rewards, BadProgressIsRejected) {
  EXPECT_THROW(room_with_rewards("{progress: {axis: z}}"), EnvError);
  EXPECT_THROW(room_with_rewards("{progress: {per_unit: 1}}"), EnvError);
  EXPECT_THROW(room_with_rewards("{progress: {axis: x, point: [0, 0]}}"), EnvError);
}

TEST(Visuals, KilledMonstersFallThenVanishAndShotsLeaveEffects) {
  Game game(
      testing::room("[{class: ZombieMan, position: [600, 0], health: 1, speed: 0}]", 50, "corpses_vanish: true\n"));
  game.reset(0);
  testing::hold(game, testing::attack(), 5);
  ASSERT_FALSE(game.alive(0));
  EXPECT_TRUE(game.monsters()[0].present);  // still visible while it falls
  int blood = 0;
  for (const Effect& effect : game.effects()) blood += effect.tics_left > 0 && effect.kind == EffectKind::kBlood;
  EXPECT_EQ(blood, 1);
  testing::hold(game, TicInput{}, kDeathTics);
  EXPECT_FALSE(game.monsters()[0].present);
  for (int t = 0; t < 40 && game.player().ammo == 49; ++t) game.tick(testing::attack());
  ASSERT_EQ(game.player().ammo, 48);  // the next bullet hits the far wall: a puff
  int puffs = 0;
  for (const Effect& effect : game.effects()) puffs += effect.tics_left > 0 && effect.kind == EffectKind::kPuff;
  EXPECT_EQ(puffs, 1);
}

}  // namespace
}  // namespace ivrl::envs::game

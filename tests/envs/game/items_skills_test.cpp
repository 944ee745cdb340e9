// Items and their caps, armor, skills, the remaining monster attacks, infighting and random spawns.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "envs/game/game.h"
#include "envs/registry.h"
#include "tests/envs/game/builtin_env.h"
#include "tests/envs/game/scenario_fixture.h"

namespace ivrl::envs::game {
namespace {

using testing::attack;
using testing::hold;

std::shared_ptr<const Scenario> room_with(const std::string& monsters, const std::string& extra,
                                          const std::string& player_extra = "") {
  std::string yaml = testing::room_yaml(monsters, 50, extra);
  const std::string from = "player: {position: [0, 0], angle: 0, ammo: 50";
  yaml.replace(yaml.find(from), from.size(), from + player_extra);
  return parse_scenario(yaml, "room.yaml");
}

TEST(Armor, GreenArmorAbsorbsAThird) {
  Game game(room_with("[]", "", ", armor: 100"));
  game.reset(0);
  game.damage_player(30, {100, 0});
  EXPECT_EQ(game.player().health, 80);
  EXPECT_EQ(game.player().armor, 90);
  game.mutable_player().armor = 2;
  game.damage_player(30, {100, 0});
  EXPECT_EQ(game.player().health, 52);  // only the 2 points left absorbed
  EXPECT_EQ(game.player().armor, 0);
}

TEST(Items, HealthAmmoAndArmorPickupsRespectTheirCaps) {
  Game game(room_with("[]",
                      "items: [{class: Medikit, position: [100, 0]}, {class: Clip, position: [200, 0]},"
                      " {class: GreenArmor, position: [300, 0]}, {class: Stimpack, position: [400, 0]}]\n"));
  game.reset(0);
  game.mutable_player().health = 90;
  game.mutable_player().ammo = 195;
  game.mutable_player().pos = {100, 0};
  game.tick(TicInput{});
  EXPECT_EQ(game.player().health, 100);  // +25, capped at 100
  EXPECT_FALSE(game.items()[0].present);
  game.mutable_player().pos = {200, 0};
  game.tick(TicInput{});
  EXPECT_EQ(game.player().ammo, 200);  // +10, capped at 200
  game.mutable_player().pos = {300, 0};
  game.tick(TicInput{});
  EXPECT_EQ(game.player().armor, 100);
  game.mutable_player().pos = {400, 0};  // full health: the stimpack stays
  game.tick(TicInput{});
  EXPECT_TRUE(game.items()[3].present);
  game.mutable_player().health = 50;
  game.tick(TicInput{});
  EXPECT_EQ(game.player().health, 60);
  EXPECT_FALSE(game.items()[3].present);
}

TEST(Items, FullAmmoLeavesTheClipAndItemsRespawn) {
  Game game(room_with("[]", "items: [{class: ClipBox, position: [100, 0], respawn: 20}]\n"));
  game.reset(0);
  game.mutable_player().ammo = 200;
  game.mutable_player().pos = {100, 0};
  game.tick(TicInput{});
  EXPECT_TRUE(game.items()[0].present);
  game.mutable_player().ammo = 100;
  game.tick(TicInput{});
  EXPECT_EQ(game.player().ammo, 150);
  EXPECT_FALSE(game.items()[0].present);
  game.mutable_player().pos = {-300, 0};
  hold(game, TicInput{}, 20);
  EXPECT_TRUE(game.items()[0].present);
}

TEST(Skills, SkillOneHalvesDamageAndDoublesAmmo) {
  Game game(room_with("[]", "skill: 1\nitems: [{class: Clip, position: [100, 0]}]\n"));
  game.reset(0);
  EXPECT_EQ(game.player().ammo, 100);  // 50 × 2
  game.damage_player(30, {100, 0});
  EXPECT_EQ(game.player().health, 85);
  game.mutable_player().ammo = 0;
  game.mutable_player().pos = {100, 0};
  game.tick(TicInput{});
  EXPECT_EQ(game.player().ammo, 20);
}

TEST(Skills, DamageFactorMultipliesDamageTaken) {
  Game game(room_with("[]", "", ", damage_factor: 2"));
  game.reset(0);
  game.damage_player(12, {100, 0});
  EXPECT_EQ(game.player().health, 76);
}

TEST(Skills, SkillFiveMakesDemonsAndProjectilesFast) {
  Game game(
      room_with("[{class: Demon, position: [-800, 0], angle: 0}, {class: DoomImp, position: [600, 0], "
                "angle: 180, speed: 0}]",
                "skill: 5\n"));
  game.reset(0);
  EXPECT_EQ(game.monsters()[0].reaction_time, 0);
  hold(game, TicInput{}, 12);
  const double start = game.monsters()[0].pos.x;
  hold(game, TicInput{}, 20);
  EXPECT_NEAR(game.monsters()[0].pos.x - start, 200, 20.01);  // 10 units every tic instead of every 2
  bool fast_ball = false;
  for (int t = 0; t < 200 && !fast_ball; ++t) {
    game.tick(TicInput{});
    for (const Projectile& p : game.projectiles()) fast_ball |= p.active && std::abs(length(p.vel) - 20) < 1e-9;
  }
  EXPECT_TRUE(fast_ball);
}

TEST(Skills, NightmareBringsTheDeadBackAfterTwelveSeconds) {
  Game game(room_with("[{class: ZombieMan, position: [600, 0], health: 1, speed: 0, angle: 0}]", "skill: 5\n"));
  game.reset(0);
  game.damage_monster(0, 100, kTargetPlayer);
  ASSERT_FALSE(game.alive(0));
  hold(game, TicInput{}, 12 * 35 - 1);
  EXPECT_FALSE(game.alive(0));
  int waited = 0;
  while (!game.alive(0) && waited < 20000) {
    game.tick(TicInput{});
    ++waited;
  }
  ASSERT_TRUE(game.alive(0));
  EXPECT_EQ(game.monsters()[0].pos.x, 600);
  EXPECT_EQ(game.monsters()[0].health, 1);
}

TEST(Monsters, ShotgunGuyFiresThreePellets) {
  std::vector<int> volleys;
  for (int seed = 0; seed < 100; ++seed) {
    Game game(room_with("[{class: ShotgunGuy, position: [120, 0], speed: 0, angle: 180}]", ""));
    game.reset(static_cast<std::uint64_t>(seed));
    int last = game.player().health;
    for (int t = 0; t < 80 && !game.player().dead; ++t) {
      game.tick(TicInput{});
      if (game.player().health != last) {
        volleys.push_back(last - game.player().health);
        last = game.player().health;
      }
    }
  }
  ASSERT_FALSE(volleys.empty());
  EXPECT_GT(*std::max_element(volleys.begin(), volleys.end()), 15);  // more than one pellet's maximum
  EXPECT_LE(*std::max_element(volleys.begin(), volleys.end()), 45);
  for (int d : volleys) EXPECT_EQ(d % 3, 0);
}

TEST(Monsters, ChaingunGuyKeepsFiringEveryFourTics) {
  Game game(room_with("[{class: ChaingunGuy, position: [60, 0], speed: 0, angle: 180}]", "", ", health: 1000"));
  game.reset(4);
  std::vector<int> tics;
  int last = game.player().health;
  for (int t = 0; t < 200; ++t) {
    game.tick(TicInput{});
    game.mutable_player().vel = {0, 0};  // stay in front of it
    game.mutable_player().pos = {0, 0};
    if (game.player().health != last) {
      tics.push_back(game.tic());
      last = game.player().health;
    }
  }
  int four_apart = 0;
  for (std::size_t i = 1; i < tics.size(); ++i) four_apart += tics[i] - tics[i - 1] == 4 ? 1 : 0;
  EXPECT_GE(four_apart, 5);
}

TEST(Monsters, HellKnightClawsUpCloseAndThrowsBallsFromAfar) {
  Game close(room_with("[{class: HellKnight, position: [50, 0], speed: 0, angle: 180}]", "", ", health: 1000"));
  close.reset(1);
  int last = close.player().health;
  int hits = 0;
  for (int t = 0; t < 100; ++t) {
    close.tick(TicInput{});
    close.mutable_player().vel = {0, 0};
    close.mutable_player().pos = {0, 0};
    if (close.player().health != last) {
      EXPECT_GE(last - close.player().health, 10);
      EXPECT_LE(last - close.player().health, 80);
      EXPECT_EQ((last - close.player().health) % 10, 0);
      last = close.player().health;
      ++hits;
    }
  }
  EXPECT_GT(hits, 0);
  Game far(room_with("[{class: HellKnight, position: [500, 0], speed: 0, angle: 180}]", ""));
  far.reset(2);
  bool ball = false;
  for (int t = 0; t < 300 && !ball; ++t) {
    far.tick(TicInput{});
    for (const Projectile& p : far.projectiles()) ball |= p.active && std::abs(length(p.vel) - 15) < 1e-9;
  }
  EXPECT_TRUE(ball);
}

TEST(Monsters, AMonsterHurtByAnotherTurnsOnIt) {
  Game game(
      room_with("[{class: DoomImp, position: [600, 0], speed: 0, angle: 180},"
                " {class: Demon, position: [300, 0], speed: 0, angle: 0, health: 1000}]",
                ""));
  game.reset(3);
  for (int t = 0; t < 400 && game.monsters()[1].target == kTargetPlayer; ++t) game.tick(TicInput{});
  EXPECT_EQ(game.monsters()[1].target, 0);  // the demon now hunts the imp
  EXPECT_LT(game.monsters()[1].health, 1000);
}

using testing::BuiltinEnv;

TEST(DeadlyCorridor, AlcoveLinesStopThePlayerButNotBullets) {
  BuiltinEnv corridor("deadly_corridor");
  Game& game = corridor.game();
  EXPECT_EQ(game.player().ammo, 52);  // 26 doubled by skill 5
  // Strafe left into the first alcove's opening: stopped at y = 32 − 16.
  TicInput left;
  left.move_left = true;
  game.mutable_player().pos = {100, 0};
  hold(game, left, 40);
  EXPECT_LE(game.player().pos.y, 16 + 1e-9);
  EXPECT_GT(game.player().pos.y, 10);
  // Turn toward the ZombieMan in the lower alcove at (160, −64) and shoot through the opening.
  game.mutable_player().pos = {160, 0};
  game.mutable_player().angle = -kPi / 2;
  game.mutable_player().health = 100000;
  hold(game, attack(), 5);
  EXPECT_FALSE(game.alive(2));
}

TEST(DeadlyCorridor, TheVestGivesAThousandAndEndsTheEpisode) {
  BuiltinEnv corridor("deadly_corridor");
  Game& game = corridor.game();
  game.mutable_player().pos = {1280, 0};
  game.mutable_player().health = 100000;
  const int forward = 1 << 3;  // MOVE_FORWARD is the third of six buttons
  StepResult result;
  for (int s = 0; s < 10 && !result.done(); ++s) result = corridor.env->step(forward, corridor.slot());
  ASSERT_TRUE(result.terminated);
  EXPECT_FALSE(result.episode.died);
  EXPECT_TRUE(result.episode.goal);
  EXPECT_GT(result.reward, 1000);  // +1000 plus this step's progress
  EXPECT_LT(result.reward, 1020);
  EXPECT_TRUE(game.goal_reached());
}

TEST(Arena, RandomSpawnsFollowTheClassProbabilities) {
  BuiltinEnv arena("arena");
  Game& game = arena.game();
  arena.env->reset(7, arena.slot());
  std::array<int, kNumMonsterKinds> spawned{};
  constexpr int kPeriods = 3000;
  int periods = 0;
  while (periods < kPeriods) {
    game.mutable_player().health = 100;
    const int tic = game.tic();
    game.tick(TicInput{});
    if (tic >= 105 && (tic - 105) % 10 == 0) {
      ++periods;
      // Count what appeared this tic, then remove it so the cap never binds.
      for (int i = 0; i < static_cast<int>(game.monsters().size()); ++i) {
        if (game.alive(i)) {
          ++spawned[static_cast<std::size_t>(game.monsters()[static_cast<std::size_t>(i)].kind)];
          game.damage_monster(i, 1000000, kTargetPlayer);
        }
      }
    }
    if (game.episode_over()) arena.env->reset(static_cast<std::uint64_t>(periods), arena.slot());
  }
  const double p[] = {0.04, 0.04, 0.02, 0.0, 0.01, 0.02, 0.01, 0.0};  // by MonsterKind order
  for (int k = 0; k < kNumMonsterKinds; ++k) {
    const double expected = kPeriods * p[k];
    const double sigma = std::sqrt(kPeriods * p[k] * (1 - p[k]));
    EXPECT_NEAR(spawned[static_cast<std::size_t>(k)], expected, 4 * sigma + 1)
        << monster_class(static_cast<MonsterKind>(k)).name;
  }
}

}  // namespace
}  // namespace ivrl::envs::game

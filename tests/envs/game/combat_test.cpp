// Pistol hitscan, occlusion, the fire cycle, ammo, and each monster's attack and damage range.

#include <gtest/gtest.h>

#include <algorithm>

#include "envs/game/game.h"
#include "tests/envs/game/scenario_fixture.h"

namespace ivrl::envs::game {
namespace {

using testing::attack;
using testing::hold;
using testing::room;

TEST(Pistol, FirstShotFiresOnTheFifthTicAndKillsWhatItPointsAt) {
  Game game(room("[{class: ZombieMan, position: [600, 0], health: 1, speed: 0}]"));
  game.reset(0);
  hold(game, attack(), 4);
  EXPECT_EQ(game.player().ammo, 50);
  EXPECT_TRUE(game.alive(0));
  game.tick(attack());  // A_FirePistol on entering frame 2
  EXPECT_EQ(game.player().ammo, 49);
  EXPECT_FALSE(game.alive(0));
  EXPECT_EQ(game.kills(), 1);
  EXPECT_DOUBLE_EQ(game.scenario_reward(), 1.0);
}

// A_ReFire runs as PISG B 5 is entered: a held trigger goes straight back to PISG A 4, so 4 + 6 + 4 = 14.
TEST(Pistol, HeldTriggerFiresEveryFourteenTics) {
  Game game(room("[]", 10));
  game.reset(0);
  hold(game, attack(), 5);
  EXPECT_EQ(game.player().ammo, 9);
  hold(game, attack(), 13);
  EXPECT_EQ(game.player().ammo, 9);
  game.tick(attack());
  EXPECT_EQ(game.player().ammo, 8);
  hold(game, attack(), 14 * 8);
  EXPECT_EQ(game.player().ammo, 0);
  EXPECT_EQ(game.player().shots_fired, 10);
}

// Released when A_ReFire runs, the last frame plays its 5 tics; A_WeaponReady runs as the ready state is
// entered, so a trigger held again by then starts the next round on that tic: its shot 4 tics later, accurate.
TEST(Pistol, AReleasedTriggerWaitsOutTheLastFrame) {
  Game game(room("[]", 10));
  game.reset(0);
  hold(game, attack(), 5);     // the shot on tic 5
  hold(game, TicInput{}, 10);  // A_ReFire on tic 15 finds the trigger released
  EXPECT_EQ(game.player().refire, 0);
  EXPECT_EQ(game.player().phase, WeaponPhase::kFiring);
  hold(game, attack(), 4);  // tics 16..19: still the last frame
  EXPECT_EQ(game.player().phase, WeaponPhase::kFiring);
  game.tick(attack());  // tic 20: ready, and at once the next round
  EXPECT_EQ(game.player().frame, 0);
  hold(game, attack(), 3);
  EXPECT_EQ(game.player().ammo, 9);
  game.tick(attack());  // tic 24
  EXPECT_EQ(game.player().ammo, 8);
  EXPECT_EQ(game.player().refire, 0);
}

// P_GunShot: the first shot of a burst goes where the player faces; refire shots deviate by
// Random2() << 18 = (r1 − r2) · 360/16384 degrees: triangular on ±5.603°, standard deviation 5.603°/√6.
TEST(Pistol, RefireSpreadIsTriangularOverFivePointSixDegrees) {
  Game game(room("[]", 1000));
  game.reset(3);
  std::vector<double> angles;
  int shots = 0;
  while (game.player().ammo > 0) {
    game.tick(attack());
    if (game.player().shots_fired == shots) continue;
    shots = game.player().shots_fired;
    for (const Effect& e : game.effects()) {
      if (e.tics_left == kEffectTics - 1 && e.kind == EffectKind::kPuff) angles.push_back(std::atan2(e.pos.y, e.pos.x));
    }
  }
  ASSERT_EQ(angles.size(), 1000U);
  EXPECT_EQ(angles[0], 0.0);  // accurate
  double sum = 0;
  double squares = 0;
  double widest = 0;
  for (std::size_t i = 1; i < angles.size(); ++i) {
    const double degrees = radians_to_degrees(angles[i]);
    sum += degrees;
    squares += degrees * degrees;
    widest = std::max(widest, std::abs(degrees));
  }
  const double n = static_cast<double>(angles.size() - 1);
  const double half_width = 255 * 360.0 / 16384;
  EXPECT_LE(widest, half_width + 1e-9);
  EXPECT_GT(widest, 0.8 * half_width);
  EXPECT_NEAR(sum / n, 0, 0.25);
  EXPECT_NEAR(std::sqrt(squares / n), half_width / std::sqrt(6.0), 0.15);
}

// PLAYERMISSILERANGE: the player's bullets reach 8192 units (monsters' 2048). Accurate first shots at targets
// whose near face is just inside and just beyond that range.
TEST(Pistol, BulletsReachEightThousandUnits) {
  const std::string corridor = [] {
    std::string y = testing::room_yaml(
        "[{class: ZombieMan, position: [8150, 0], health: 1, speed: 0, angle: 180},"
        " {class: ZombieMan, position: [8150, 60], health: 1, speed: 0, angle: 180}]");
    const std::string walls = "[[-1024, -1024], [1024, -1024], [1024, 1024], [-1024, 1024]]";
    y.replace(y.find(walls), walls.size(), "[[-200, -100], [9000, -100], [9000, 100], [-200, 100]]");
    return y;
  }();
  Game game(parse_scenario(corridor, "corridor.yaml"));
  game.reset(0);
  hold(game, attack(), 5);
  EXPECT_EQ(game.player().shots_fired, 1);
  EXPECT_FALSE(game.alive(0));  // its box starts at 8130: in range
  hold(game, TicInput{}, 20);   // release until ready: the next shot is a first shot again
  game.mutable_player().pos = {-100, 60};
  hold(game, attack(), 5);
  EXPECT_EQ(game.player().shots_fired, 2);
  EXPECT_EQ(game.player().refire, 0);
  EXPECT_TRUE(game.alive(1));  // its box starts 8230 away: out of range
}

// PIT_CheckThing: a missile that reaches a monster of its shooter's species explodes there, harmlessly.
TEST(Monsters, FireballsStopAtTheirOwnSpeciesWithoutHarm) {
  Game game(
      room("[{class: DoomImp, position: [600, 0], speed: 0, angle: 180},"
           " {class: DoomImp, position: [300, 0], speed: 0, angle: 0, health: 1, passive: true}]"));
  game.reset(3);
  bool thrown = false;
  for (int t = 0; t < 600; ++t) {
    game.tick(TicInput{});
    for (const Projectile& p : game.projectiles()) thrown = thrown || p.active;
  }
  EXPECT_TRUE(game.alive(1));            // hit, never hurt
  EXPECT_EQ(game.player().health, 100);  // and nothing got through
  EXPECT_TRUE(thrown);                   // the far imp did throw
}

// A map need not close: a fireball that misses and leaves through an open side is gone once it is past the
// walls and every thing, so its slot is free and the imp goes on throwing for as long as the episode runs.
TEST(Monsters, FireballsThatLeaveAnOpenMapFreeTheirSlots) {
  std::string yaml = testing::room_yaml("[{class: DoomImp, position: [600, 0], speed: 0, angle: 180}]");
  const std::string walls = "loop: [[-1024, -1024], [1024, -1024], [1024, 1024], [-1024, 1024]]";
  yaml.replace(yaml.find(walls), walls.size(), "path: [[-1024, 1024], [1024, 1024], [1024, -1024], [-1024, -1024]]");
  Game game(parse_scenario(yaml, "open_room.yaml"));
  game.reset(1);
  game.mutable_player().health = 1000000;
  const Vec2 imp = game.monsters()[0].pos;
  int throws = 0;
  int last_throw = -1;
  std::size_t most_in_flight = 0;
  for (int t = 0; t < 60000; ++t) {
    game.tick(TicInput{});
    std::size_t in_flight = 0;
    for (const Projectile& p : game.projectiles()) {
      if (!p.active) continue;
      ++in_flight;
      if (distance(p.pos, imp) < 20) {  // thrown this tic: step aside, so that it misses
        ++throws;
        last_throw = t;
        game.mutable_player().pos = {0, game.player().pos.y > 0 ? -150.0 : 150.0};
      }
    }
    most_in_flight = std::max(most_in_flight, in_flight);
  }
  EXPECT_GT(throws, 300);  // more than the 256 slots
  EXPECT_GT(last_throw, 59000);
  EXPECT_LE(most_in_flight, 8u);  // each gone soon after it left
}

// P_DamageMobj (ZDoom 2.8): a hit from the monster's own target renews its grudge (threshold = 100); another
// attacker, the player included, is taken on only when it holds none; the grudge counts down per chase step.
TEST(Monsters, RetaliationFollowsThreshold) {
  Game game(
      room("[{class: ZombieMan, position: [300, 0], health: 100000, speed: 0},"
           " {class: ZombieMan, position: [600, 300], health: 100000, speed: 0}]"));
  game.reset(0);
  game.damage_monster(0, 1, kTargetPlayer);
  EXPECT_EQ(game.monsters()[0].target, kTargetPlayer);
  EXPECT_EQ(game.monsters()[0].threshold, 100);  // the player's shot sets a grudge too
  game.damage_monster(0, 1, 1);
  EXPECT_EQ(game.monsters()[0].target, kTargetPlayer);  // busy: no switch
  game.mutable_monster(0).threshold = 0;
  game.damage_monster(0, 1, 1);
  EXPECT_EQ(game.monsters()[0].target, 1);  // free: it turns on its attacker
  EXPECT_EQ(game.monsters()[0].threshold, 100);
  game.mutable_monster(0).threshold = 40;
  game.damage_monster(0, 1, 1);
  EXPECT_EQ(game.monsters()[0].threshold, 100);  // its own target renews the grudge
  game.damage_monster(0, 1, kTargetPlayer);
  EXPECT_EQ(game.monsters()[0].target, 1);  // the player cannot pull it away meanwhile
}

// At skill 5 a hitscanner fires as soon as A_Chase allows: its attack (ZombieMan: 10 + 8 + 8 tics), one chase
// step skipped for MF_JUSTATTACKED (4 tics), then P_CheckMissileRange, which at 200 units passes with
// probability 1 − (200 − 64 − 128)/256: one attack every 30 tics, about 97% of the time.
TEST(Monsters, AZombieManAtNightmareAttacksEveryThirtyTics) {
  Game game(room("[{class: ZombieMan, position: [200, 0], speed: 0, angle: 180}]", 50, "skill: 5\n"));
  game.reset(1);
  game.mutable_player().health = 1000000;
  int attacks = 0;
  int first = -1;
  bool aiming = false;
  constexpr int kTics = 3000;
  for (int t = 0; t < kTics; ++t) {
    game.mutable_player().pos = {0, 0};  // undo the bullets' knockback: keep the distance at 200
    game.mutable_player().vel = {0, 0};
    game.tick(TicInput{});
    const bool now = game.monsters()[0].state == MonsterState::kRanged;
    if (now && !aiming) {
      ++attacks;
      if (first < 0) first = game.tic();
    }
    aiming = now;
  }
  EXPECT_LE(first, 12);  // it sees the player at its first A_Look (tic 10) and, with no reaction time, fires
  EXPECT_LE(attacks, (kTics - first) / 30 + 1);
  EXPECT_GE(attacks, (kTics - first) / 31);
}

TEST(Monsters, WakeOnSightOrOnAShot) {
  // Facing away and far: asleep until the player fires.
  Game game(room("[{class: Demon, position: [-800, 0], angle: 180}]"));
  game.reset(0);
  hold(game, TicInput{}, 50);
  EXPECT_EQ(game.monsters()[0].state, MonsterState::kIdle);
  hold(game, attack(), 1);
  EXPECT_EQ(game.monsters()[0].state, MonsterState::kChase);
  // Facing the player: wakes by itself.
  Game facing(room("[{class: Demon, position: [-800, 0], angle: 0}]"));
  facing.reset(0);
  hold(facing, TicInput{}, 9);
  EXPECT_EQ(facing.monsters()[0].state, MonsterState::kIdle);  // a new thing first looks after 10 tics
  hold(facing, TicInput{}, 1);
  EXPECT_EQ(facing.monsters()[0].state, MonsterState::kChase);
}

TEST(Monsters, BitesKnockThePlayerBack) {
  // Doom's thrust: damage · 12.5 / mass (player mass 100) units/tic, away from the attacker.
  Game game(room("[{class: Demon, position: [50, 0], speed: 0, angle: 180}]"));
  game.reset(0);
  int tics = 0;
  while (game.player().health == 100 && tics++ < 100) game.tick(TicInput{});
  ASSERT_LT(game.player().health, 100);
  const double damage = 100 - game.player().health;
  // The bite lands in the monsters' phase of the tic; friction then applies once in the next player move.
  EXPECT_NEAR(game.player().vel.x, -damage * 0.125, 1e-9);
  hold(game, TicInput{}, 40);
  EXPECT_LT(game.player().pos.x, -damage * 0.125 * 5);
}

TEST(Monsters, DemonRunsAtFiveUnitsPerTic) {
  Game game(room("[{class: Demon, position: [-800, 0], angle: 0}]"));
  game.reset(0);
  hold(game, TicInput{}, 12);  // the first look comes 10 tics after spawning
  ASSERT_EQ(game.monsters()[0].state, MonsterState::kChase);
  const double start = game.monsters()[0].pos.x;
  hold(game, TicInput{}, 40);
  EXPECT_NEAR(game.monsters()[0].pos.x - start, 200, 10.01);
}

}  // namespace
}  // namespace ivrl::envs::game

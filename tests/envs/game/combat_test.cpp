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

// Released when A_ReFire runs, the last frame plays its 5 tics, then ready: the next press fires 4 tics later,
// accurate again.
TEST(Pistol, AReleasedTriggerWaitsOutTheLastFrame) {
  Game game(room("[]", 10));
  game.reset(0);
  hold(game, attack(), 5);     // the shot on the 5th tic
  hold(game, TicInput{}, 10);  // A_ReFire on tic 15 finds the trigger released
  EXPECT_EQ(game.player().refire, 0);
  hold(game, attack(), 5);  // tics 16..20: the last frame's 5 tics
  EXPECT_EQ(game.player().ammo, 9);
  EXPECT_EQ(game.player().phase, WeaponPhase::kReady);
  hold(game, attack(), 4);
  EXPECT_EQ(game.player().ammo, 9);
  game.tick(attack());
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

// PLAYERMISSILERANGE: the player's bullets reach 8192 units (monsters' 2048).
TEST(Pistol, BulletsReachEightThousandUnits) {
  const std::string corridor = [] {
    std::string y = testing::room_yaml(
        "[{class: ZombieMan, position: [8150, 0], health: 1, speed: 0, angle: 180},"
        " {class: ZombieMan, position: [8150, 60], health: 1, speed: 0, angle: 180}]");
    const std::string walls = "[[-1024, -1024], [1024, -1024], [1024, 1024], [-1024, 1024]]";
    y.replace(y.find(walls), walls.size(), "[[-100, -100], [9000, -100], [9000, 100], [-100, 100]]");
    return y;
  }();
  Game game(parse_scenario(corridor, "corridor.yaml"));
  game.reset(0);
  hold(game, attack(), 5);
  EXPECT_FALSE(game.alive(0));  // its box starts at 8130 < 8192
  game.mutable_player().pos = {-50, 60};
  hold(game, attack(), 14);
  EXPECT_TRUE(game.alive(1));  // 8200 units away: out of range
}

TEST(Pistol, DamageIsFiveToFifteen) {
  std::vector<int> seen;
  for (int seed = 0; seed < 200; ++seed) {
    Game game(room("[{class: HellKnight, position: [300, 0], speed: 0}]"));
    game.reset(static_cast<std::uint64_t>(seed));
    hold(game, attack(), 5);
    seen.push_back(500 - game.monsters()[0].health);
  }
  std::sort(seen.begin(), seen.end());
  EXPECT_EQ(seen.front(), 5);
  EXPECT_EQ(seen.back(), 15);
  for (int d : seen) EXPECT_EQ(d % 5, 0);
}

TEST(Pistol, MissesAMonsterOffTheLine) {
  // ZombieMan box: half-size 20. At y = 25 the exact first shot along y = 0 passes it.
  Game game(room("[{class: ZombieMan, position: [500, 25], health: 1, speed: 0}]"));
  game.reset(0);
  hold(game, attack(), 5);
  EXPECT_TRUE(game.alive(0));
  EXPECT_EQ(game.player().ammo, 49);
}

TEST(Pistol, WallsStopBullets) {
  const std::string pillar = "[{class: ZombieMan, position: [500, 0], health: 1, speed: 0}]";
  // A solid pillar between the player and the monster.
  const std::string yaml =
      "name: pillar\nbuttons: [ATTACK]\nmap:\n  walls:\n"
      "    - loop: [[-1024, -1024], [1024, -1024], [1024, 1024], [-1024, 1024]]\n"
      "    - loop: [[240, -40], [280, -40], [280, 40], [240, 40]]\n"
      "player: {position: [0, 0]}\nmonsters: " +
      pillar + "\nutilities: [{name: kills, quantity: kills}]\n";
  Game game(parse_scenario(yaml, "pillar.yaml"));
  game.reset(0);
  hold(game, attack(), 5);
  EXPECT_TRUE(game.alive(0));
  EXPECT_EQ(game.player().ammo, 49);
}

TEST(Pistol, OutOfAmmoSwitchesToTheFist) {
  Game game(room("[]", 1));
  game.reset(0);
  hold(game, attack(), 20);
  EXPECT_EQ(game.player().ammo, 0);
  hold(game, attack(), 60);
  EXPECT_EQ(game.player().weapon, Weapon::kFist);
}

// Damage one attack of `monster` deals to the player standing at the origin, over many seeds.
std::vector<int> attack_damage(const std::string& monster, double x, int tics) {
  std::vector<int> damages;
  for (int seed = 0; seed < 150; ++seed) {
    Game game(room("[{class: " + monster + ", position: [" + std::to_string(x) + ", 0], speed: 0, angle: 180}]"));
    game.reset(static_cast<std::uint64_t>(seed));
    int last = game.player().health;
    for (int t = 0; t < tics && !game.player().dead; ++t) {
      game.tick(TicInput{});
      if (game.player().health != last) {
        damages.push_back(last - game.player().health);
        last = game.player().health;
      }
    }
  }
  std::sort(damages.begin(), damages.end());
  return damages;
}

TEST(Monsters, DemonBitesForFourToFortyInMeleeRangeOnly) {
  const std::vector<int> close = attack_damage("Demon", 50, 60);
  ASSERT_FALSE(close.empty());
  EXPECT_EQ(close.front(), 4);
  EXPECT_EQ(close.back(), 40);
  for (int d : close) EXPECT_EQ(d % 4, 0);
  // 44 + 16 = 60 is the reach (approximate distance); a stationary demon at 70 never bites.
  EXPECT_TRUE(attack_damage("Demon", 70, 120).empty());
}

TEST(Monsters, ChainsawMarineSawsTwoToTwentyEveryFourTics) {
  Game game(room("[{class: MarineChainsaw, position: [40, 0], speed: 0, angle: 180}]"));
  game.reset(1);
  std::vector<int> hit_tics;
  int last = game.player().health;
  for (int t = 0; t < 40 && !game.player().dead; ++t) {
    game.tick(TicInput{});
    if (game.player().health != last) {
      EXPECT_GE(last - game.player().health, 2);
      EXPECT_LE(last - game.player().health, 20);
      EXPECT_EQ((last - game.player().health) % 2, 0);
      hit_tics.push_back(game.tic());
      last = game.player().health;
    }
  }
  ASSERT_GE(hit_tics.size(), 3U);
  for (std::size_t i = 1; i < hit_tics.size(); ++i) EXPECT_EQ(hit_tics[i] - hit_tics[i - 1], 4);
}

TEST(Monsters, ImpScratchesUpCloseAndThrowsFireballsFromAfar) {
  const std::vector<int> scratch = attack_damage("DoomImp", 50, 40);
  ASSERT_FALSE(scratch.empty());
  EXPECT_GE(scratch.front(), 3);
  EXPECT_LE(scratch.back(), 24);
  // From 400 units: a fireball at 10 u/tic, 3·(1..8) on impact.
  Game game(room("[{class: DoomImp, position: [400, 0], speed: 0, angle: 180}]"));
  game.reset(2);
  bool saw_fireball = false;
  for (int t = 0; t < 400 && game.player().health == 100; ++t) {
    game.tick(TicInput{});
    for (const Projectile& p : game.projectiles()) {
      if (!p.active) continue;
      saw_fireball = true;
      EXPECT_NEAR(length(p.vel), 10.0, 1e-9);
      EXPECT_LT(p.pos.x, 400);
    }
  }
  EXPECT_TRUE(saw_fireball);
  EXPECT_LT(game.player().health, 100);
  EXPECT_GE(game.player().health, 100 - 24);
}

TEST(Monsters, ZombieManShootsFromAfarWithHitscan) {
  const std::vector<int> shots = attack_damage("ZombieMan", 300, 300);
  ASSERT_FALSE(shots.empty());
  EXPECT_GE(shots.front(), 3);
  EXPECT_LE(shots.back(), 15);
  for (int d : shots) EXPECT_EQ(d % 3, 0);
}

TEST(Monsters, FireballsCanHitOtherMonsters) {
  // A demon stands between the imp and the player: the imp's fireball hits the demon.
  Game game(
      room("[{class: DoomImp, position: [600, 0], speed: 0, angle: 180},"
           " {class: Demon, position: [300, 0], speed: 0, angle: 0, health: 1}]"));
  game.reset(3);
  for (int t = 0; t < 400 && game.alive(1); ++t) game.tick(TicInput{});
  EXPECT_FALSE(game.alive(1));
  EXPECT_EQ(game.kills(), 1);  // a kill by a monster counts in KILLCOUNT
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
  EXPECT_TRUE(game.alive(1));                           // hit, never hurt
  EXPECT_EQ(game.player().health, 100);                 // and nothing got through
  EXPECT_EQ(game.monsters()[1].target, kTargetPlayer);  // no grudge either
  EXPECT_TRUE(thrown);                                  // the far imp did throw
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

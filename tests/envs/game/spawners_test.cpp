// Things that appear during an episode and the floor that hurts: monster spawners (position boxes, caps),
// item spawners (initial and timed, caps, areas), custom medikit health, poison, a damaging floor, player
// start spots, passive monsters, kill goals and the per-shot reward. In the test room of scenario_fixture.h.

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "envs/game/game.h"
#include "tests/envs/game/scenario_fixture.h"

namespace ivrl::envs::game {
namespace {

using testing::attack;
using testing::hold;

int count_items(const Game& game, ItemKind kind) {
  return static_cast<int>(std::count_if(game.items().begin(), game.items().end(),
                                        [&](const Item& item) { return item.present && item.kind == kind; }));
}

// The test room with `from` in its YAML replaced by `to`.
std::shared_ptr<const Scenario> room_edited(const std::string& from, const std::string& to) {
  std::string yaml = testing::room_yaml();
  yaml.replace(yaml.find(from), from.size(), to);
  return parse_scenario(yaml, "edited.yaml");
}

TEST(MonsterSpawner, SpawnsOnItsScheduleInsideItsBoxUpToItsCap) {
  Game game(testing::room(
      "[]", 50,
      "monster_spawners:\n  - {class: DoomImp, position_box: [[500, -300], [500, 300]], angle: 180, speed: 0,\n"
      "     first_tic: 5, period_tics: 10, max_alive: 4}\n"));
  game.reset(3);
  game.mutable_player().health = 1000000;
  hold(game, TicInput{}, 5);
  EXPECT_EQ(game.monsters_alive(), 0);  // the first spawn is on tic 5
  game.tick(TicInput{});
  EXPECT_EQ(game.monsters_alive(), 1);
  hold(game, TicInput{}, 30);  // tics 6..35: spawns on 15, 25, 35
  EXPECT_EQ(game.monsters_alive(), 4);
  hold(game, TicInput{}, 40);
  EXPECT_EQ(game.monsters_alive(), 4);  // max_alive
  std::set<double> ys;
  for (const Monster& m : game.monsters()) {
    EXPECT_DOUBLE_EQ(m.pos.x, 500);
    EXPECT_GE(m.pos.y, -300);
    EXPECT_LE(m.pos.y, 300);
    ys.insert(m.pos.y);
  }
  EXPECT_EQ(ys.size(), 4U);  // drawn, not fixed
  // A kill frees a place: the next scheduled tic spawns again.
  game.damage_monster(0, 1000, kTargetPlayer);
  EXPECT_EQ(game.monsters_alive(), 3);
  hold(game, TicInput{}, 10);
  EXPECT_EQ(game.monsters_alive(), 4);
}

// A spawn that does not fit (here where the player stands) skips its period. On a reused entry it used to
// leave the entry idle, not dead: never reusable, so after a few such periods the spawner spawned no more.
TEST(MonsterSpawner, ASpawnThatDoesNotFitSkipsItsPeriodAndTheSpawnerGoesOn) {
  Game game(testing::room(
      "[]", 50,
      "monster_spawners:\n  - {class: ZombieMan, position_box: [[500, -100], [500, 100]], angle: 180, speed: 0,\n"
      "     first_tic: 0, period_tics: 10, max_alive: 1}\n"));
  game.reset(3);
  game.mutable_player().health = 1000000;
  game.mutable_player().pos = {500, 0};  // |y| < 36 does not fit: about a third of the spawns
  int spawned = 0;
  for (int period = 0; period < 300; ++period) {
    hold(game, TicInput{}, 10);
    for (int i = 0; i < static_cast<int>(game.monsters().size()); ++i) {
      if (!game.alive(i)) continue;
      game.damage_monster(i, 1000, kTargetPlayer);
      ++spawned;
    }
  }
  EXPECT_GT(spawned, 150);  // about 0.64 x 300
  EXPECT_LT(spawned, 250);
  EXPECT_LE(game.monsters().size(), 3U);
}

// A random start looked for a free spot among the monsters where the previous episode left them: the same
// seed gave another episode after another one (and a resumed run could not replay its episode).
TEST(PlayerStart, ARandomStartDependsOnTheSeedAloneNotOnThePreviousEpisode) {
  std::string monsters;
  for (int i = 0; i < 8; ++i) {
    monsters += std::string(i > 0 ? ", " : "") + "{class: Demon, position: [" + std::to_string(-120 + 34 * i) + ", " +
                std::to_string(i % 2 == 0 ? -90 : 90) + "]}";
  }
  const auto scenario = parse_scenario(
      "name: crowd\nbuttons: [ATTACK]\nmap:\n  walls:\n    - loop: [[-160, -160], [160, -160], [160, 160], "
      "[-160, 160]]\nplayer: {random_start: true}\nmonsters: [" +
          monsters + "]\nutilities: [{name: kills, quantity: kills}]\n",
      "crowd.yaml");
  for (const std::uint64_t seed : {7U, 8U, 9U}) {
    Game played(scenario);
    played.reset(1);
    played.mutable_player().health = 1000000;
    hold(played, TicInput{}, 300);  // the demons chase the player elsewhere
    played.reset(seed);
    Game fresh(scenario);
    fresh.reset(seed);
    EXPECT_EQ(played.player().pos.x, fresh.player().pos.x) << seed;
    EXPECT_EQ(played.player().pos.y, fresh.player().pos.y) << seed;
    EXPECT_EQ(played.player().angle, fresh.player().angle) << seed;
    hold(played, TicInput{}, 100);
    hold(fresh, TicInput{}, 100);
    for (std::size_t i = 0; i < fresh.monsters().size(); ++i) {
      EXPECT_EQ(played.monsters()[i].pos.x, fresh.monsters()[i].pos.x) << seed << " " << i;
    }
  }
}

// max_monsters bounds the random spawns alive; the entries reserved for a spawner (here one that has not
// started yet) were theirs to take too.
TEST(RandomSpawns, AtMostMaxMonstersAreAliveBesideASpawnersShare) {
  Game game(testing::room("[]", 50,
                          "random_spawns: {start_tic: 0, period_tics: 5, max_monsters: 2, min_player_distance: 100, "
                          "probability: {ZombieMan: 1}}\n"
                          "monster_spawners:\n  - {class: DoomImp, position_box: [[500, -300], [500, 300]], speed: 0,\n"
                          "     first_tic: 100000, period_tics: 10, max_alive: 3}\n"));
  game.reset(2);
  game.mutable_player().health = 1000000;
  int most = 0;
  for (int t = 0; t < 200; ++t) {
    game.tick(TicInput{});
    most = std::max(most, game.monsters_alive());
  }
  EXPECT_EQ(most, 2);
}

TEST(ItemSpawner, PlacesTheInitialItemsThenOneEveryPeriodUpToItsCap) {
  const auto scenario = testing::room("[]", 50,
                                      "item_spawners:\n  - {class: Medikit, initial: 5, first_tic: 10, "
                                      "period_tics: 10, max_present: 8, area: [[-500, -500], [500, 500]]}\n");
  Game game(scenario);
  game.reset(1);
  EXPECT_EQ(count_items(game, ItemKind::kMedkit), 5);
  for (const Item& item : game.items()) {
    EXPECT_GE(item.pos.x, -500);
    EXPECT_LE(item.pos.x, 500);
    EXPECT_GE(item.pos.y, -500);
    EXPECT_LE(item.pos.y, 500);
    EXPECT_EQ(item.health, 25);                                        // the class's when the file gives none
    EXPECT_FALSE(boxes_overlap(item.pos, 20, game.player().pos, 16));  // never on the player
  }
  hold(game, TicInput{}, 11);  // tics 0..10: the first timed spawn is on tic 10
  EXPECT_EQ(count_items(game, ItemKind::kMedkit), 6);
  hold(game, TicInput{}, 100);
  EXPECT_EQ(count_items(game, ItemKind::kMedkit), 8);  // max_present
  // The same seed scatters them in the same places, another seed elsewhere.
  Game same(scenario);
  same.reset(1);
  Game other(scenario);
  other.reset(2);
  EXPECT_EQ(same.items()[0].pos, game.items()[0].pos);
  EXPECT_FALSE(other.items()[0].pos == game.items()[0].pos);
}

TEST(ItemSpawner, CustomHealthAndPoison) {
  Game game(testing::room("[]", 50,
                          "item_spawners:\n  - {class: Medikit, health: 20, initial: 1, area: [[100, 0], [100, 0]]}\n"
                          "  - {class: Poison, initial: 1, area: [[300, 0], [300, 0]]}\n"));
  game.reset(0);
  game.mutable_player().health = 50;
  game.mutable_player().pos = {100, 0};
  game.tick(TicInput{});
  EXPECT_EQ(game.player().health, 70);  // +20, not the Medikit's 25
  EXPECT_EQ(count_items(game, ItemKind::kMedkit), 0);
  game.mutable_player().pos = {300, 0};
  game.tick(TicInput{});
  EXPECT_EQ(game.player().health, 40);  // the vial does 30
  EXPECT_EQ(count_items(game, ItemKind::kPoison), 0);
  game.mutable_player().health = 20;
  game.reset(0);
  game.mutable_player().health = 20;
  game.mutable_player().pos = {300, 0};
  game.tick(TicInput{});
  EXPECT_TRUE(game.player().dead);  // poison can kill
}

TEST(FloorDamage, HurtsOnEveryMultipleOfItsPeriodUntilDeath) {
  Game game(testing::room("[]", 50, "floor_damage: {amount: 8, period_tics: 32}\n"));
  game.reset(0);
  game.tick(TicInput{});  // tic 0
  EXPECT_EQ(game.player().health, 92);
  hold(game, TicInput{}, 31);  // tics 1..31
  EXPECT_EQ(game.player().health, 92);
  game.tick(TicInput{});  // tic 32
  EXPECT_EQ(game.player().health, 84);
  while (!game.player().dead && game.tic() < 1000) game.tick(TicInput{});
  EXPECT_EQ(game.tic(), 12 * 32 + 1);  // the 13th hit, on tic 384, kills from 100
}

TEST(PlayerStart, StartsAtOneOfTheSpotsFacingARandomWay) {
  Game started(room_edited("player: {position: [0, 0], angle: 0,",
                           "player: {starts: [[100, 100], [-300, 200], [400, -500]], random_angle: true,"));
  std::set<std::pair<double, double>> spots;
  std::set<double> angles;
  for (std::uint64_t seed = 0; seed < 60; ++seed) {
    started.reset(seed);
    spots.insert({started.player().pos.x, started.player().pos.y});
    angles.insert(started.player().angle);
  }
  EXPECT_EQ(spots, (std::set<std::pair<double, double>>{{100, 100}, {-300, 200}, {400, -500}}));
  EXPECT_EQ(angles.size(), 60U);
}

TEST(PlayerStart, AnUnarmedPlayerHasNoWeaponAtAll) {
  Game game(room_edited("ammo: 50}", "ammo: 0, unarmed: true}"));
  game.reset(0);
  EXPECT_EQ(game.player().weapon, Weapon::kNone);
  hold(game, attack(), 40);
  EXPECT_EQ(game.player().phase, WeaponPhase::kReady);  // the trigger does nothing: no fist either
  EXPECT_EQ(game.player().shots_fired, 0);
}

TEST(Goals, APassiveTargetNeverActsAndItsKillEndsTheEpisode) {
  Game game(testing::room(
      "[{class: Cacodemon, position: [300, 0], angle: 180, health: 16, passive: true, ends_episode: true}]", 50, ""));
  game.reset(0);
  const Vec2 where = game.monsters()[0].pos;
  hold(game, TicInput{}, 30);                // it faces the player, in plain view
  game.damage_monster(0, 5, kTargetPlayer);  // and is hurt by it
  hold(game, TicInput{}, 200);
  EXPECT_EQ(game.monsters()[0].pos, where);
  EXPECT_EQ(game.monsters()[0].state, MonsterState::kIdle);
  EXPECT_EQ(game.player().health, 100);
  EXPECT_TRUE(game.projectiles().empty() || !game.projectiles()[0].active);
  game.damage_monster(0, 100, kTargetPlayer);
  EXPECT_FALSE(game.alive(0));
  EXPECT_TRUE(game.goal_reached());
  EXPECT_TRUE(game.episode_over());
  EXPECT_FALSE(game.player().dead);
}

// ZDoom's Spawn removes a thing that does not fit: a spawner whose spot is taken spawns nothing that period.
TEST(MonsterSpawner, ABlockedSpotSpawnsNothing) {
  Game game(testing::room("[{class: ZombieMan, position: [500, 0], speed: 0, angle: 180}]", 50,
                          "monster_spawners:\n  - {class: DoomImp, position_box: [[510, 0], [510, 0]], speed: 0, "
                          "period_tics: 10}\n"));
  game.reset(0);
  game.mutable_player().health = 1000000;
  hold(game, TicInput{}, 60);
  EXPECT_EQ(game.monsters_alive(), 1);
  game.damage_monster(0, 1000, kTargetPlayer);  // the spot frees up
  hold(game, TicInput{}, 10);
  EXPECT_EQ(game.monsters_alive(), 1);
  EXPECT_EQ(game.monsters().back().kind, MonsterKind::kDoomImp);
}

TEST(Rewards, EveryBulletCostsThePerShotReward) {
  Game game(room_edited("rewards: {per_kill: 1,", "rewards: {per_shot: -5, per_kill: 1,"));
  game.reset(0);
  hold(game, attack(), 100);
  const int shots = game.player().shots_fired;
  EXPECT_GE(shots, 5);
  EXPECT_DOUBLE_EQ(game.scenario_reward(), -5.0 * shots);
}

}  // namespace
}  // namespace ivrl::envs::game

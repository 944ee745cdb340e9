// Scenario files: the format loads, and malformed or inconsistent files are rejected with the line and key.

#include "envs/game/scenario.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "tests/envs/game/scenario_fixture.h"
#include "tests/test_support.h"

namespace ivrl::envs::game {
namespace {

std::string error_of(const std::string& yaml) {
  try {
    parse_scenario(yaml, "bad.yaml");
  } catch (const EnvError& e) {
    return e.what();
  }
  return "";
}

std::string with(const std::string& from, const std::string& to) {
  std::string yaml = testing::room_yaml("[{class: Demon, position: [200, 0]}]");
  const std::size_t at = yaml.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return yaml.replace(at, from.size(), to);
}

TEST(Scenario, TheTestRoomLoads) {
  const auto scenario = testing::room("[{class: Demon, position: [200, 0], health: 7, respawn: {delay: 5}}]");
  EXPECT_EQ(scenario->name, "test_room");
  EXPECT_EQ(scenario->map->walls().size(), 4U);
  ASSERT_EQ(scenario->monsters.size(), 1U);
  EXPECT_EQ(scenario->monsters[0].health, 7);
  EXPECT_DOUBLE_EQ(scenario->monsters[0].speed, 10);
  EXPECT_TRUE(scenario->monsters[0].respawn.enabled);
  EXPECT_EQ(scenario->utilities.size(), 4U);
}

TEST(Scenario, UnknownKeysNameTheLineAndSuggest) {
  EXPECT_EQ(error_of(with("name: test_room", "name: test_room\nskil: 3")),
            "bad.yaml:2: skil: unknown key; did you mean 'skill'?; allowed here: name, doc, skill, episode_start_time, "
            "episode_timeout, buttons, game_variables, corpses_vanish, map, player, ammo_regen, rewards, monsters, "
            "monster_spawners, items, item_spawners, floor_damage, random_spawns, utilities");
  EXPECT_NE(error_of(with("position: [200, 0]", "position: [200, 0], helth: 3"))
                .find("monsters[0].helth: unknown key; did you mean 'health'?"),
            std::string::npos);
}

TEST(Scenario, BadValuesAreRejected) {
  EXPECT_NE(error_of(with("class: Demon", "class: Cyberdemon")).find("monsters[0]: class 'Cyberdemon' is unknown"),
            std::string::npos);
  EXPECT_NE(error_of(with("ammo: 50", "ammo: lots")).find("player.ammo: 'lots' is not an integer in [0, 1000]"),
            std::string::npos);
  EXPECT_NE(error_of(with("buttons: [ATTACK,", "buttons: [JUMP, ATTACK,")).find("buttons: 'JUMP' is unknown"),
            std::string::npos);
  EXPECT_NE(error_of(with("scale: 400", "scale: 0")).find("utilities[0].scale: '0' is not a number"),
            std::string::npos);
  EXPECT_NE(error_of(with("quantity: health", "quantity: mana")).find("utilities[1].quantity: 'mana' is unknown"),
            std::string::npos);
  // A chase step longer than the monster's radius could land past a thin wall (a Demon at 200 bit the player
  // through one): at most the radius, 30 for a Demon.
  const std::string fast = error_of(with("position: [200, 0]", "position: [200, 0], speed: 200"));
  EXPECT_NE(fast.find("monsters[0].speed: '200' is not a number in [0, 30]"), std::string::npos) << fast;
  EXPECT_EQ(error_of(with("position: [200, 0]", "position: [200, 0], speed: 30")), "");
}

TEST(Scenario, InconsistentPlacementsAreRejected) {
  EXPECT_NE(
      error_of(with("position: [200, 0]", "position: [5000, 0]")).find("Demon at (5000, 0) is outside the map's walls"),
      std::string::npos);
  EXPECT_NE(error_of(with("position: [200, 0]", "position: [1010, 0]")).find("Demon at (1010, 0) overlaps a wall"),
            std::string::npos);
  // A respawn ring past the walls brought the monster back in the void for good.
  const std::string ring = error_of(with(
      "position: [200, 0]", "position: [200, 0], respawn: {delay: 10, place: ring, center: [0, 0], radius: 1100}"));
  EXPECT_NE(ring.find("Demon's respawn ring point at (1100, 0) is outside the map's walls"), std::string::npos) << ring;
  EXPECT_EQ(error_of(with("position: [200, 0]",
                          "position: [200, 0], respawn: {delay: 10, place: ring, center: [0, 0], radius: 900}")),
            "");
  EXPECT_NE(error_of(with("player: {position: [0, 0]", "player: {position: [-3000, 0]"))
                .find("the player at (-3000, 0) is outside"),
            std::string::npos);
}

TEST(Scenario, StructuralErrorsAreRejected) {
  EXPECT_NE(error_of("name: x\nbuttons: [ATTACK\n").find("bad.yaml:"), std::string::npos);
  EXPECT_NE(error_of("name: x\nbuttons: [ATTACK]\nutilities: [{name: k, quantity: kills}]\n")
                .find("required key 'map.walls' is missing"),
            std::string::npos);
  EXPECT_NE(error_of(with("- loop:", "- polygon: {radius: 10, sides: 4}\n      loop:")).find("exactly one of"),
            std::string::npos);
  EXPECT_NE(error_of(with("ceiling_height: 128", "ceiling_height: 20")).find("at least 56 above"), std::string::npos);
}

// A hostile file cannot make the engine allocate or loop without bound, nor name a path with its name.
TEST(Scenario, SizesCoordinatesAndNamesAreBounded) {
  EXPECT_NE(error_of(with("name: test_room", "name: ../../escaped")).find("name '../../escaped': use 1 to 64"),
            std::string::npos);
  EXPECT_NE(error_of(with("name: test_room", "name: /abs")).find("name '/abs'"), std::string::npos);
  EXPECT_NE(error_of(with("position: [200, 0]", "position: [1e7, 0]")).find("is outside the map range"),
            std::string::npos);
  EXPECT_NE(error_of(with("{name: kills,", "{name: \"a,b\",")).find("utilities[3]: name 'a,b'"), std::string::npos);
  std::string monsters = "[";
  for (int i = 0; i < 257; ++i) monsters += std::string(i > 0 ? ", " : "") + "{class: Demon, position: [200, 0]}";
  EXPECT_NE(error_of(testing::room_yaml(monsters + "]")).find("monsters: 257 listed; at most 256 are allowed"),
            std::string::npos);
  EXPECT_NE(error_of(with("name: test_room", "name: test_room\nname: again")).find("appears twice"), std::string::npos);
}

// What the walls cost is bounded, not only their number: building the grid tests each wall's box of cells (a
// 280 KB file of diagonal walls took 29 s and 422 MB), and every ray or render column through a cell tests
// all its walls (a stack of walls in one place made each frame 35 times slower).
TEST(Scenario, WallsThatCostTooMuchAreRefused) {
  const auto back_and_forth = [](const std::string& a, const std::string& b, int points) {
    std::string path = "\n    - path: [";
    for (int i = 0; i < points; ++i) path += std::string(i > 0 ? ", " : "") + (i % 2 == 0 ? a : b);
    return path + "]";
  };
  const std::string room = "- loop: [[-1024, -1024], [1024, -1024], [1024, 1024], [-1024, 1024]]";
  const std::string diagonal = error_of(with(room, room + back_and_forth("[-32000, -32000]", "[32000, 32000]", 101)));
  EXPECT_NE(diagonal.find("walls: their bounding boxes span 25200544 grid cells of 128 x 128 units in all, more than "
                          "the 16777216 allowed"),
            std::string::npos)
      << diagonal;
  const std::string stacked = error_of(with(room, room + back_and_forth("[-100, -190]", "[-100, 250]", 2051)));
  EXPECT_NE(stacked.find("walls: 2050 walls cross one grid cell of 128 x 128 units, more than the 2048 allowed"),
            std::string::npos)
      << stacked;
  EXPECT_EQ(error_of(with(room, room + back_and_forth("[-100, -190]", "[-100, 250]", 2049))), "");  // 2048: allowed
  // A wall of 1e-200 units: its squared length underflowed to 0 and sliding along it made the player NaN.
  const std::string tiny = error_of(with(room, room + "\n    - line: [[100, 0], [100, 1e-200]]"));
  EXPECT_NE(tiny.find("wall from (100, 0) to (100, 1e-200) is shorter than"), std::string::npos) << tiny;
  EXPECT_EQ(error_of(with(room, room + "\n    - line: [[100, 0], [100, 0.001]]")), "");
}

// The keys of the standard scenarios: spawners, position boxes, start spots, a damaging floor.
TEST(Scenario, SpawnersBoxesAndStartsAreChecked) {
  EXPECT_NE(error_of(with("position: [200, 0]", "position_box: [[200, 50], [200, -50]]"))
                .find("monsters[0]: 'position_box': the first corner (200, 50) must not exceed the second"),
            std::string::npos);
  EXPECT_NE(error_of(with("position: [200, 0]", "position: [200, 0], position_box: [[0, 0], [1, 1]]"))
                .find("give exactly one of position, polar and position_box"),
            std::string::npos);
  EXPECT_NE(error_of(with("position: [200, 0]", "position_box: [[200, 0], [1010, 0]]")).find("overlaps a wall"),
            std::string::npos);
  const std::string spawner = "monster_spawners:\n  - {class: Demon, position: [200, 0], period_tics: 10";
  EXPECT_NE(error_of(testing::room_yaml("[]", 50, spawner + ", respawn: {delay: 5}}\n"))
                .find("monster_spawners[0]: a spawner's monsters do not respawn"),
            std::string::npos);
  EXPECT_NE(error_of(testing::room_yaml(
                         "[]", 50,
                         spawner + ", max_alive: 200}\n" + "  - {class: Demon, position: [300, 0], max_alive: 100}\n"))
                .find("monster_spawners[1]: the spawners' max_alive add up to more than 256"),
            std::string::npos);
  // Random monster spawns farther from the player than the map is wide: none could ever qualify.
  EXPECT_NE(
      error_of(testing::room_yaml("[]", 50, "random_spawns: {min_player_distance: 1000000, probability: {Demon: 1}}\n"))
          .find("min_player_distance 1000000: farther than any two points of the map (3258 apart at most)"),
      std::string::npos);
  // An area outside the walls: every spawn would try its 32 spots and fail, each testing every wall.
  EXPECT_NE(
      error_of(testing::room_yaml(
                   "[]", 50, "item_spawners: [{class: Medikit, period_tics: 1, area: [[2000, 2000], [2100, 2100]]}]\n"))
          .find("area: none of it lies inside the map's walls"),
      std::string::npos);
  EXPECT_EQ(error_of(testing::room_yaml(
                "[]", 50, "item_spawners: [{class: Medikit, period_tics: 1, area: [[900, 900], [2100, 2100]]}]\n")),
            "");  // partly inside: allowed
  EXPECT_NE(error_of(testing::room_yaml("[]", 50, "item_spawners: [{class: Medikit}]\n")).find("it spawns nothing"),
            std::string::npos);
  EXPECT_NE(error_of(testing::room_yaml("[]", 50, "item_spawners: [{class: Medikit, initial: 9, max_present: 8}]\n"))
                .find("item_spawners[0].initial: '9' is not an integer in [0, 8]"),
            std::string::npos);
  EXPECT_NE(error_of(testing::room_yaml("[]", 50, "floor_damage: {amount: 8, period_tics: 0}\n"))
                .find("floor_damage.period_tics"),
            std::string::npos);
  EXPECT_NE(error_of(with("player: {position: [0, 0]", "player: {starts: [[0, 0], [3000, 0]]"))
                .find("a player start at (3000, 0) is outside"),
            std::string::npos);
  EXPECT_NE(error_of(with("player: {position: [0, 0]", "player: {starts: []")).find("starts: give 1 to 256 spots"),
            std::string::npos);
  EXPECT_NE(error_of(with("ammo: 50}", "ammo: 50, unarmed: true}")).find("an unarmed player starts with ammo 0"),
            std::string::npos);
  EXPECT_NE(error_of(with("player: {position: [0, 0]", "player: {random_start: true, starts: [[0, 0]]"))
                .find("give either random_start or starts, not both"),
            std::string::npos);
  std::string many = "item_spawners:\n";
  for (int i = 0; i < 17; ++i) many += "  - {class: Medikit, initial: 1, max_present: 1}\n";
  EXPECT_NE(error_of(testing::room_yaml("[]", 50, many)).find("item_spawners: 17 listed; at most 16 are allowed"),
            std::string::npos);
}

TEST(Scenario, TheGuidesExampleLoads) {
  const std::string guide = ivrl::testing::slurp(std::string(IVRL_SOURCE_DIR) + "/docs/scenarios.md");
  const std::size_t begin = guide.find("```yaml\n");
  ASSERT_NE(begin, std::string::npos);
  const std::size_t end = guide.find("```", begin + 8);
  const auto scenario = parse_scenario(guide.substr(begin + 8, end - begin - 8), "docs/scenarios.md");
  EXPECT_EQ(scenario->name, "duel");
  EXPECT_EQ(scenario->map->walls().size(), 5U);
  EXPECT_FALSE(scenario->map->walls()[4].solid);
  ASSERT_EQ(scenario->monsters.size(), 1U);
  EXPECT_EQ(scenario->monsters[0].health, 5);
  EXPECT_EQ(scenario->monsters[0].respawn.health_growth, 4);
  EXPECT_DOUBLE_EQ(scenario->rewards.per_class[static_cast<std::size_t>(MonsterKind::kDoomImp)], 2.0);
}

TEST(Scenario, MissingFileIsAnEnvError) {
  EXPECT_THROW(load_scenario_file("/nonexistent/scenario.yaml"), EnvError);
}

}  // namespace
}  // namespace ivrl::envs::game

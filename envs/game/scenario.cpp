#include "envs/game/scenario.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/files.h"
#include "core/text.h"
#include "envs/env.h"
#include "envs/game/assets.h"
#include "envs/game/buttons.h"
#include "envs/game/yaml_reader.h"

namespace ivrl::envs::game {

namespace {

// Bounds on what a scenario file may ask for, so a hostile file cannot make the engine allocate or loop
// without limit: coordinates within Doom's own ±32768 map units (the wall grid then has at most 1024×1024
// cells of 128 units), and at most this many walls, monsters and items.
constexpr double kMaxCoordinate = kMaxPointCoordinate;
constexpr std::size_t kMaxWalls = 16384;
constexpr double kMinWallLength = 1.0 / 65536;  // Doom's fixed-point step
// Bounds on what the walls cost (not only their number): the grid's construction, and the walls one cell holds.
constexpr std::uint64_t kMaxGridCellTests = std::uint64_t{1} << 24U;
constexpr std::size_t kMaxWallsPerCell = 2048;
constexpr std::size_t kMaxMonsters = 256;
constexpr std::size_t kMaxItems = 256;
constexpr std::size_t kMaxStarts = 256;
constexpr std::size_t kMaxSpawners = 16;  // of each kind
constexpr std::size_t kMaxScenarioBytes = std::size_t{1} << 20;

// Throws unless `p` lies within ±kMaxCoordinate.
void check_coordinate(const YamlReader& reader, Vec2 p, const std::string& what) {
  if (!(std::abs(p.x) <= kMaxCoordinate && std::abs(p.y) <= kMaxCoordinate)) {
    reader.fail(
        fmt::format("{} ({}, {}) is outside the map range [-{}, {}]", what, p.x, p.y, kMaxCoordinate, kMaxCoordinate));
  }
}

int name_index(YamlReader& reader, const YAML::Node& at, const std::string& key, const std::string& name,
               const std::vector<std::string>& names) {
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end())
    reader.fail(at, key, fmt::format("'{}' is unknown; choose one of: {}", name, fmt::join(names, ", ")));
  return static_cast<int>(it - names.begin());
}

// One entry of map.walls: a regular polygon, a closed loop, an open path or a single line.
void read_wall_item(YamlReader& item, std::vector<Wall>& walls) {
  Wall style;
  const std::string texture = item.text("texture", "brick");
  style.texture = name_index(item, YAML::Node(), "texture", texture, wall_texture_names());
  style.solid = item.boolean("solid", true);
  style.blocks_movement = item.boolean("blocks_movement", true);
  if (!style.solid && !style.blocks_movement)
    item.fail("a wall that is neither solid nor blocks_movement does nothing");
  std::vector<Vec2> points;
  bool closed = false;
  int kinds = 0;
  if (item.has("polygon")) {
    ++kinds;
    YamlReader polygon = item.section("polygon");
    const Vec2 center = polygon.point("center", {0, 0});
    const double radius = polygon.number("radius", 0, 1, kMaxCoordinate);
    const int sides = polygon.integer("sides", 0, 3, 1024);
    const double rotation = degrees_to_radians(polygon.number("rotation", 0, -360, 360));
    polygon.finish();
    for (int i = 0; i < sides; ++i) points.push_back(center + direction(rotation + 2 * kPi * i / sides) * radius);
    closed = true;
  }
  for (const char* key : {"loop", "path", "line"}) {
    if (!item.has(key)) continue;
    ++kinds;
    for (const YAML::Node& p : item.sequence(key)) points.push_back(item.parse_point(p, key));
    closed = std::string(key) == "loop";
    const std::size_t minimum = closed ? 3 : 2;
    if (points.size() < minimum || (std::string(key) == "line" && points.size() != 2)) {
      item.fail(fmt::format("'{}' needs {} points", key,
                            std::string(key) == "line" ? "exactly 2" : fmt::format("at least {}", minimum)));
    }
  }
  if (kinds != 1) item.fail("each wall entry needs exactly one of: polygon, loop, path, line");
  item.finish();
  for (const Vec2 p : points) check_coordinate(item, p, "wall point");
  if (walls.size() + points.size() > kMaxWalls) item.fail(fmt::format("more than {} walls in all", kMaxWalls));
  const std::size_t n = points.size();
  for (std::size_t i = 0; i + (closed ? 0 : 1) < n; ++i) {
    Wall wall = style;
    wall.a = points[i];
    wall.b = points[(i + 1) % n];
    // Shorter than Doom's fixed-point step (1/65536): its squared length underflows, and sliding along it
    // divides by zero (the player's position became NaN).
    if (!(length(wall.b - wall.a) >= kMinWallLength)) {
      item.fail(fmt::format("wall from ({}, {}) to ({}, {}) is shorter than {} (1/65536); give its ends apart",
                            wall.a.x, wall.a.y, wall.b.x, wall.b.y, kMinWallLength));
    }
    walls.push_back(wall);
  }
}

std::shared_ptr<const Map> read_map(YamlReader& reader) {
  YamlReader map = reader.section("map");
  MapSurfaces surfaces;
  surfaces.floor_height = map.number("floor_height", 0, -kMaxCoordinate, kMaxCoordinate);
  surfaces.ceiling_height = map.number("ceiling_height", 128, -kMaxCoordinate, kMaxCoordinate);
  if (surfaces.ceiling_height < surfaces.floor_height + 56) {
    map.fail("ceiling_height must be at least 56 above floor_height (the player is 56 tall)");
  }
  surfaces.light = map.integer("light", 192, 0, 255);
  surfaces.floor_texture =
      name_index(map, YAML::Node(), "floor", map.text("floor", "gray_floor"), flat_texture_names());
  surfaces.ceiling_texture =
      name_index(map, YAML::Node(), "ceiling", map.text("ceiling", "dark_ceiling"), flat_texture_names());
  std::vector<Wall> walls;
  for (const YAML::Node& node : map.sequence("walls")) {
    YamlReader item(node, reader.source(), map.path_of("walls[]"));
    read_wall_item(item, walls);
  }
  if (walls.empty()) map.fail("walls: give at least one wall");
  // Building the grid tests each wall's box of cells: one wall across the whole map costs 250,000 tests.
  const std::uint64_t tests = grid_cell_tests(walls);
  if (tests > kMaxGridCellTests) {
    map.fail(
        fmt::format("walls: their bounding boxes span {} grid cells of {} x {} units in all, more than the {} "
                    "allowed; split long diagonal walls or use fewer",
                    tests, kMapCellSize, kMapCellSize, kMaxGridCellTests));
  }
  map.finish();
  auto built = std::make_shared<const Map>(std::move(walls), surfaces);
  if (built->most_walls_in_a_cell() > kMaxWallsPerCell) {  // every ray and render column through it tests them all
    map.fail(
        fmt::format("walls: {} walls cross one grid cell of {} x {} units, more than the {} allowed; remove "
                    "stacked or duplicate walls",
                    built->most_walls_in_a_cell(), kMapCellSize, kMapCellSize, kMaxWallsPerCell));
  }
  return built;
}

void check_placement(const YamlReader& reader, const Map& map, Vec2 p, double radius, const std::string& what) {
  if (!map.inside(p)) reader.fail(fmt::format("{} at ({}, {}) is outside the map's walls", what, p.x, p.y));
  if (map.blocking_wall(p, radius) >= 0) {
    reader.fail(fmt::format("{} at ({}, {}) overlaps a wall (radius {})", what, p.x, p.y, radius));
  }
}

void check_monster_placement(const YamlReader& reader, const Map& map, const MonsterSpawn& spawn) {
  const double radius = monster_class(spawn.kind).radius;
  const std::string name(monster_class(spawn.kind).name);
  check_placement(reader, map, spawn.position, radius, name);
  if (spawn.in_box) check_placement(reader, map, spawn.box_high, radius, name);
  // A respawn ring is checked at 64 points around it (a ring past the walls brought the monster back in the
  // void, where it stayed for the rest of the episode).
  if (spawn.respawn.enabled && spawn.respawn.place == RespawnPlace::kRing) {
    for (int k = 0; k < 64; ++k) {
      const Vec2 p = spawn.respawn.ring_center + direction(2 * kPi * k / 64) * spawn.respawn.ring_radius;
      check_placement(reader, map, p, radius, name + "'s respawn ring point");
    }
  }
}

RespawnRule read_respawn(YamlReader& reader) {
  RespawnRule rule;
  if (!reader.has("respawn")) return rule;
  YamlReader r = reader.section("respawn");
  rule.enabled = true;
  rule.delay_tics = r.integer("delay", 0, 0, 1000000);
  const std::string place = r.text("place", "same");
  if (place == "ring") {
    rule.place = RespawnPlace::kRing;
    rule.ring_center = r.point("center", {0, 0});
    rule.ring_radius = r.number("radius", 0, 1, kMaxCoordinate);
  } else if (place != "same") {
    r.fail(fmt::format("place '{}' is unknown; choose same or ring", place));
  }
  rule.health_growth = r.integer("health_growth", 0, 0, 100000);
  r.finish();
  return rule;
}

// Reads `key` as a box [[x0, y0], [x1, y1]] with x0 <= x1 and y0 <= y1.
void read_box(YamlReader& reader, const std::string& key, Vec2* low, Vec2* high) {
  const std::vector<YAML::Node> corners = reader.sequence(key);
  if (corners.size() != 2) reader.fail(fmt::format("'{}' needs exactly 2 corners: [[x0, y0], [x1, y1]]", key));
  *low = reader.parse_point(corners[0], key);
  *high = reader.parse_point(corners[1], key);
  if (low->x > high->x || low->y > high->y) {
    reader.fail(fmt::format("'{}': the first corner ({}, {}) must not exceed the second ({}, {}) in x or y", key,
                            low->x, low->y, high->x, high->y));
  }
  check_coordinate(reader, *low, key);
  check_coordinate(reader, *high, key);
}

// Where a monster spawns: exactly one of position, polar and position_box.
void read_monster_position(YamlReader& m, MonsterSpawn& spawn) {
  const int given = (m.has("position") ? 1 : 0) + (m.has("polar") ? 1 : 0) + (m.has("position_box") ? 1 : 0);
  if (given != 1) m.fail("give exactly one of position, polar and position_box");
  if (m.has("polar")) {
    YamlReader polar = m.section("polar");
    const Vec2 center = polar.point("center", {0, 0});
    const double radius = polar.number("radius", 0, 0, kMaxCoordinate);
    const double angle = degrees_to_radians(polar.number("angle", 0, -360, 360));
    polar.finish();
    spawn.position = center + direction(angle) * radius;
  } else if (m.has("position_box")) {
    read_box(m, "position_box", &spawn.position, &spawn.box_high);
    spawn.in_box = true;
  } else {
    spawn.position = m.point("position", {0, 0});
  }
}

// One monster entry; `respawns` says whether a respawn rule is allowed (not for a spawner's monsters).
MonsterSpawn read_monster(YamlReader& m, bool respawns) {
  MonsterSpawn spawn;
  const std::string name = m.required_text("class");
  const auto kind = monster_kind_from_name(name);
  if (!kind) m.fail(fmt::format("class '{}' is unknown; choose one of: {}", name, monster_kind_names()));
  spawn.kind = *kind;
  const MonsterClass& cls = monster_class(spawn.kind);
  read_monster_position(m, spawn);
  if (m.has("face")) {
    spawn.angle = angle_to(spawn.position, m.point("face", {0, 0}));
    if (m.has("angle")) m.fail("give either angle or face, not both");
  } else {
    spawn.angle = degrees_to_radians(m.number("angle", 0, -360, 360));
  }
  spawn.health = m.integer("health", cls.health, 1, 1000000);
  // At most the class's radius: a chase step is checked where it lands, so a longer one could pass a wall.
  spawn.speed = m.number("speed", cls.speed, 0, cls.radius);
  spawn.passive = m.boolean("passive", false);
  spawn.ends_episode = m.boolean("ends_episode", false);
  if (!respawns && m.has("respawn")) m.fail("a spawner's monsters do not respawn; remove 'respawn'");
  spawn.respawn = read_respawn(m);
  m.finish();
  return spawn;
}

MonsterSpawner read_monster_spawner(YamlReader& m) {
  MonsterSpawner spawner;
  spawner.first_tic = m.integer("first_tic", 0, 0, 100000000);
  spawner.period_tics = m.integer("period_tics", 1, 1, 1000000);
  spawner.max_alive = m.integer("max_alive", 64, 1, static_cast<int>(kMaxMonsters));
  spawner.monster = read_monster(m, false);
  return spawner;
}

ItemSpawn read_item(YamlReader& item) {
  ItemSpawn spawn;
  const std::string name = item.required_text("class");
  const auto kind = item_kind_from_name(name);
  if (!kind) item.fail(fmt::format("class '{}' is unknown; choose one of: {}", name, item_kind_names()));
  spawn.kind = *kind;
  spawn.position = item.point("position", {0, 0});
  if (!item.has("position")) item.fail("required key 'position' is missing");
  spawn.respawn_tics = item.integer("respawn", 0, 0, 1000000);
  spawn.reward = item.number("reward", 0, -1e6, 1e6);
  spawn.ends_episode = item.boolean("ends_episode", false);
  item.finish();
  return spawn;
}

// True when a point of an 8 x 8 lattice over the box [low, high] (the cells' centres) is inside the map.
bool box_reaches_inside(const Map& map, Vec2 low, Vec2 high) {
  constexpr int kLattice = 8;
  for (int i = 0; i < kLattice; ++i) {
    for (int j = 0; j < kLattice; ++j) {
      const Vec2 p{low.x + (high.x - low.x) * (i + 0.5) / kLattice, low.y + (high.y - low.y) * (j + 0.5) / kLattice};
      if (map.inside(p)) return true;
    }
  }
  return false;
}

ItemSpawner read_item_spawner(YamlReader& r, const Map& map) {
  ItemSpawner spawner;
  const std::string name = r.required_text("class");
  const auto kind = item_kind_from_name(name);
  if (!kind) r.fail(fmt::format("class '{}' is unknown; choose one of: {}", name, item_kind_names()));
  spawner.kind = *kind;
  spawner.health = r.integer("health", item_class(spawner.kind).health, 0, 1000);
  spawner.max_present = r.integer("max_present", 64, 1, static_cast<int>(kMaxItems));
  spawner.initial = r.integer("initial", 0, 0, spawner.max_present);
  spawner.first_tic = r.integer("first_tic", 0, 0, 100000000);
  spawner.period_tics = r.integer("period_tics", 0, 0, 1000000);
  spawner.area_low = map.min_corner();
  spawner.area_high = map.max_corner();
  if (r.has("area")) read_box(r, "area", &spawner.area_low, &spawner.area_high);
  if (!box_reaches_inside(map, spawner.area_low, spawner.area_high)) {  // every spawn would try and fail
    r.fail("area: none of it lies inside the map's walls; give a box over the floor where the items appear");
  }
  if (spawner.initial == 0 && spawner.period_tics == 0)
    r.fail("give initial > 0 or period_tics > 0 (it spawns nothing)");
  r.finish();
  return spawner;
}

FloorDamage read_floor_damage(YamlReader& reader) {
  FloorDamage damage;
  YamlReader r = reader.section("floor_damage");
  damage.amount = r.integer("amount", 0, 0, 1000);
  damage.period_tics = r.integer("period_tics", 32, 1, 1000000);
  r.finish();
  return damage;
}

// The player's start: `position`, or `starts` (a list of spots chosen uniformly; position defaults to the first).
void read_player_starts(YamlReader& player, PlayerStart& start) {
  if (player.has("starts")) {
    const std::vector<YAML::Node> starts = player.sequence("starts");
    if (starts.empty() || starts.size() > kMaxStarts)
      player.fail(fmt::format("starts: give 1 to {} spots", kMaxStarts));
    for (const YAML::Node& p : starts) start.starts.push_back(player.parse_point(p, "starts"));
  }
  start.position = player.point("position", start.starts.empty() ? Vec2{0, 0} : start.starts.front());
  for (const Vec2 p : start.starts) check_coordinate(player, p, "player start");
  check_coordinate(player, start.position, "player position");
}

void read_random_spawns(YamlReader& r, const Map& map, RandomSpawns& spawns) {
  spawns.enabled = true;
  spawns.start_tic = r.integer("start_tic", 105, 0, 100000000);
  spawns.period_tics = r.integer("period_tics", 10, 1, 1000000);
  spawns.max_monsters = r.integer("max_monsters", 32, 1, 256);
  spawns.min_player_distance = r.number("min_player_distance", 192, 0, 1e6);
  const double diagonal = length(map.max_corner() - map.min_corner());
  if (spawns.min_player_distance > diagonal) {  // no spot could qualify: every spawn would try and fail
    r.fail(
        fmt::format("min_player_distance {}: farther than any two points of the map ({:.0f} apart at most); "
                    "give a smaller distance",
                    spawns.min_player_distance, diagonal));
  }
  YamlReader probability = r.section("probability");
  double total = 0;
  for (int k = 0; k < kNumMonsterKinds; ++k) {
    const std::string name(monster_class(static_cast<MonsterKind>(k)).name);
    spawns.probability[static_cast<std::size_t>(k)] = probability.number(name, 0, 0, 1);
    total += spawns.probability[static_cast<std::size_t>(k)];
  }
  probability.finish();
  if (total <= 0) r.fail("probability: give at least one class a probability above 0");
  r.finish();
}

UtilityDef read_utility(YamlReader& u) {
  UtilityDef def;
  def.name = u.required_text("name");
  if (!is_safe_name(def.name, 32)) {
    u.fail(
        fmt::format("name '{}': use 1 to 32 letters, digits, '_', '.' or '-', starting with a letter or digit "
                    "(it names a progress.csv column)",
                    printable(def.name)));
  }
  const std::string quantity = u.required_text("quantity");
  const std::vector<std::string> quantities = {"reward", "health", "ammo", "kills", "armor"};
  def.quantity = static_cast<UtilityQuantity>(name_index(u, YAML::Node(), "quantity", quantity, quantities));
  def.scale = u.number("scale", 1, 1e-9, 1e9);
  def.doc = u.text("doc", "");
  u.finish();
  return def;
}

void read_rewards(YamlReader& reader, RewardRules& rules) {
  YamlReader r = reader.section("rewards");
  rules.per_kill = r.number("per_kill", 0, -1e6, 1e6);
  rules.living_reward = r.number("living_reward", 0, -1e6, 1e6);
  rules.death_penalty = r.number("death_penalty", 0, -1e6, 1e6);
  rules.per_shot = r.number("per_shot", 0, -1e6, 1e6);
  if (r.has("progress")) {
    YamlReader progress = r.section("progress");
    const std::string axis = progress.text("axis", "");
    if (axis == "x") {
      rules.progress = ProgressKind::kAxisX;
    } else if (axis == "y") {
      rules.progress = ProgressKind::kAxisY;
    } else if (!axis.empty()) {
      progress.fail(fmt::format("axis '{}' is unknown; choose x or y", axis));
    }
    if (progress.has("point")) {
      if (rules.progress != ProgressKind::kNone) progress.fail("give either axis or point, not both");
      rules.progress = ProgressKind::kTowardPoint;
      rules.progress_point = progress.point("point", {0, 0});
    }
    if (rules.progress == ProgressKind::kNone) progress.fail("give axis (x or y) or point [x, y]");
    rules.progress_per_unit = progress.number("per_unit", 1, -1e6, 1e6);
    progress.finish();
  }
  if (r.has("per_class")) {
    YamlReader per_class = r.section("per_class");
    for (int k = 0; k < kNumMonsterKinds; ++k) {
      const std::string name(monster_class(static_cast<MonsterKind>(k)).name);
      rules.per_class[static_cast<std::size_t>(k)] = per_class.number(name, 0, -1e6, 1e6);
    }
    per_class.finish();
  }
  r.finish();
}

// monster_spawners: each spawner, checked for placement; their max_alive add up to at most kMaxMonsters.
void read_monster_spawners(YamlReader& reader, Scenario& scenario) {
  if (!reader.has("monster_spawners")) return;
  const std::vector<YAML::Node> spawners = reader.sequence("monster_spawners");
  if (spawners.size() > kMaxSpawners) {
    reader.fail(fmt::format("monster_spawners: {} listed; at most {} are allowed", spawners.size(), kMaxSpawners));
  }
  int alive = 0;
  for (const YAML::Node& node : spawners) {
    YamlReader m(node, reader.source(), fmt::format("monster_spawners[{}]", scenario.monster_spawners.size()));
    scenario.monster_spawners.push_back(read_monster_spawner(m));
    check_monster_placement(m, *scenario.map, scenario.monster_spawners.back().monster);
    alive += scenario.monster_spawners.back().max_alive;
    if (alive > static_cast<int>(kMaxMonsters)) {
      m.fail(fmt::format("the spawners' max_alive add up to more than {}", kMaxMonsters));
    }
  }
}

// item_spawners: each spawner; their max_present add up to at most kMaxItems.
void read_item_spawners(YamlReader& reader, Scenario& scenario) {
  if (!reader.has("item_spawners")) return;
  const std::vector<YAML::Node> spawners = reader.sequence("item_spawners");
  if (spawners.size() > kMaxSpawners) {
    reader.fail(fmt::format("item_spawners: {} listed; at most {} are allowed", spawners.size(), kMaxSpawners));
  }
  int present = 0;
  for (const YAML::Node& node : spawners) {
    YamlReader r(node, reader.source(), fmt::format("item_spawners[{}]", scenario.item_spawners.size()));
    scenario.item_spawners.push_back(read_item_spawner(r, *scenario.map));
    present += scenario.item_spawners.back().max_present;
    if (present > static_cast<int>(kMaxItems)) {
      r.fail(fmt::format("the item spawners' max_present add up to more than {}", kMaxItems));
    }
  }
}

}  // namespace

std::shared_ptr<const Scenario> parse_scenario(const std::string& text, const std::string& source) {
  const YAML::Node root = parse_yaml(text, source);
  YamlReader reader(root, source, "");
  auto scenario = std::make_shared<Scenario>();
  scenario->name = reader.required_text("name");
  if (!is_safe_name(scenario->name)) {
    reader.fail(
        fmt::format("name '{}': use 1 to 64 letters, digits, '_', '.' or '-', starting with a letter or "
                    "digit (it names the run directory)",
                    printable(scenario->name)));
  }
  scenario->doc = reader.text("doc", "");
  scenario->skill = reader.integer("skill", 3, 1, 5);
  scenario->episode_start_time = reader.integer("episode_start_time", 0, 0, 1000000);
  scenario->episode_timeout = reader.integer("episode_timeout", 0, 0, 100000000);
  if (scenario->episode_timeout > 0 && scenario->episode_timeout <= scenario->episode_start_time) {
    reader.fail("episode_timeout must be 0 (none) or greater than episode_start_time");
  }
  scenario->buttons = reader.texts("buttons", {});
  if (scenario->buttons.empty() || scenario->buttons.size() > 8) reader.fail("buttons: give 1 to 8 buttons");
  for (const std::string& button : scenario->buttons) {
    if (!is_known_button(button)) {
      reader.fail(fmt::format("buttons: '{}' is unknown; choose from: {}", button, fmt::join(known_buttons(), ", ")));
    }
    if (std::count(scenario->buttons.begin(), scenario->buttons.end(), button) > 1) {
      reader.fail(fmt::format("buttons: '{}' is listed twice", button));
    }
  }
  scenario->game_variables = reader.texts("game_variables", {});
  const std::vector<std::string> variables = {"HEALTH",     "AMMO2",      "KILLCOUNT", "ARMOR",
                                              "POSITION_X", "POSITION_Y", "ANGLE"};
  for (const std::string& v : scenario->game_variables)
    name_index(reader, YAML::Node(), "game_variables", v, variables);
  scenario->corpses_vanish = reader.boolean("corpses_vanish", false);
  scenario->map = read_map(reader);

  YamlReader player = reader.section("player");
  read_player_starts(player, scenario->player);
  scenario->player.angle = degrees_to_radians(player.number("angle", 0, -360, 360));
  scenario->player.health = player.integer("health", 100, 1, 1000);
  scenario->player.armor = player.integer("armor", 0, 0, 200);
  scenario->player.ammo = player.integer("ammo", 50, 0, 1000);
  scenario->player.random_start = player.boolean("random_start", false);
  scenario->player.random_angle = player.boolean("random_angle", false);
  scenario->player.unarmed = player.boolean("unarmed", false);
  if (scenario->player.random_start && !scenario->player.starts.empty()) {
    player.fail("give either random_start or starts, not both");
  }
  if (scenario->player.unarmed && scenario->player.ammo > 0) player.fail("an unarmed player starts with ammo 0");
  scenario->player.damage_factor = player.number("damage_factor", 1, 0, 100);
  player.finish();
  check_placement(reader, *scenario->map, scenario->player.position, 16, "the player");
  for (const Vec2 start : scenario->player.starts) check_placement(reader, *scenario->map, start, 16, "a player start");

  YamlReader regen = reader.section("ammo_regen");
  scenario->ammo_regen.amount = regen.integer("amount", 0, 0, 1000);
  scenario->ammo_regen.period_tics = regen.integer("period_tics", 1, 1, 1000000);
  scenario->ammo_regen.cap = regen.integer("cap", 200, 0, 1000);
  regen.finish();
  read_rewards(reader, scenario->rewards);

  if (reader.has("monsters")) {
    const std::vector<YAML::Node> monsters = reader.sequence("monsters");
    if (monsters.size() > kMaxMonsters) {
      reader.fail(fmt::format("monsters: {} listed; at most {} are allowed", monsters.size(), kMaxMonsters));
    }
    for (const YAML::Node& node : monsters) {
      YamlReader m(node, source, fmt::format("monsters[{}]", scenario->monsters.size()));
      scenario->monsters.push_back(read_monster(m, true));
      check_monster_placement(m, *scenario->map, scenario->monsters.back());
    }
  }
  read_monster_spawners(reader, *scenario);
  if (reader.has("items")) {
    const std::vector<YAML::Node> items = reader.sequence("items");
    if (items.size() > kMaxItems) {
      reader.fail(fmt::format("items: {} listed; at most {} are allowed", items.size(), kMaxItems));
    }
    for (const YAML::Node& node : items) {
      YamlReader item(node, source, fmt::format("items[{}]", scenario->items.size()));
      scenario->items.push_back(read_item(item));
      const ItemSpawn& spawn = scenario->items.back();
      check_placement(item, *scenario->map, spawn.position, item_class(spawn.kind).radius,
                      std::string(item_class(spawn.kind).name));
    }
  }
  read_item_spawners(reader, *scenario);
  scenario->floor_damage = read_floor_damage(reader);
  if (reader.has("random_spawns")) {
    YamlReader spawns = reader.section("random_spawns");
    read_random_spawns(spawns, *scenario->map, scenario->random_spawns);
  }
  for (const YAML::Node& node : reader.sequence("utilities")) {
    YamlReader u(node, source, fmt::format("utilities[{}]", scenario->utilities.size()));
    scenario->utilities.push_back(read_utility(u));
    const std::string& name = scenario->utilities.back().name;
    for (std::size_t i = 0; i + 1 < scenario->utilities.size(); ++i) {
      if (scenario->utilities[i].name == name) u.fail(fmt::format("utility name '{}' is used twice", name));
    }
  }
  if (scenario->utilities.empty() || scenario->utilities.size() > static_cast<std::size_t>(kMaxUtilities)) {
    reader.fail(fmt::format("utilities: give 1 to {} utilities", kMaxUtilities));
  }
  reader.finish();
  return scenario;
}

std::string read_scenario_file(const std::string& path) {
  try {
    return read_file(path, kMaxScenarioBytes);
  } catch (const IoError& e) {
    throw EnvError(fmt::format("cannot read the scenario file {}; check the path", e.what()));
  }
}

std::shared_ptr<const Scenario> load_scenario_file(const std::string& path) {
  return parse_scenario(read_scenario_file(path), path);
}

}  // namespace ivrl::envs::game

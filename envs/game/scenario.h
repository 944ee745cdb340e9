#pragma once
// A scenario: the map, the player's start, the monsters and their respawn rules, ammo rules, rewards,
// buttons and the utility definition. Loaded from a YAML file (envs/scenarios/*.yaml; the format is
// documented in docs/scenarios.md) and immutable afterwards, shared by every env that plays it.

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "envs/game/geometry.h"
#include "envs/game/item_class.h"
#include "envs/game/map.h"
#include "envs/game/monster_class.h"

namespace ivrl::envs::game {

/// Where a killed monster comes back.
enum class RespawnPlace {
  kSame,  ///< its original spawn point and angle
  kRing,  ///< a uniformly random angle on a circle, facing the circle's centre
};

struct RespawnRule {
  bool enabled = false;  ///< respawn at all
  int delay_tics = 0;    ///< tics after the kill
  RespawnPlace place = RespawnPlace::kSame;
  Vec2 ring_center;        ///< kRing: the circle's centre
  double ring_radius = 0;  ///< kRing: its radius
  int health_growth = 0;   ///< added to the health of every respawn after the first life (1, 5, 9, ...)
};

struct MonsterSpawn {
  MonsterKind kind = MonsterKind::kZombieMan;
  Vec2 position;              ///< where it spawns; with `in_box`, the box's low corner
  bool in_box = false;        ///< spawn at a uniformly random point of [position, box_high] every time
  Vec2 box_high;              ///< in_box: the box's high corner
  double angle = 0;           ///< radians
  int health = 0;             ///< health of the first life
  double speed = 0;           ///< units per chase step
  bool passive = false;       ///< never wakes, moves or attacks (basic's Cacodemon hates a thing that is not there)
  bool ends_episode = false;  ///< killing it ends the episode (a goal, not a death)
  RespawnRule respawn;
};

/// Monsters added over time (take_cover: an imp every 60 tics at a random point of a line).
struct MonsterSpawner {
  MonsterSpawn monster;  ///< what each spawn is (respawn rules do not apply)
  int first_tic = 0;     ///< tic of the first spawn
  int period_tics = 1;   ///< tics between spawns
  int max_alive = 64;    ///< no spawn while this many of its monsters are alive
};

struct PlayerStart {
  Vec2 position;
  double angle = 0;  ///< radians
  int health = 100;
  int armor = 0;
  int ammo = 50;              ///< AMMO2 (bullets), multiplied by the skill's ammo factor (×2 on skills 1 and 5)
  bool random_start = false;  ///< start at a random free spot facing a random way
  std::vector<Vec2> starts;   ///< if any: start at one of these, chosen uniformly (map marker spots)
  bool random_angle = false;  ///< face a uniformly random direction at the start
  bool unarmed = false;       ///< no weapon at all, not even the fist (ViZDoom's ClearInventory)
  double damage_factor = 1;   ///< multiplies the damage the player takes (Deadly Corridor: 2)
};

/// A pickup placed by the scenario.
struct ItemSpawn {
  ItemKind kind = ItemKind::kMedkit;
  Vec2 position;
  int respawn_tics = 0;       ///< back this many tics after pickup (0: never)
  double reward = 0;          ///< added to the scenario reward on pickup
  bool ends_episode = false;  ///< picking it up ends the episode (a goal, not a death)
};

/// Pickups scattered at random free spots: some at the start, then one every period (health_gathering).
struct ItemSpawner {
  ItemKind kind = ItemKind::kMedkit;
  int health = 0;        ///< health each gives (the class's when the file names none)
  int initial = 0;       ///< placed at the episode start
  int first_tic = 0;     ///< tic of the first timed spawn
  int period_tics = 0;   ///< tics between timed spawns (0: none)
  int max_present = 64;  ///< no spawn while this many of its items lie in the world
  Vec2 area_low;         ///< spawn points are uniform in [area_low, area_high] (default: the map's bounds)
  Vec2 area_high;
};

/// A damaging floor (Doom's sector specials, e.g. 83 dDamage_LavaHefty: 8 every 32 tics).
struct FloorDamage {
  int amount = 0;        ///< damage per hit (0: none)
  int period_tics = 32;  ///< on every tic that is a multiple of this
};

/// Monsters appearing at random free spots (the Arena).
struct RandomSpawns {
  bool enabled = false;
  int start_tic = 105;                                 ///< first spawn tic
  int period_tics = 10;                                ///< one draw per class every period
  std::array<double, kNumMonsterKinds> probability{};  ///< per class and period
  int max_monsters = 32;                               ///< at most this many spawned monsters exist at once
  double min_player_distance = 192;                    ///< never closer to the player than this
};

/// Bullets added over time (Defend the Line: +1 every tic up to 200).
struct AmmoRegen {
  int amount = 0;       ///< bullets per period (0: none)
  int period_tics = 1;  ///< tics between additions
  int cap = 200;        ///< never above this
};

/// Reward for the player's progress each tic: along an axis (Δx or Δy), or toward a point (distance gained).
enum class ProgressKind { kNone, kAxisX, kAxisY, kTowardPoint };

struct RewardRules {
  double per_kill = 0;                               ///< added to the scenario reward per kill
  ProgressKind progress = ProgressKind::kNone;       ///< progress reward, if any
  Vec2 progress_point;                               ///< kTowardPoint: the goal
  double progress_per_unit = 1;                      ///< reward per map unit of progress
  std::array<double, kNumMonsterKinds> per_class{};  ///< added on top, per class killed
  double living_reward = 0;                          ///< per tic alive
  double death_penalty = 0;                          ///< subtracted once on death
  double per_shot = 0;                               ///< added per bullet fired (basic: -5)
};

/// Quantity a utility measures per agent step.
enum class UtilityQuantity {
  kReward,  ///< the native step reward
  kHealth,  ///< Δ HEALTH
  kAmmo,    ///< Δ AMMO2
  kKills,   ///< Δ KILLCOUNT
  kArmor,   ///< Δ ARMOR
};

struct UtilityDef {
  std::string name;
  UtilityQuantity quantity = UtilityQuantity::kReward;
  double scale = 1;  ///< the quantity is divided by this
  std::string doc;
};

struct Scenario {
  std::string name;
  std::string doc;
  std::shared_ptr<const Map> map;
  PlayerStart player;
  int skill = 3;               ///< 1..5
  int episode_start_time = 0;  ///< tics simulated before the first observation
  int episode_timeout = 0;     ///< tics from the start (0: none)
  std::vector<std::string> buttons;
  std::vector<std::string> game_variables;
  std::vector<MonsterSpawn> monsters;
  std::vector<MonsterSpawner> monster_spawners;
  std::vector<ItemSpawn> items;
  std::vector<ItemSpawner> item_spawners;
  RandomSpawns random_spawns;
  FloorDamage floor_damage;
  bool corpses_vanish = false;  ///< killed monsters disappear at once
  AmmoRegen ammo_regen;
  RewardRules rewards;
  std::vector<UtilityDef> utilities;
};

/// Parses a scenario from YAML `text`; `source` (a file name) prefixes every error. Throws EnvError with
/// the line and key at fault.
std::shared_ptr<const Scenario> parse_scenario(const std::string& text, const std::string& source);
/// The text of the scenario file at `path` (a regular file of at most 1 MiB). Throws EnvError.
std::string read_scenario_file(const std::string& path);
/// Loads the scenario file at `path`.
std::shared_ptr<const Scenario> load_scenario_file(const std::string& path);

}  // namespace ivrl::envs::game

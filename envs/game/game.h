#pragma once
// The tic-based simulation (35 tics/s) of one scenario: player movement and weapon, monsters, projectiles,
// respawns, ammo rules and the scenario reward. It behaves like ViZDoom's ZDoom engine on the shipped
// scenarios (numbers in shared/reference/scenarios.md). All mutable state lives here, including the RNG;
// the scenario and map are shared and immutable. Same scenario, seed and inputs → identical state.

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "core/rng.h"
#include "envs/game/scenario.h"

namespace ivrl::envs::game {

inline constexpr int kTicsPerSecond = 35;
/// The longest episode, in tics (about 355 days of game time): one whose scenario has no timeout and nothing
/// that ends it is truncated here, before the tic counter (an int) could overflow.
inline constexpr int kMaxEpisodeTics = 1 << 30;

/// Buttons held during one tic.
struct TicInput {
  bool attack = false;
  bool turn_left = false;
  bool turn_right = false;
  bool move_left = false;
  bool move_right = false;
  bool move_forward = false;
  bool move_backward = false;
};

enum class Weapon { kFist, kPistol, kNone };  ///< kNone: an emptied inventory (nothing drawn or fired)
enum class WeaponPhase { kReady, kFiring, kLowering, kRaising };

struct Player {
  Vec2 pos;
  Vec2 vel;
  double angle = 0;
  double radius = 16;
  double mass = 100;
  int health = 100;
  int armor = 0;
  int ammo = 0;
  bool dead = false;
  int turn_held = 0;  ///< consecutive tics a turn button has been held
  Weapon weapon = Weapon::kPistol;
  WeaponPhase phase = WeaponPhase::kReady;
  int frame = 0;       ///< frame of the firing sequence
  int frame_tics = 0;  ///< tics left in the current weapon frame
  int refire = 0;      ///< shots in the current held burst after the first
  int flash_tics = 0;  ///< muzzle flash still visible
  /// Health lost this episode: 64 bits, since medikits refill what it counts (an untimed episode of 2M tics
  /// beside poison vials passed 2^31).
  std::int64_t damage_taken = 0;
  int shots_fired = 0;  ///< bullets used this episode
};

enum class MonsterState { kIdle, kChase, kMelee, kRanged, kPain, kDead };

/// Target of a monster: the player, or another monster (infighting).
inline constexpr int kTargetPlayer = -1;

struct Monster {
  MonsterKind kind = MonsterKind::kZombieMan;
  Vec2 pos;
  double angle = 0;
  int health = 0;
  double speed = 0;
  MonsterState state = MonsterState::kIdle;
  int frame = 0;    ///< frame within an attack sequence
  int tics = 0;     ///< tics left in the current frame
  int movedir = 8;  ///< 0..7 = E, NE, N, NW, W, SW, S, SE; 8 = none
  int movecount = 0;
  int reaction_time = 8;
  bool just_attacked = false;
  bool just_hit = false;
  int target = kTargetPlayer;
  int lives = 0;              ///< times this slot has spawned
  int threshold = 0;          ///< chase steps left before it may switch targets again (infighting)
  bool present = false;       ///< in the world (alive, or a corpse that stays)
  int death_tic = 0;          ///< tic of the last death
  bool passive = false;       ///< never wakes, moves or attacks
  bool ends_episode = false;  ///< its death ends the episode
  int spawner = -1;           ///< index of the MonsterSpawner that made it (−1: a scenario slot or a random spawn)
};

struct Projectile {
  Vec2 pos;
  Vec2 vel;
  double radius = 6;
  Damage damage;
  int owner = -1;  ///< monster index
  MonsterKind kind = MonsterKind::kDoomImp;
  bool active = false;
};

/// A pickup in the world.
struct Item {
  ItemKind kind = ItemKind::kMedkit;
  Vec2 pos;
  bool present = false;
  int respawn_tic = 0;  ///< tic it comes back (when picked up and respawning)
  int health = 0;       ///< health it gives
  int spawner = -1;     ///< index of the ItemSpawner that placed it (−1: a scenario item)
};

/// Short-lived visual effects (no effect on the simulation): bullet puffs on walls, blood on things.
enum class EffectKind { kPuff, kBlood };
struct Effect {
  Vec2 pos;
  EffectKind kind = EffectKind::kPuff;
  int tics_left = 0;  ///< 0: free slot
};
inline constexpr int kEffectTics = 8;
/// Tics a killed monster stays visible, falling, before it vanishes or becomes a corpse.
inline constexpr int kDeathTics = 10;

/// ViZDoom game variables.
struct GameVariables {
  double health = 0;
  double ammo2 = 0;
  double killcount = 0;
  double armor = 0;
  double position_x = 0;
  double position_y = 0;
  double angle = 0;  ///< degrees in [0, 360)
};

class Game {
 public:
  explicit Game(std::shared_ptr<const Scenario> scenario);

  /// Starts a new episode from `seed` and simulates the scenario's episode_start_time tics without input.
  void reset(std::uint64_t seed);
  /// Advances one tic with `input` held. No effect once the episode is over.
  void tick(const TicInput& input);

  bool episode_over() const { return player_.dead || goal_reached_ || timed_out(); }
  /// True once an item that ends the episode was picked up.
  bool goal_reached() const { return goal_reached_; }
  /// At the scenario's episode_timeout, or at kMaxEpisodeTics whatever it says (the tic counter never wraps).
  bool timed_out() const {
    return (scenario_->episode_timeout > 0 && tic_ >= scenario_->episode_timeout) || tic_ >= kMaxEpisodeTics;
  }
  int tic() const { return tic_; }
  int kills() const { return kills_; }
  /// The scenario reward variable: kill rewards so far.
  double scenario_reward() const { return scenario_reward_; }
  GameVariables variables() const;

  const Scenario& scenario() const { return *scenario_; }
  const Map& map() const { return *scenario_->map; }
  const Player& player() const { return player_; }
  const std::vector<Monster>& monsters() const { return monsters_; }
  const std::vector<Projectile>& projectiles() const { return projectiles_; }
  const std::array<Effect, 32>& effects() const { return effects_; }
  const std::vector<Item>& items() const { return items_; }
  /// Monsters that are alive now.
  int monsters_alive() const;
  /// Bullets pickups give per listed bullet: 2 on skills 1 and 5, else 1.
  int ammo_factor() const { return scenario_->skill == 1 || scenario_->skill == 5 ? 2 : 1; }

  /// Test hooks: place the player or a monster, or set a value mid-episode.
  Player& mutable_player() { return player_; }
  Monster& mutable_monster(int index) { return monsters_[static_cast<std::size_t>(index)]; }

  /// Damages the player by `amount` (before skill and armor), knocking the player away from `inflictor`
  /// (the attacker, or the projectile that hit) by amount · 12.5 / mass units/tic, as Doom does.
  void damage_player(int amount, Vec2 inflictor);
  /// Damages monster `index` by `amount`; `source` is a monster index or kTargetPlayer.
  void damage_monster(int index, int amount, int source);
  /// True if monster `index` is alive.
  bool alive(int index) const {
    const Monster& m = monsters_[static_cast<std::size_t>(index)];
    return m.present && m.state != MonsterState::kDead;
  }

 private:
  // player.cpp
  void player_think(const TicInput& input);
  void player_turn(const TicInput& input);
  void player_move(const TicInput& input);
  void player_weapon(const TicInput& input);
  void weapon_fire_frame();
  /// A_WeaponReady, every tic in the ready state and on entering it: switch when out of ammo, fire when held.
  void weapon_ready(const TicInput& input);
  /// A_ReFire, as the last weapon frame is entered: fire again while the trigger is held, else stay.
  void weapon_refire(const TicInput& input);
  bool player_try_move(Vec2 to) const;

  // monster_ai.cpp
  void monster_think(int index);
  void enter_chase(int index);
  void enter_attack(int index, MonsterState state);
  void run_frames(int index);
  void do_frame_action(int index, FrameAction action);
  void look(int index);
  void chase(int index);
  bool check_melee_range(int index) const;
  bool check_missile_range(int index);
  void new_chase_dir(int index);
  bool try_walk(int index);
  bool monster_move(int index);
  bool monster_try_move(int index, Vec2 to) const;
  void wake_all();

  // combat.cpp
  void hitscan(Vec2 origin, double angle, double range, int damage, int shooter);
  void spawn_projectile(int owner);
  void move_projectiles();
  int roll(Damage damage);

  // game.cpp
  void spawn_monster(int slot, bool respawn);
  /// Resets `m` to a fresh first life of `spawn` (its position drawn from the box if it has one).
  void place_monster(Monster& m, const MonsterSpawn& spawn);
  /// Index of an entry for a monster spawned during the episode: a spawned one dead long enough is
  /// reused, else one is appended within the reserved capacity; −1 when full.
  int dynamic_monster_entry();
  /// True when a thing of box half-size `radius` fits at `p`: inside the walls, touching none, overlapping
  /// neither the player nor a live monster other than `self`.
  bool spot_is_free(Vec2 p, double radius, int self) const;
  void update_monster_spawners();
  void update_floor_damage();
  void kill_monster(int index, int source);
  void update_respawns();
  void update_ammo_regen();
  void pick_up_items();
  /// Places one item of spawner `index` at a random free spot of its area; false when none was found or
  /// the spawner has max_present items lying around.
  bool spawn_item(int index);
  void update_item_spawners();
  void update_random_spawns();
  void nightmare_respawn(std::size_t slot);
  /// A random spot inside the walls where a box of half-size `radius` fits, away from the player
  /// by `min_player_distance`; false after a bounded number of tries.
  bool find_free_spot(double radius, double min_player_distance, Vec2* out);
  /// `tics` of a monster frame, halved for the Demon's frames on skill 5 (ZDoom's Fast states).
  int frame_tics(const Monster& m, int tics) const;
  void update_progress_reward(Vec2 before);
  void update_visuals();
  void add_effect(Vec2 pos, EffectKind kind);

  /// Position and angle of the target of monster `index`.
  Vec2 target_pos(const Monster& m) const;
  double target_radius(const Monster& m) const;
  bool target_alive(const Monster& m) const;

  std::shared_ptr<const Scenario> scenario_;
  Rng rng_;
  Player player_;
  std::vector<Monster> monsters_;        ///< scenario spawn slots first, then random spawns
  std::vector<Projectile> projectiles_;  ///< slots reused once inactive
  std::array<Effect, 32> effects_{};
  std::vector<Item> items_;  ///< one per scenario item
  bool goal_reached_ = false;
  int tic_ = 0;
  int kills_ = 0;
  double scenario_reward_ = 0;
};

/// Unit vector of Doom's 8 movement directions (0 = east, counter-clockwise).
Vec2 move_direction(int movedir);

}  // namespace ivrl::envs::game

#pragma once
// The monster roster: ZDoom's actor definitions reduced to what the simulation needs (health, radius,
// speed, state timings, pain chance, attacks). Immutable data; see shared/reference/scenarios.md.

#include <array>
#include <optional>
#include <string_view>

namespace ivrl::envs::game {

enum class MonsterKind : int {
  kZombieMan,
  kShotgunGuy,
  kChaingunGuy,
  kDoomImp,
  kDemon,
  kMarineChainsaw,
  kHellKnight,
  kCacodemon,
};
inline constexpr int kNumMonsterKinds = 8;

/// What an attack frame does when it is entered.
enum class FrameAction : int {
  kNone,
  kFaceTarget,  ///< turn to the target
  kMelee,       ///< damage the target if within melee range
  kMissile,     ///< melee if in range, else launch the class's projectile
  kHitscan,     ///< fire `pellets` bullets
  kRefire,      ///< keep attacking while the target is visible (and in range for melee), else back to chase
};

struct Frame {
  int tics;
  FrameAction action;
};

/// Damage `multiplier · (1..dice)`, as in Doom's ((P_Random() % dice) + 1) * multiplier.
struct Damage {
  int multiplier = 0;
  int dice = 1;
};

/// An attack: the frames it plays, the frame the attack loops back to on refire, and its damage.
struct AttackSequence {
  std::array<Frame, 4> frames{};
  int num_frames = 0;
  int refire_to = 0;  ///< frame index a kRefire frame jumps back to
};

struct MonsterClass {
  std::string_view name;
  int health;
  double radius;
  double height;
  double speed;     ///< units per chase step
  int chase_tics;   ///< tics per chase frame
  int pain_chance;  ///< out of 256
  int pain_tics;    ///< total tics of the pain state
  bool has_melee;
  bool has_ranged;
  AttackSequence melee;
  AttackSequence ranged;
  Damage melee_damage;
  Damage ranged_damage;          ///< per bullet, or on projectile impact
  int pellets;                   ///< bullets per hitscan frame (0: the ranged attack is a projectile)
  double spread_degrees;         ///< hitscan spread ±
  double projectile_speed;       ///< units per tic (normal skill)
  double fast_projectile_speed;  ///< units per tic on skill 5
  double projectile_radius;
  double mass;  ///< divides damage knockback (Doom: thrust = damage · 12.5 / mass units/tic)
};

/// The class table entry of `kind`.
const MonsterClass& monster_class(MonsterKind kind);
/// The kind named `name` (ZDoom class names, e.g. "DoomImp"; "Marine" is the chainsaw marine), if any.
std::optional<MonsterKind> monster_kind_from_name(std::string_view name);
/// All class names, for messages.
std::string_view monster_kind_names();

}  // namespace ivrl::envs::game

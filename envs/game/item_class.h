#pragma once
// Pickups: what each gives and its cap, after Doom's P_TouchSpecialThing.

#include <optional>
#include <string_view>

namespace ivrl::envs::game {

enum class ItemKind : int { kMedkit, kStimpack, kClip, kAmmoBox, kGreenArmor, kPoison };
inline constexpr int kNumItemKinds = 6;

struct ItemClass {
  std::string_view name;
  double radius;   ///< pickup box half-size (the player's box must overlap it)
  int health;      ///< health given, up to health_cap
  int health_cap;  ///< 100: medkits and stimpacks never heal past it
  int ammo;        ///< bullets given (× the skill's ammo factor), up to 200
  int armor;       ///< armor set to this when the current armor is lower (green armor: 100)
  int damage;      ///< damage done to the player on pickup (health_gathering_supreme's poison vial: 30)
};

const ItemClass& item_class(ItemKind kind);
std::optional<ItemKind> item_kind_from_name(std::string_view name);
std::string_view item_kind_names();

}  // namespace ivrl::envs::game

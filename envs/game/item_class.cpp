#include "envs/game/item_class.h"

#include <array>

namespace ivrl::envs::game {

namespace {
// clang-format off
constexpr std::array<ItemClass, kNumItemKinds> kItems = {{
    // name, radius, health, health cap, ammo, armor, damage
    {"Medikit",    20, 25, 100,  0,   0,  0},
    {"Stimpack",   20, 10, 100,  0,   0,  0},
    {"Clip",       20,  0,   0, 10,   0,  0},
    {"ClipBox",    20,  0,   0, 50,   0,  0},
    {"GreenArmor", 20,  0,   0,  0, 100,  0},
    {"Poison",     20,  0,   0,  0,   0, 30},
}};
// clang-format on
}  // namespace

const ItemClass& item_class(ItemKind kind) {
  return kItems[static_cast<std::size_t>(kind)];
}

std::optional<ItemKind> item_kind_from_name(std::string_view name) {
  for (std::size_t i = 0; i < kItems.size(); ++i) {
    if (kItems[i].name == name) return static_cast<ItemKind>(i);
  }
  return std::nullopt;
}

std::string_view item_kind_names() {
  return "Medikit, Stimpack, Clip, ClipBox, GreenArmor, Poison";
}

}  // namespace ivrl::envs::game

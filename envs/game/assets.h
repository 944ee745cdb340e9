#pragma once
// Procedurally generated, immutable art: wall textures, flat colours, monster and projectile sprites and
// the player's weapon. No copyrighted assets; generated once and shared by every env (const after build).

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "envs/game/item_class.h"
#include "envs/game/monster_class.h"

namespace ivrl::envs::game {

/// A column-major image (texel (u, v) at u·height + v) with a gray plane, RGB planes and an alpha mask.
struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> gray;
  std::vector<std::uint8_t> red;
  std::vector<std::uint8_t> green;
  std::vector<std::uint8_t> blue;
  std::vector<std::uint8_t> alpha;  ///< 1 opaque, 0 transparent (sprites only)

  std::size_t index(int u, int v) const {
    return static_cast<std::size_t>(u) * static_cast<std::size_t>(height) + static_cast<std::size_t>(v);
  }
};

struct Rgb {
  std::uint8_t r = 0;
  std::uint8_t g = 0;
  std::uint8_t b = 0;
};

/// A sprite and its size in the world.
struct Sprite {
  Image image;
  double world_width = 0;   ///< map units
  double world_height = 0;  ///< map units above the floor
  bool bright = false;      ///< drawn at full light (fireballs, muzzle flash)
};

/// A wall texture and its box-filtered mip levels: level L has 64 / 2^L texels per side, each covering
/// 2^L map units, so distant walls are drawn without aliasing.
struct MipTexture {
  std::vector<Image> levels;  ///< levels[0] is the full 64×64 texture
};

struct Assets {
  std::vector<std::string> wall_names;  ///< names scenario files use, index = texture id
  std::vector<MipTexture> walls;        ///< 64×64 and its mip levels
  std::vector<std::string> flat_names;  ///< floor/ceiling names, index = flat id
  std::vector<Rgb> flats;               ///< one colour per flat
  std::array<Sprite, kNumMonsterKinds> monsters;
  Sprite fireball;                          ///< imp projectile
  Sprite knight_ball;                       ///< hell knight projectile
  Sprite caco_ball;                         ///< cacodemon projectile
  Sprite puff;                              ///< bullet hitting a wall
  Sprite blood;                             ///< bullet hitting a thing
  std::array<Sprite, kNumItemKinds> items;  ///< pickups, by ItemKind
  Image pistol;                             ///< weapon overlay, screen-space
  Image fist;
  Image muzzle_flash;

  /// Texture id of `name`, or −1.
  int wall_index(std::string_view name) const;
  /// Flat id of `name`, or −1.
  int flat_index(std::string_view name) const;
};

/// Wall texture names in texture-id order (what scenario files may name).
const std::vector<std::string>& wall_texture_names();
/// Floor and ceiling names in flat-id order.
const std::vector<std::string>& flat_texture_names();

/// Builds the art (deterministic: the same bytes on every run).
std::shared_ptr<const Assets> make_assets();

/// ITU-R BT.601 luma of an RGB colour, as OpenCV's RGB→GRAY computes it.
inline std::uint8_t luma(std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  return static_cast<std::uint8_t>((299 * r + 587 * g + 114 * b + 500) / 1000);
}

}  // namespace ivrl::envs::game

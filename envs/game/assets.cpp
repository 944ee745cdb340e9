#include "envs/game/assets.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/rng.h"

namespace ivrl::envs::game {

namespace {

constexpr int kTextureSize = 64;

Image blank(int width, int height, bool with_alpha) {
  Image image;
  image.width = width;
  image.height = height;
  const auto n = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  image.gray.assign(n, 0);
  image.red.assign(n, 0);
  image.green.assign(n, 0);
  image.blue.assign(n, 0);
  if (with_alpha) image.alpha.assign(n, 0);
  return image;
}

std::uint8_t clamp_byte(double v) {
  return static_cast<std::uint8_t>(std::clamp(std::lround(v), 0L, 255L));
}

void put(Image& image, int u, int v, Rgb c) {
  if (u < 0 || v < 0 || u >= image.width || v >= image.height) return;
  const std::size_t i = image.index(u, v);
  image.red[i] = c.r;
  image.green[i] = c.g;
  image.blue[i] = c.b;
  image.gray[i] = luma(c.r, c.g, c.b);
  if (!image.alpha.empty()) image.alpha[i] = 1;
}

// Halves an image by averaging 2×2 texel blocks.
Image half(const Image& src) {
  Image dst = blank(src.width / 2, src.height / 2, false);
  for (int u = 0; u < dst.width; ++u) {
    for (int v = 0; v < dst.height; ++v) {
      auto average = [&](const std::vector<std::uint8_t>& plane) {
        const int sum = plane[src.index(2 * u, 2 * v)] + plane[src.index(2 * u + 1, 2 * v)] +
                        plane[src.index(2 * u, 2 * v + 1)] + plane[src.index(2 * u + 1, 2 * v + 1)];
        return static_cast<std::uint8_t>((sum + 2) / 4);
      };
      const std::size_t i = dst.index(u, v);
      dst.red[i] = average(src.red);
      dst.green[i] = average(src.green);
      dst.blue[i] = average(src.blue);
      dst.gray[i] = average(src.gray);
    }
  }
  return dst;
}

MipTexture mipmapped(Image image) {
  MipTexture texture;
  texture.levels.push_back(std::move(image));
  while (texture.levels.back().width > 1) texture.levels.push_back(half(texture.levels.back()));
  return texture;
}

Rgb scale(Rgb c, double f) {
  return {clamp_byte(c.r * f), clamp_byte(c.g * f), clamp_byte(c.b * f)};
}

// A wall texture: a base colour modulated by a pattern function f(u, v) ∈ [0, 1.3] and per-texel noise.
template <class Pattern>
Image texture(Rgb base, std::uint64_t seed, double noise, Pattern pattern) {
  Image image = blank(kTextureSize, kTextureSize, false);
  Rng rng(seed);
  for (int u = 0; u < kTextureSize; ++u) {
    for (int v = 0; v < kTextureSize; ++v) {
      const double n = 1.0 + noise * (rng.uniform() - 0.5);
      put(image, u, v, scale(base, pattern(u, v) * n));
    }
  }
  return image;
}

void ellipse(Image& image, double cu, double cv, double ru, double rv, Rgb color) {
  for (int u = static_cast<int>(cu - ru); u <= static_cast<int>(cu + ru) + 1; ++u) {
    for (int v = static_cast<int>(cv - rv); v <= static_cast<int>(cv + rv) + 1; ++v) {
      const double du = (u + 0.5 - cu) / ru;
      const double dv = (v + 0.5 - cv) / rv;
      if (du * du + dv * dv <= 1.0) put(image, u, v, color);
    }
  }
}

void rect(Image& image, int u0, int v0, int u1, int v1, Rgb color) {
  for (int u = u0; u < u1; ++u) {
    for (int v = v0; v < v1; ++v) put(image, u, v, color);
  }
}

// A humanoid: legs, torso, arms, head; v grows downward (v = 0 is the top of the sprite).
Image humanoid(int width, int height, Rgb body, Rgb legs, Rgb head, Rgb accent) {
  Image image = blank(width, height, true);
  const double cx = width / 2.0;
  rect(image, static_cast<int>(cx - width * 0.28), static_cast<int>(height * 0.62), static_cast<int>(cx - width * 0.06),
       height, legs);
  rect(image, static_cast<int>(cx + width * 0.06), static_cast<int>(height * 0.62), static_cast<int>(cx + width * 0.28),
       height, legs);
  ellipse(image, cx, height * 0.45, width * 0.34, height * 0.22, body);
  rect(image, 0, static_cast<int>(height * 0.3), static_cast<int>(width * 0.16), static_cast<int>(height * 0.6), body);
  rect(image, static_cast<int>(width * 0.84), static_cast<int>(height * 0.3), width, static_cast<int>(height * 0.6),
       body);
  ellipse(image, cx, height * 0.15, width * 0.2, height * 0.13, head);
  ellipse(image, cx, height * 0.45, width * 0.12, height * 0.08, accent);
  return image;
}

Sprite monster_sprite(MonsterKind kind) {
  const MonsterClass& cls = monster_class(kind);
  Sprite sprite;
  sprite.world_width = cls.radius * 2.2;
  sprite.world_height = cls.height;
  const int w = static_cast<int>(sprite.world_width);
  const int h = static_cast<int>(cls.height);
  switch (kind) {
    case MonsterKind::kZombieMan:
      sprite.image = humanoid(w, h, {110, 120, 60}, {70, 60, 40}, {200, 160, 120}, {60, 70, 30});
      break;
    case MonsterKind::kShotgunGuy:
      sprite.image = humanoid(w, h, {40, 40, 40}, {90, 30, 30}, {200, 160, 120}, {150, 150, 150});
      break;
    case MonsterKind::kChaingunGuy:
      sprite.image = humanoid(w, h, {160, 40, 30}, {60, 60, 60}, {170, 130, 100}, {230, 230, 230});
      break;
    case MonsterKind::kDoomImp: {
      sprite.image = humanoid(w, h, {120, 70, 35}, {100, 60, 30}, {140, 80, 40}, {240, 120, 40});
      for (int i = 0; i < 5; ++i) {  // white spikes on the shoulders and back
        ellipse(sprite.image, w * (0.15 + 0.175 * i), h * 0.28, 2, 3, {235, 235, 220});
      }
      break;
    }
    case MonsterKind::kDemon: {
      Image image = blank(w, h, true);
      ellipse(image, w / 2.0, h * 0.55, w * 0.48, h * 0.35, {230, 120, 150});  // bulky pink body
      rect(image, static_cast<int>(w * 0.18), static_cast<int>(h * 0.8), static_cast<int>(w * 0.36), h, {170, 80, 100});
      rect(image, static_cast<int>(w * 0.64), static_cast<int>(h * 0.8), static_cast<int>(w * 0.82), h, {170, 80, 100});
      ellipse(image, w / 2.0, h * 0.3, w * 0.3, h * 0.2, {240, 140, 170});  // head
      ellipse(image, w / 2.0, h * 0.36, w * 0.2, h * 0.07, {90, 10, 20});   // open mouth
      rect(image, static_cast<int>(w * 0.32), static_cast<int>(h * 0.33), static_cast<int>(w * 0.68),
           static_cast<int>(h * 0.35), {250, 250, 240});
      sprite.image = std::move(image);
      break;
    }
    case MonsterKind::kMarineChainsaw: {
      sprite.image = humanoid(w, h, {40, 140, 50}, {30, 90, 35}, {200, 160, 120}, {20, 60, 20});
      rect(sprite.image, static_cast<int>(w * 0.55), static_cast<int>(h * 0.42), w, static_cast<int>(h * 0.5),
           {190, 190, 200});  // saw blade
      break;
    }
    case MonsterKind::kHellKnight:
      sprite.image = humanoid(w, h, {200, 180, 150}, {120, 100, 80}, {210, 190, 160}, {60, 160, 60});
      break;
    case MonsterKind::kCacodemon: {
      Image image = blank(w, h, true);
      ellipse(image, w / 2.0, h / 2.0, w * 0.48, h * 0.46, {190, 30, 30});   // round red body
      ellipse(image, w / 2.0, h * 0.35, w * 0.14, h * 0.12, {60, 200, 60});  // one green eye
      ellipse(image, w / 2.0, h * 0.35, w * 0.06, h * 0.06, {20, 60, 160});  // its pupil
      ellipse(image, w / 2.0, h * 0.68, w * 0.28, h * 0.12, {70, 0, 10});    // the mouth
      rect(image, static_cast<int>(w * 0.3), static_cast<int>(h * 0.6), static_cast<int>(w * 0.7),
           static_cast<int>(h * 0.63), {245, 245, 235});  // teeth
      sprite.image = std::move(image);
      break;
    }
  }
  return sprite;
}

Sprite ball_sprite(Rgb outer, Rgb inner, double world_size) {
  Sprite sprite;
  sprite.world_width = world_size;
  sprite.world_height = world_size;
  sprite.bright = true;
  const int n = 16;
  sprite.image = blank(n, n, true);
  ellipse(sprite.image, n / 2.0, n / 2.0, n / 2.0, n / 2.0, outer);
  ellipse(sprite.image, n / 2.0, n / 2.0, n / 4.0, n / 4.0, inner);
  return sprite;
}

std::array<Sprite, kNumItemKinds> make_item_sprites() {
  std::array<Sprite, kNumItemKinds> items;
  auto sized = [](int w, int h) {
    Sprite sprite;
    sprite.world_width = w;
    sprite.world_height = h;
    sprite.image = blank(w, h, true);
    return sprite;
  };
  // Medikit: a white box with a red cross; stimpack: the same, smaller.
  for (const ItemKind kind : {ItemKind::kMedkit, ItemKind::kStimpack}) {
    const int size = kind == ItemKind::kMedkit ? 28 : 16;
    Sprite sprite = sized(size, size * 2 / 3);
    Image& image = sprite.image;
    rect(image, 0, 0, image.width, image.height, {235, 235, 235});
    rect(image, image.width * 2 / 5, 1, image.width * 3 / 5, image.height - 1, {200, 20, 20});
    rect(image, image.width / 5, image.height / 3, image.width * 4 / 5, image.height * 2 / 3, {200, 20, 20});
    items[static_cast<std::size_t>(kind)] = std::move(sprite);
  }
  Sprite clip = sized(8, 12);  // an upright magazine
  rect(clip.image, 0, 0, 8, 12, {120, 100, 50});
  rect(clip.image, 0, 0, 8, 3, {200, 180, 90});
  items[static_cast<std::size_t>(ItemKind::kClip)] = std::move(clip);
  Sprite box = sized(28, 14);  // a box of bullets
  rect(box.image, 0, 0, 28, 14, {110, 85, 40});
  rect(box.image, 2, 2, 26, 6, {220, 190, 70});
  items[static_cast<std::size_t>(ItemKind::kAmmoBox)] = std::move(box);
  Sprite armor = sized(30, 24);  // a green vest with a neck opening
  ellipse(armor.image, 15, 12, 14, 12, {40, 200, 60});
  for (int u = 11; u < 19; ++u) {
    for (int v = 0; v < 6; ++v) armor.image.alpha[armor.image.index(u, v)] = 0;
  }
  armor.bright = true;
  items[static_cast<std::size_t>(ItemKind::kGreenArmor)] = std::move(armor);
  Sprite poison = sized(10, 16);  // a dark vial with a purple liquid
  rect(poison.image, 3, 0, 7, 4, {90, 90, 90});
  ellipse(poison.image, 5, 10, 5, 6, {130, 30, 160});
  items[static_cast<std::size_t>(ItemKind::kPoison)] = std::move(poison);
  return items;
}

}  // namespace

const std::vector<std::string>& wall_texture_names() {
  static const std::vector<std::string> kNames = {"brick", "stone", "metal", "wood",  "tech",
                                                  "crate", "door",  "panel", "slime", "silver"};
  return kNames;
}

const std::vector<std::string>& flat_texture_names() {
  static const std::vector<std::string> kNames = {"gray_floor",   "brown_floor",   "green_floor",
                                                  "dark_ceiling", "light_ceiling", "nukage"};
  return kNames;
}

int Assets::wall_index(std::string_view name) const {
  for (std::size_t i = 0; i < wall_names.size(); ++i) {
    if (wall_names[i] == name) return static_cast<int>(i);
  }
  return -1;
}

int Assets::flat_index(std::string_view name) const {
  for (std::size_t i = 0; i < flat_names.size(); ++i) {
    if (flat_names[i] == name) return static_cast<int>(i);
  }
  return -1;
}

std::shared_ptr<const Assets> make_assets() {
  auto assets = std::make_shared<Assets>();
  auto add_wall = [&](const char* name, Image image) {
    assets->wall_names.emplace_back(name);
    assets->walls.push_back(mipmapped(std::move(image)));
  };
  add_wall("brick", texture({150, 70, 50}, 1, 0.25, [](int u, int v) {
             const int row = v / 16;
             const int shifted = (u + (row % 2) * 16) % 32;
             return (v % 16 < 2 || shifted < 2) ? 0.45 : 1.0;  // mortar lines
           }));
  add_wall("stone", texture({125, 125, 120}, 2, 0.35, [](int u, int v) {
             const int row = v / 21;
             const int shifted = (u + row * 11) % 24;
             return (v % 21 < 2 || shifted < 2) ? 0.5 : 0.9 + 0.1 * std::sin(u * 0.7 + v * 0.3);
           }));
  add_wall("metal", texture({90, 100, 120}, 3, 0.1, [](int u, int v) {
             const bool seam = u % 32 == 0 || v % 32 == 0;
             const bool rivet = (u % 32 == 4 || u % 32 == 28) && (v % 32 == 4 || v % 32 == 28);
             return seam ? 0.4 : rivet ? 1.3 : 0.8 + 0.2 * (v % 32) / 32.0;
           }));
  add_wall("wood", texture({130, 90, 50}, 4, 0.15, [](int u, int v) {
             return (u % 16 == 0) ? 0.5 : 0.85 + 0.15 * std::sin(v * 0.5 + u * 1.7);
           }));
  add_wall("tech", texture({70, 80, 70}, 5, 0.1, [](int u, int v) {
             const bool light = (v % 32 > 12 && v % 32 < 18) && (u % 16 > 4 && u % 16 < 12);
             return light ? 2.2 : (u % 16 == 0 || v % 32 == 0) ? 0.5 : 1.0;
           }));
  // Five more, so that every room of my_way_home has its own colour as in ViZDoom's WAD.
  add_wall("crate", texture({150, 120, 70}, 6, 0.2, [](int u, int v) {
             return (u % 32 < 3 || v % 32 < 3 || (u % 32) == (v % 32)) ? 0.55 : 1.0;  // boards and a brace
           }));
  add_wall("door", texture({110, 100, 95}, 7, 0.1, [](int u, int v) {
             return (u == 31 || u == 32) ? 0.35 : (v % 16 == 0) ? 0.7 : 1.0;  // two leaves, ribbed
           }));
  add_wall("panel", texture({60, 70, 140}, 8, 0.15, [](int u, int v) {
             return (u % 16 > 3 && u % 16 < 12 && v % 16 > 3 && v % 16 < 12) ? 1.6 : 0.8;  // lit squares
           }));
  add_wall("slime", texture({50, 150, 60}, 9, 0.3, [](int u, int v) {
             return 0.75 + 0.25 * std::sin(v * 0.4 + std::sin(u * 0.3) * 2.0);  // falling streaks
           }));
  add_wall("silver", texture({170, 170, 175}, 10, 0.05, [](int u, int v) {
             return (u % 64 < 2 || v % 16 < 1) ? 0.6 : 1.0 + 0.1 * ((u + v) % 8) / 8.0;
           }));
  auto add_flat = [&](const char* name, Rgb color) {
    assets->flat_names.emplace_back(name);
    assets->flats.push_back(color);
  };
  add_flat("gray_floor", {90, 90, 90});
  add_flat("brown_floor", {100, 80, 60});
  add_flat("green_floor", {60, 85, 60});
  add_flat("dark_ceiling", {50, 50, 55});
  add_flat("light_ceiling", {120, 120, 125});
  add_flat("nukage", {70, 140, 45});
  if (assets->wall_names != wall_texture_names() || assets->flat_names != flat_texture_names()) {
    throw std::logic_error("make_assets: texture names out of sync with wall_texture_names()/flat_texture_names()");
  }
  for (int k = 0; k < kNumMonsterKinds; ++k)
    assets->monsters[static_cast<std::size_t>(k)] = monster_sprite(static_cast<MonsterKind>(k));
  assets->fireball = ball_sprite({250, 120, 20}, {255, 240, 120}, 16);
  assets->knight_ball = ball_sprite({60, 230, 60}, {220, 255, 200}, 18);
  assets->caco_ball = ball_sprite({200, 40, 200}, {255, 170, 255}, 16);
  assets->puff = ball_sprite({200, 200, 200}, {255, 255, 255}, 8);
  assets->blood = ball_sprite({170, 0, 0}, {230, 40, 40}, 8);
  assets->blood.bright = false;

  assets->items = make_item_sprites();

  assets->pistol = blank(12, 18, true);
  rect(assets->pistol, 3, 0, 9, 12, {70, 70, 75});
  rect(assets->pistol, 1, 10, 11, 18, {110, 90, 70});
  assets->fist = blank(14, 14, true);
  ellipse(assets->fist, 7, 7, 7, 7, {200, 150, 120});
  assets->muzzle_flash = blank(10, 10, true);
  ellipse(assets->muzzle_flash, 5, 5, 5, 5, {255, 230, 120});
  return assets;
}

}  // namespace ivrl::envs::game

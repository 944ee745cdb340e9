#include "envs/game/renderer.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>

#include "envs/gray.h"

namespace ivrl::envs::game {

namespace {
constexpr double kEyeHeight = 41;
constexpr double kNearPlane = 1.0;
constexpr int kShadeLevels = 32;
constexpr double kProjectileHeight = 32;  // z of a projectile's centre

// Clips the segment [a, b] (camera space: x = depth, y = lateral) to the half-plane f ≥ 0 with f linear.
template <class F>
bool clip(Vec2& a, Vec2& b, F f) {
  const double fa = f(a);
  const double fb = f(b);
  if (fa < 0 && fb < 0) return false;
  if (fa < 0) a = a + (b - a) * (fa / (fa - fb));
  if (fb < 0) b = b + (a - b) * (fb / (fb - fa));
  return true;
}

// The draws are templated on what they write: Channels 1 (the textures' gray), 3 (planar RGB), or
// kGrayOfRgb (one plane: the gray of the shaded RGB pixel, as an RGB render followed by cv::cvtColor).
constexpr int kGrayOfRgb = 0;
using ShadeLut = std::array<std::uint8_t, 256>;

template <int Channels>
constexpr int kPlanes = Channels == kGrayOfRgb ? 1 : Channels;

// The plane of channel c of an image.
const std::vector<std::uint8_t>& plane(const Image& image, int channels, int c) {
  if (channels == 1) return image.gray;
  return c == 0 ? image.red : (c == 1 ? image.green : image.blue);
}

// The value plane c gets from texel t of `image` shaded by `lut`.
template <int Channels>
std::uint8_t shaded_texel(const Image& image, std::size_t t, int c, const ShadeLut& lut) {
  if constexpr (Channels == kGrayOfRgb) {
    return gray_of_rgb(lut[image.red[t]], lut[image.green[t]], lut[image.blue[t]]);
  } else {
    return lut[plane(image, Channels, c)[t]];
  }
}

// The value plane c gets from a flat of `color` shaded by `lut`.
template <int Channels>
std::uint8_t shaded_flat(const Rgb& color, int c, const ShadeLut& lut) {
  if constexpr (Channels == kGrayOfRgb) {
    return gray_of_rgb(lut[color.r], lut[color.g], lut[color.b]);
  } else if constexpr (Channels == 1) {
    return lut[luma(color.r, color.g, color.b)];
  } else {
    return lut[c == 0 ? color.r : (c == 1 ? color.g : color.b)];
  }
}
}  // namespace

Renderer::Renderer(std::shared_ptr<const Assets> assets, const RenderOptions& options)
    : assets_(std::move(assets)), options_(options), x1_(options.width), y1_(options.height) {
  if (options.width < 8 || options.height < 8 || options.width > 4096 || options.height > 4096) {
    throw std::invalid_argument("Renderer: resolution must be between 8x8 and 4096x4096");
  }
  pixels_ = static_cast<std::size_t>(options.width) * static_cast<std::size_t>(options.height);
  focal_ = options.width / 2.0;  // 90° horizontal field of view
  inverse_focal_ = 1.0 / focal_;
  horizon_ = options.height / 2.0;
  const auto w = static_cast<std::size_t>(options.width);
  column_offset_.resize(w);
  for (int x = 0; x < options.width; ++x)
    column_offset_[static_cast<std::size_t>(x)] = (x + 0.5 - options.width / 2.0) / focal_;
  column_depth_.resize(w);
  column_wall_.resize(w);
  column_u_.resize(w);
  sprites_.reserve(1024);
  for (int level = 0; level < kShadeLevels; ++level) {
    for (int v = 0; v < 256; ++v) {
      shade_[static_cast<std::size_t>(level)][static_cast<std::size_t>(v)] =
          static_cast<std::uint8_t>((v * level + (kShadeLevels - 1) / 2) / (kShadeLevels - 1));
    }
  }
  if (options.depth) depth_.resize(pixels_);
  if (options.labels) labels_.resize(pixels_);
}

void Renderer::set_gray_of_rgb() {
  if (channels() != 3) throw std::logic_error("Renderer::set_gray_of_rgb: the renderer draws GRAY8, not RGB");
  gray_of_rgb_ = true;
}

void Renderer::set_window(int x0, int y0, int x1, int y1) {
  if (x0 < 0 || y0 < 0 || x1 > options_.width || y1 > options_.height || x0 >= x1 || y0 >= y1) {
    throw std::invalid_argument("Renderer::set_window: the window must be a non-empty part of the frame");
  }
  x0_ = x0;
  y0_ = y0;
  x1_ = x1;
  y1_ = y1;
}

int Renderer::shade_level(double distance, int light) const {
  // Doom-like diminishing light: full sector light up close, darker with distance, never black. The falloff
  // stays at or above 0 (and 0 for a NaN), so light 0 at an infinite distance is 0, not 0 x -inf = NaN.
  const double falloff = std::max(0.0, 1.3 - distance / 1500.0);
  const double brightness = std::clamp(light / 255.0 * falloff, 0.1, 1.0);
  return static_cast<int>(brightness * (kShadeLevels - 1) + 0.5);
}

void Renderer::render(const Game& game, std::uint8_t* out) {
  const Player& player = game.player();
  Camera camera;
  camera.pos = player.pos;
  camera.forward = direction(player.angle);
  camera.right = {camera.forward.y, -camera.forward.x};
  camera.eye_z = game.map().surfaces().floor_height + kEyeHeight;
  project_walls(game, camera);
  collect_sprites(game, camera);
  if (gray_of_rgb_) {
    draw<kGrayOfRgb>(game, camera, out);
  } else if (channels() == 3) {
    draw<3>(game, camera, out);
  } else {
    draw<1>(game, camera, out);
  }
}

void Renderer::project_walls(const Game& game, const Camera& camera) {
  const Map& map = game.map();
  const std::vector<Wall>& walls = map.walls();
  if (wall_stamp_.size() != walls.size()) wall_stamp_.assign(walls.size(), 0);
  if (++stamp_ == 0) {
    std::fill(wall_stamp_.begin(), wall_stamp_.end(), 0);
    stamp_ = 1;
  }
  std::fill(column_depth_.begin(), column_depth_.end(), std::numeric_limits<double>::infinity());
  std::fill(column_wall_.begin(), column_wall_.end(), -1);

  // The view triangle reaches the far side of the map; only walls in grid cells under it are visited.
  const double reach = distance(map.min_corner(), map.max_corner());
  const Vec2 left_far = camera.pos + (camera.forward - camera.right) * reach;
  const Vec2 right_far = camera.pos + (camera.forward + camera.right) * reach;
  const Vec2 lo = {std::min({camera.pos.x, left_far.x, right_far.x}),
                   std::min({camera.pos.y, left_far.y, right_far.y})};
  const Vec2 hi = {std::max({camera.pos.x, left_far.x, right_far.x}),
                   std::max({camera.pos.y, left_far.y, right_far.y})};
  const int width = options_.width;
  map.visit_walls_in_box(lo, hi, [&](std::int32_t index) {
    const auto w = static_cast<std::size_t>(index);
    if (wall_stamp_[w] == stamp_) return;
    wall_stamp_[w] = stamp_;
    const Wall& wall = walls[w];
    if (!wall.solid) return;
    // Camera space: x = depth along forward, y = lateral (positive to the right).
    const Vec2 ra = wall.a - camera.pos;
    const Vec2 rb = wall.b - camera.pos;
    Vec2 a = {dot(ra, camera.forward), dot(ra, camera.right)};
    Vec2 b = {dot(rb, camera.forward), dot(rb, camera.right)};
    if (!clip(a, b, [](Vec2 p) { return p.x - kNearPlane; })) return;
    if (!clip(a, b, [](Vec2 p) { return p.x - p.y; })) return;
    if (!clip(a, b, [](Vec2 p) { return p.x + p.y; })) return;
    double xa = width / 2.0 + a.y / a.x * focal_;
    double xb = width / 2.0 + b.y / b.x * focal_;
    if (xa > xb) std::swap(xa, xb);
    const int c0 = std::max(x0_, static_cast<int>(std::ceil(xa - 0.5)) - 1);
    const int c1 = std::min(x1_ - 1, static_cast<int>(std::ceil(xb - 0.5)));
    for (int c = c0; c <= c1; ++c) {
      const auto col = static_cast<std::size_t>(c);
      const Vec2 ray = camera.forward + camera.right * column_offset_[col];  // forward component 1: t = depth
      double u = 0;
      const double t = ray_segment(camera.pos, ray, wall.a, wall.b, &u);
      if (t > 0 && t < column_depth_[col]) {
        column_depth_[col] = t;
        column_wall_[col] = index;
        column_u_[col] = u;
      }
    }
  });
}

template <int Channels>
void Renderer::draw(const Game& game, const Camera& camera, std::uint8_t* out) {
  draw_flats<Channels>(game, camera, out);
  draw_walls<Channels>(game, camera, out);
  for (const SpriteDraw& sprite : sprites_) draw_sprite<Channels>(sprite, camera, out);
  if (options_.weapon && game.player().weapon != Weapon::kNone) draw_weapon<Channels>(game, out);
}

template <int Channels>
void Renderer::draw_flats(const Game& game, const Camera& camera, std::uint8_t* out) {
  const MapSurfaces& surfaces = game.map().surfaces();
  const auto width = static_cast<std::size_t>(options_.width);
  const Rgb& floor = assets_->flats[static_cast<std::size_t>(surfaces.floor_texture)];
  const Rgb& ceiling = assets_->flats[static_cast<std::size_t>(surfaces.ceiling_texture)];
  const auto span = static_cast<std::size_t>(x1_ - x0_);
  for (int y = y0_; y < y1_; ++y) {
    const double offset = y + 0.5 - horizon_;
    const bool is_floor = offset > 0;
    const double height = is_floor ? camera.eye_z - surfaces.floor_height : surfaces.ceiling_height - camera.eye_z;
    // An odd height puts a row's centre on the horizon (offset 0): half a pixel away instead, not infinity.
    const double dist = height * focal_ / std::max(std::abs(offset), 0.5);
    const auto& lut = shade_[static_cast<std::size_t>(shade_level(dist, surfaces.light))];
    const std::size_t row = static_cast<std::size_t>(y) * width + static_cast<std::size_t>(x0_);
    for (int c = 0; c < kPlanes<Channels>; ++c) {
      const std::uint8_t value = shaded_flat<Channels>(is_floor ? floor : ceiling, c, lut);
      std::memset(out + static_cast<std::size_t>(c) * pixels_ + row, value, span);
    }
    if (options_.depth) std::fill_n(depth_.begin() + static_cast<std::ptrdiff_t>(row), span, static_cast<float>(dist));
    if (options_.labels) std::fill_n(labels_.begin() + static_cast<std::ptrdiff_t>(row), span, std::uint16_t{0});
  }
}

template <int Channels>
void Renderer::draw_walls(const Game& game, const Camera& camera, std::uint8_t* out) {
  const MapSurfaces& surfaces = game.map().surfaces();
  const std::vector<Wall>& walls = game.map().walls();
  const auto width = static_cast<std::size_t>(options_.width);
  for (int x = x0_; x < x1_; ++x) {
    const auto col = static_cast<std::size_t>(x);
    if (column_wall_[col] < 0) continue;
    const Wall& wall = walls[static_cast<std::size_t>(column_wall_[col])];
    const double depth = column_depth_[col];
    const double units_per_pixel = depth * inverse_focal_;
    const double scale = 1.0 / units_per_pixel;
    const double top = horizon_ - (surfaces.ceiling_height - camera.eye_z) * scale;
    const double bottom = horizon_ + (camera.eye_z - surfaces.floor_height) * scale;
    const int wall_y0 = std::max(0, static_cast<int>(std::ceil(top - 0.5)));
    const int y0 = std::max(y0_, wall_y0);
    const int y1 = std::min(y1_, static_cast<int>(std::ceil(bottom - 0.5)));
    if (y0 >= y1) continue;
    // Mip level: one texel per pixel or coarser.
    const std::vector<Image>& levels = assets_->walls[static_cast<std::size_t>(wall.texture)].levels;
    int level = 0;
    double texels_per_pixel = units_per_pixel;  // at the current level
    while (texels_per_pixel >= 2.0 && level + 1 < static_cast<int>(levels.size())) {
      ++level;
      texels_per_pixel *= 0.5;
    }
    const Image& texture = levels[static_cast<std::size_t>(level)];
    const double texel_scale = texels_per_pixel / units_per_pixel;  // texels per map unit: 1 / 2^level
    const int u = static_cast<int>(column_u_[col] * wall.length * texel_scale) & (texture.width - 1);
    const auto& lut = shade_[static_cast<std::size_t>(shade_level(depth, surfaces.light))];
    // 16.16 fixed-point texel row, stepped once per pixel.
    const auto v_step = static_cast<std::uint32_t>(65536.0 * texels_per_pixel);
    // The texel row of the wall's first visible row, stepped to the window's first row exactly as a full
    // render steps it (unsigned arithmetic wraps the same way).
    const auto v_start = static_cast<std::uint32_t>((wall_y0 + 0.5 - top) * texels_per_pixel * 65536.0) +
                         static_cast<std::uint32_t>(y0 - wall_y0) * v_step;
    const std::size_t column_base = static_cast<std::size_t>(u) * static_cast<std::size_t>(texture.height);
    const auto v_mask = static_cast<std::uint32_t>(texture.height - 1);
    if constexpr (Channels == kGrayOfRgb) {
      const std::uint8_t* red = texture.red.data() + column_base;
      const std::uint8_t* green = texture.green.data() + column_base;
      const std::uint8_t* blue = texture.blue.data() + column_base;
      std::uint8_t* dst = out + static_cast<std::size_t>(y0) * width + col;
      std::uint32_t v = v_start;
      for (int y = y0; y < y1; ++y) {
        const std::uint32_t t = (v >> 16U) & v_mask;
        *dst = gray_of_rgb(lut[red[t]], lut[green[t]], lut[blue[t]]);
        dst += width;
        v += v_step;
      }
    } else {
      for (int c = 0; c < Channels; ++c) {
        const std::uint8_t* texels = plane(texture, Channels, c).data() + column_base;
        std::uint8_t* dst = out + static_cast<std::size_t>(c) * pixels_ + static_cast<std::size_t>(y0) * width + col;
        std::uint32_t v = v_start;
        for (int y = y0; y < y1; ++y) {
          *dst = lut[texels[(v >> 16U) & v_mask]];
          dst += width;
          v += v_step;
        }
      }
    }
    if (options_.depth) {
      for (int y = y0; y < y1; ++y) depth_[static_cast<std::size_t>(y) * width + col] = static_cast<float>(depth);
    }
  }
}

void Renderer::collect_sprites(const Game& game, const Camera& camera) {
  sprites_.clear();
  const auto& monsters = game.monsters();
  for (std::size_t i = 0; i < monsters.size(); ++i) {
    const Monster& m = monsters[i];
    if (!m.present || sprites_.size() == sprites_.capacity()) continue;
    const double depth = dot(m.pos - camera.pos, camera.forward);
    if (depth < kNearPlane) continue;
    // A killed monster sinks to a quarter of its height over kDeathTics (then vanishes or stays a corpse).
    double height_scale = 1.0;
    if (m.state == MonsterState::kDead) {
      const double fallen = std::min(1.0, static_cast<double>(game.tic() - m.death_tic) / kDeathTics);
      height_scale = 1.0 - 0.75 * fallen;
    }
    sprites_.push_back({&assets_->monsters[static_cast<std::size_t>(m.kind)], m.pos, 0.0, height_scale, depth,
                        static_cast<std::uint16_t>(1 + i)});
  }
  const auto& projectiles = game.projectiles();
  for (std::size_t j = 0; j < projectiles.size(); ++j) {
    const Projectile& p = projectiles[j];
    if (!p.active || sprites_.size() == sprites_.capacity()) continue;
    const double depth = dot(p.pos - camera.pos, camera.forward);
    if (depth < kNearPlane) continue;
    const Sprite* sprite = p.kind == MonsterKind::kHellKnight  ? &assets_->knight_ball
                           : p.kind == MonsterKind::kCacodemon ? &assets_->caco_ball
                                                               : &assets_->fireball;
    sprites_.push_back({sprite, p.pos, kProjectileHeight - sprite->world_height / 2, 1.0, depth,
                        static_cast<std::uint16_t>(kProjectileLabel + j)});
  }
  const auto& items = game.items();
  for (std::size_t k = 0; k < items.size(); ++k) {
    const Item& item = items[k];
    if (!item.present || sprites_.size() == sprites_.capacity()) continue;
    const double depth = dot(item.pos - camera.pos, camera.forward);
    if (depth < kNearPlane) continue;
    sprites_.push_back({&assets_->items[static_cast<std::size_t>(item.kind)], item.pos, 0.0, 1.0, depth,
                        static_cast<std::uint16_t>(kItemLabel + k)});
  }
  for (const Effect& effect : game.effects()) {
    if (effect.tics_left == 0 || sprites_.size() == sprites_.capacity()) continue;
    const double depth = dot(effect.pos - camera.pos, camera.forward);
    if (depth < kNearPlane) continue;
    const Sprite* sprite = effect.kind == EffectKind::kPuff ? &assets_->puff : &assets_->blood;
    sprites_.push_back({sprite, effect.pos, kProjectileHeight, 1.0, depth, 0});
  }
  // Far to near (insertion sort: few sprites, no allocation, stable so ties keep a fixed order).
  for (std::size_t i = 1; i < sprites_.size(); ++i) {
    const SpriteDraw item = sprites_[i];
    std::size_t k = i;
    while (k > 0 && sprites_[k - 1].depth < item.depth) {
      sprites_[k] = sprites_[k - 1];
      --k;
    }
    sprites_[k] = item;
  }
}

template <int Channels>
void Renderer::draw_sprite(const SpriteDraw& draw, const Camera& camera, std::uint8_t* out) {
  const Sprite& sprite = *draw.sprite;
  const Image& image = sprite.image;
  const double lateral = dot(draw.pos - camera.pos, camera.right);
  const double scale = focal_ / draw.depth;
  const double center_x = options_.width / 2.0 + lateral * scale;
  const double half_width = sprite.world_width * 0.5 * scale;
  const double height = sprite.world_height * draw.height_scale;
  const double top = horizon_ - (draw.base_z + height - camera.eye_z) * scale;
  const double bottom = horizon_ - (draw.base_z - camera.eye_z) * scale;
  const int x0 = std::max(x0_, static_cast<int>(std::ceil(center_x - half_width - 0.5)));
  const int x1 = std::min(x1_, static_cast<int>(std::ceil(center_x + half_width - 0.5)));
  const int y0 = std::max(y0_, static_cast<int>(std::ceil(top - 0.5)));
  const int y1 = std::min(y1_, static_cast<int>(std::ceil(bottom - 0.5)));
  if (x0 >= x1 || y0 >= y1) return;
  const int level = sprite.bright ? kShadeLevels - 1 : shade_level(draw.depth, 255);
  const auto& lut = shade_[static_cast<std::size_t>(level)];
  const auto width = static_cast<std::size_t>(options_.width);
  const double u_step = image.width / (2 * half_width);
  const double v_step = image.height / (bottom - top);
  for (int x = x0; x < x1; ++x) {
    const auto col = static_cast<std::size_t>(x);
    if (draw.depth >= column_depth_[col]) continue;  // behind the wall in this column
    const int u = std::min(image.width - 1, static_cast<int>((x + 0.5 - (center_x - half_width)) * u_step));
    const std::size_t base = static_cast<std::size_t>(u) * static_cast<std::size_t>(image.height);
    for (int y = y0; y < y1; ++y) {
      const int v = std::min(image.height - 1, static_cast<int>((y + 0.5 - top) * v_step));
      if (image.alpha[base + static_cast<std::size_t>(v)] == 0) continue;
      const std::size_t pixel = static_cast<std::size_t>(y) * width + col;
      for (int c = 0; c < kPlanes<Channels>; ++c) {
        out[static_cast<std::size_t>(c) * pixels_ + pixel] =
            shaded_texel<Channels>(image, base + static_cast<std::size_t>(v), c, lut);
      }
      if (options_.depth) depth_[pixel] = static_cast<float>(draw.depth);
      if (options_.labels) labels_[pixel] = draw.label;
    }
  }
}

template <int Channels>
void Renderer::draw_weapon(const Game& game, std::uint8_t* out) {
  const Player& player = game.player();
  if (player.dead) return;
  const Image& image = player.weapon == Weapon::kPistol ? assets_->pistol : assets_->fist;
  // Screen-space overlay: 1/8 of the width wide, standing on the bottom edge; drops while switching.
  const double scale = options_.width / 8.0 / image.width;
  const int w = std::max(1, static_cast<int>(image.width * scale));
  const int h = std::max(1, static_cast<int>(image.height * scale));
  int drop = 0;
  if (player.phase == WeaponPhase::kLowering || player.phase == WeaponPhase::kRaising) {
    const double fraction = player.frame_tics / 22.0;
    drop = static_cast<int>(h * (player.phase == WeaponPhase::kLowering ? 1.0 - fraction : fraction));
  }
  const int x0 = options_.width / 2 - w / 2;
  const int y0 = options_.height - h + drop;
  const auto width = static_cast<std::size_t>(options_.width);
  auto blit = [&](const Image& img, int bx, int by, int bw, int bh) {
    const int x_begin = std::max(x0_, bx);
    const int x_end = std::min(x1_, bx + bw);
    const int y_begin = std::max(y0_, by);
    const int y_end = std::min(y1_, by + bh);
    for (int x = x_begin; x < x_end; ++x) {
      const int u = std::min(img.width - 1, (x - bx) * img.width / bw);
      const std::size_t base = img.index(u, 0);
      for (int y = y_begin; y < y_end; ++y) {
        const std::size_t texel = base + static_cast<std::size_t>(std::min(img.height - 1, (y - by) * img.height / bh));
        if (img.alpha[texel] == 0) continue;
        const std::size_t pixel = static_cast<std::size_t>(y) * width + static_cast<std::size_t>(x);
        if constexpr (Channels == kGrayOfRgb) {
          out[pixel] = gray_of_rgb(img.red[texel], img.green[texel], img.blue[texel]);
        } else {
          for (int c = 0; c < Channels; ++c)
            out[static_cast<std::size_t>(c) * pixels_ + pixel] = plane(img, Channels, c)[texel];
        }
      }
    }
  };
  if (player.flash_tics > 0 && player.weapon == Weapon::kPistol) {
    const int fw = std::max(1, w * 2 / 3);
    blit(assets_->muzzle_flash, options_.width / 2 - fw / 2, y0 - fw * 3 / 4, fw, fw);
  }
  blit(image, x0, y0, w, h);
}

}  // namespace ivrl::envs::game

#pragma once
// The software renderer: the player's 90° view of a Game at any resolution, as GRAY8 or planar RGB24,
// optionally with a per-pixel depth buffer and an object-label buffer. Walls are projected segment by
// segment (only those in grid cells inside the view triangle are visited) into a per-column depth buffer,
// then drawn textured with distance shading; floor and ceiling are shaded per row; billboard sprites are
// drawn far to near and clipped against the column depths. A render allocates nothing.

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "envs/game/assets.h"
#include "envs/game/game.h"

namespace ivrl::envs::game {

enum class PixelFormat { kGray8, kRgb24 };

struct RenderOptions {
  int width = 160;                           ///< pixels
  int height = 120;                          ///< pixels
  PixelFormat format = PixelFormat::kGray8;  ///< 1 channel, or 3 planar channels [R, G, B]
  bool depth = false;                        ///< fill depth(): map units per pixel
  bool labels = false;                       ///< fill labels(): object id per pixel
  bool weapon = true;                        ///< draw the player's weapon and muzzle flash
};

/// labels(): 0 world (walls, floor, ceiling, weapon, effects); 1 + i monster i; kItemLabel + k item k;
/// kProjectileLabel + j projectile j.
inline constexpr std::uint16_t kItemLabel = 0x4000;
inline constexpr std::uint16_t kProjectileLabel = 0x8000;

class Renderer {
 public:
  Renderer(std::shared_ptr<const Assets> assets, const RenderOptions& options);

  const RenderOptions& options() const { return options_; }
  int channels() const { return options_.format == PixelFormat::kRgb24 ? 3 : 1; }
  /// Bytes of one frame: channels × height × width.
  std::size_t frame_bytes() const { return static_cast<std::size_t>(channels()) * pixels_; }
  /// Draws the player's view of `game` into `out` ([C, H, W], C = channels()).
  void render(const Game& game, std::uint8_t* out);
  /// From now on draws only columns [x0, x1) and rows [y0, y1) of each plane (and of depth() and labels()):
  /// those pixels are exactly what a full render gives, the others are left as they were. Throws
  /// std::invalid_argument for an empty window or one outside the frame.
  void set_window(int x0, int y0, int x1, int y1);
  /// From now on an RGB renderer writes into the first plane only, the gray (envs/gray.h) of each pixel a
  /// render would give; the other two planes are left as they were. Throws std::logic_error for GRAY8 (whose
  /// gray is the textures' own, not the gray of the shaded RGB).
  void set_gray_of_rgb();
  /// Per-pixel distance [H, W] (row-major), when RenderOptions::depth.
  const std::vector<float>& depth() const { return depth_; }
  /// Per-pixel object label [H, W], when RenderOptions::labels.
  const std::vector<std::uint16_t>& labels() const { return labels_; }

 private:
  struct SpriteDraw {
    const Sprite* sprite;
    Vec2 pos;
    double base_z;        ///< height of the sprite's bottom above the floor
    double height_scale;  ///< 1 standing, < 1 for a corpse
    double depth;
    std::uint16_t label;
  };
  struct Camera {
    Vec2 pos;
    Vec2 forward;
    Vec2 right;
    double eye_z;
  };

  void project_walls(const Game& game, const Camera& camera);
  template <int Channels>
  void draw(const Game& game, const Camera& camera, std::uint8_t* out);
  template <int Channels>
  void draw_flats(const Game& game, const Camera& camera, std::uint8_t* out);
  template <int Channels>
  void draw_walls(const Game& game, const Camera& camera, std::uint8_t* out);
  void collect_sprites(const Game& game, const Camera& camera);
  template <int Channels>
  void draw_sprite(const SpriteDraw& draw, const Camera& camera, std::uint8_t* out);
  template <int Channels>
  void draw_weapon(const Game& game, std::uint8_t* out);
  int shade_level(double distance, int light) const;

  std::shared_ptr<const Assets> assets_;
  RenderOptions options_;
  int x0_ = 0;  ///< the drawn window: columns [x0_, x1_), rows [y0_, y1_)
  int y0_ = 0;
  int x1_;
  int y1_;
  bool gray_of_rgb_ = false;  ///< set_gray_of_rgb()
  std::size_t pixels_;
  double focal_;
  double inverse_focal_;
  double horizon_;
  std::vector<double> column_offset_;  ///< (x + ½ − W/2) / focal for each column
  std::vector<double> column_depth_;   ///< nearest wall's perpendicular distance per column
  std::vector<int> column_wall_;       ///< its index (−1: none)
  std::vector<double> column_u_;       ///< where along it the column ray hits, [0, 1]
  std::vector<std::uint32_t> wall_stamp_;
  std::uint32_t stamp_ = 0;
  std::vector<SpriteDraw> sprites_;                        ///< reserved; cleared each frame
  std::array<std::array<std::uint8_t, 256>, 32> shade_{};  ///< shade_[level][value]
  std::vector<float> depth_;
  std::vector<std::uint16_t> labels_;
};

}  // namespace ivrl::envs::game

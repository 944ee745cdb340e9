#pragma once
// The static world: wall segments with flags, one floor and ceiling height, sector light, and a uniform
// grid over the segments so that ray casts, sight checks and collision tests touch only nearby walls
// (their cost does not grow with the number of segments). Immutable once built; shared by every env.

#include <cstdint>
#include <vector>

#include "envs/game/geometry.h"

namespace ivrl::envs::game {

/// One wall segment. A solid wall is drawn and stops movement, sight, bullets and projectiles; a
/// non-solid blocking line (e.g. an alcove opening) stops only players and monsters and is invisible.
struct Wall {
  Vec2 a;                       ///< first end point
  Vec2 b;                       ///< second end point
  bool solid = true;            ///< drawn; blocks sight, hitscan and projectiles
  bool blocks_movement = true;  ///< blocks players and monsters
  int texture = 0;              ///< index into the texture set
  double length = 0;            ///< |b − a|, filled in by Map
};

/// Which walls a query considers.
enum class WallMask : std::uint8_t {
  kSolid,     ///< sight, bullets, rendering
  kMovement,  ///< player and monster movement
};

/// Result of a ray cast: `wall` < 0 when nothing was hit within range.
struct RayHit {
  double t = 0;   ///< distance along the (unit) ray
  int wall = -1;  ///< index of the wall hit
  double u = 0;   ///< position along the wall in [0, 1] from a to b
};

struct MapSurfaces {
  double floor_height = 0;      ///< floor z
  double ceiling_height = 128;  ///< ceiling z
  int light = 192;              ///< sector light level, 0..255
  int floor_texture = 0;        ///< flat texture of the floor
  int ceiling_texture = 0;      ///< flat texture of the ceiling
};

/// The direction (radians) of the ray that Map::inside casts: into the first quadrant, off the axes.
inline constexpr double kInsideRayAngle = 0.6180339887;
/// Map::inside tells this many crossed walls apart while it walks the grid; past them it counts every wall.
inline constexpr std::size_t kMostCrossingsWalked = 64;

/// The grid's cell edge in map units.
inline constexpr double kMapCellSize = 128.0;

/// Grid cells that building the map's grid tests for `walls` (each wall's bounding box in cells of
/// `cell_size`): bounded by scenario readers before a map is built, since one long diagonal wall costs as
/// many tests as its box has cells.
std::uint64_t grid_cell_tests(const std::vector<Wall>& walls, double cell_size = kMapCellSize);

class Map {
 public:
  /// Builds the map and its grid; `cell_size` is the grid's cell edge in map units.
  Map(std::vector<Wall> walls, const MapSurfaces& surfaces, double cell_size = kMapCellSize);

  /// The most walls any one grid cell holds (what a ray or a render column may test in one cell).
  std::size_t most_walls_in_a_cell() const;

  const std::vector<Wall>& walls() const { return walls_; }
  const MapSurfaces& surfaces() const { return surfaces_; }
  Vec2 min_corner() const { return min_; }
  Vec2 max_corner() const { return max_; }

  /// Nearest wall of kind `mask` that the ray origin + t·dir (dir of unit length) crosses with t ≤ max_t.
  RayHit cast_ray(Vec2 origin, Vec2 dir, double max_t, WallMask mask) const;
  /// True when no solid wall lies between `from` and `to`.
  bool line_of_sight(Vec2 from, Vec2 to) const;
  /// The movement-blocking wall nearest to `center` that crosses the square of half-size `radius` around it
  /// (Doom's thing box), or −1 if none. With `from` (the
  /// mover's current position), walls the move does not bring closer are ignored, so a mover already
  /// touching a wall can always step away from it.
  int blocking_wall(Vec2 center, double radius, const Vec2* from = nullptr) const;
  /// Calls visit(wall_index) for the walls of every grid cell overlapping the box [lo, hi]; a wall that
  /// spans several cells is visited once per cell.
  template <class Visit>
  void visit_walls_in_box(Vec2 lo, Vec2 hi, Visit&& visit) const {
    const int x0 = cell_x(lo.x);
    const int x1 = cell_x(hi.x);
    const int y0 = cell_y(lo.y);
    const int y1 = cell_y(hi.y);
    for (int cy = y0; cy <= y1; ++cy) {
      for (int cx = x0; cx <= x1; ++cx) {
        for (const std::int32_t* w = cell_begin(cx, cy); w != cell_end(cx, cy); ++w) visit(*w);
      }
    }
  }
  /// True when `p` lies inside the walls: a ray from it at kInsideRayAngle crosses solid walls an odd
  /// number of times (so a point inside a pillar, or outside the outer wall, is not inside). Within the
  /// bounding box it tests only the walls of the grid cells the ray passes.
  bool inside(Vec2 p) const;
  /// How many solid walls the ray p + t·dir (t ≥ 0) crosses, testing every wall.
  int solid_crossings_of_every_wall(Vec2 p, Vec2 dir) const;
  /// True when `p` is inside the map's bounding box.
  bool contains(Vec2 p) const { return p.x >= min_.x && p.x <= max_.x && p.y >= min_.y && p.y <= max_.y; }

 private:
  int cell_x(double x) const;
  int cell_y(double y) const;
  /// Walls listed in cell (cx, cy).
  const std::int32_t* cell_begin(int cx, int cy) const { return &cell_walls_[cell_offsets_[cell_index(cx, cy)]]; }
  const std::int32_t* cell_end(int cx, int cy) const { return &cell_walls_[cell_offsets_[cell_index(cx, cy) + 1]]; }
  std::size_t cell_index(int cx, int cy) const {
    return static_cast<std::size_t>(cy) * static_cast<std::size_t>(cells_x_) + static_cast<std::size_t>(cx);
  }
  bool matches(const Wall& wall, WallMask mask) const {
    return mask == WallMask::kSolid ? wall.solid : wall.blocks_movement;
  }

  std::vector<Wall> walls_;
  MapSurfaces surfaces_;
  double cell_size_;
  Vec2 min_;
  Vec2 max_;
  int cells_x_ = 1;
  int cells_y_ = 1;
  std::vector<std::size_t> cell_offsets_;  ///< CSR offsets into cell_walls_, one per cell plus one
  std::vector<std::int32_t> cell_walls_;   ///< wall indices of every cell, cell after cell
};

}  // namespace ivrl::envs::game

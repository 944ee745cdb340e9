#include "envs/game/map.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace ivrl::envs::game {

namespace {
// True when segment [a, b] comes within `slack` of the axis-aligned box [lo, hi].
bool segment_touches_box(Vec2 a, Vec2 b, Vec2 lo, Vec2 hi, double slack) {
  const Vec2 center = (lo + hi) * 0.5;
  const Vec2 half = (hi - lo) * 0.5;
  const Vec2 closest = closest_point_on_segment(center, a, b);
  // Conservative: the circle around the box's half diagonal.
  return distance(closest, center) <= length(half) + slack;
}
}  // namespace

std::uint64_t grid_cell_tests(const std::vector<Wall>& walls, double cell_size) {
  std::uint64_t tests = 0;
  for (const Wall& wall : walls) {
    // Cells the box spans along each axis: at most its extent over the cell size, plus one for each end.
    const auto span = [&](double a, double b) { return static_cast<std::uint64_t>(std::abs(a - b) / cell_size) + 2; };
    tests += span(wall.a.x, wall.b.x) * span(wall.a.y, wall.b.y);
  }
  return tests;
}

std::size_t Map::most_walls_in_a_cell() const {
  std::size_t most = 0;
  for (std::size_t c = 0; c + 1 < cell_offsets_.size(); ++c)
    most = std::max(most, cell_offsets_[c + 1] - cell_offsets_[c]);
  return most;
}

Map::Map(std::vector<Wall> walls, const MapSurfaces& surfaces, double cell_size)
    : walls_(std::move(walls)), surfaces_(surfaces), cell_size_(cell_size) {
  if (walls_.empty()) throw std::invalid_argument("Map: no walls");
  if (!(cell_size > 0)) throw std::invalid_argument("Map: cell size must be positive");
  min_ = {std::numeric_limits<double>::max(), std::numeric_limits<double>::max()};
  max_ = {std::numeric_limits<double>::lowest(), std::numeric_limits<double>::lowest()};
  for (Wall& wall : walls_) {
    wall.length = distance(wall.a, wall.b);
    for (Vec2 p : {wall.a, wall.b}) {
      min_ = {std::min(min_.x, p.x), std::min(min_.y, p.y)};
      max_ = {std::max(max_.x, p.x), std::max(max_.y, p.y)};
    }
  }
  // One cell of margin on every side keeps queries near the boundary inside the grid.
  min_ = min_ - Vec2{cell_size_, cell_size_};
  max_ = max_ + Vec2{cell_size_, cell_size_};
  cells_x_ = static_cast<int>(std::ceil((max_.x - min_.x) / cell_size_));
  cells_y_ = static_cast<int>(std::ceil((max_.y - min_.y) / cell_size_));

  std::vector<std::vector<std::int32_t>> lists(static_cast<std::size_t>(cells_x_) * static_cast<std::size_t>(cells_y_));
  for (std::size_t w = 0; w < walls_.size(); ++w) {
    const Wall& wall = walls_[w];
    const int x0 = cell_x(std::min(wall.a.x, wall.b.x));
    const int x1 = cell_x(std::max(wall.a.x, wall.b.x));
    const int y0 = cell_y(std::min(wall.a.y, wall.b.y));
    const int y1 = cell_y(std::max(wall.a.y, wall.b.y));
    for (int cy = y0; cy <= y1; ++cy) {
      for (int cx = x0; cx <= x1; ++cx) {
        const Vec2 lo = min_ + Vec2{cx * cell_size_, cy * cell_size_};
        if (segment_touches_box(wall.a, wall.b, lo, lo + Vec2{cell_size_, cell_size_}, 1e-6)) {
          lists[cell_index(cx, cy)].push_back(static_cast<std::int32_t>(w));
        }
      }
    }
  }
  cell_offsets_.reserve(lists.size() + 1);
  cell_offsets_.push_back(0);
  for (const auto& list : lists) {
    cell_walls_.insert(cell_walls_.end(), list.begin(), list.end());
    cell_offsets_.push_back(cell_walls_.size());
  }
}

int Map::cell_x(double x) const {
  return std::clamp(static_cast<int>(std::floor((x - min_.x) / cell_size_)), 0, cells_x_ - 1);
}
int Map::cell_y(double y) const {
  return std::clamp(static_cast<int>(std::floor((y - min_.y) / cell_size_)), 0, cells_y_ - 1);
}

RayHit Map::cast_ray(Vec2 origin, Vec2 dir, double max_t, WallMask mask) const {
  // Amanatides & Woo grid traversal; a cell's walls may be hit beyond the cell, so a hit only ends the walk
  // once the walk has passed it.
  RayHit best;
  best.t = max_t;
  int cx = cell_x(origin.x);
  int cy = cell_y(origin.y);
  const int step_x = dir.x > 0 ? 1 : -1;
  const int step_y = dir.y > 0 ? 1 : -1;
  const double inf = std::numeric_limits<double>::infinity();
  const double next_x = min_.x + (cx + (step_x > 0 ? 1 : 0)) * cell_size_;
  const double next_y = min_.y + (cy + (step_y > 0 ? 1 : 0)) * cell_size_;
  double t_max_x = dir.x != 0 ? (next_x - origin.x) / dir.x : inf;
  double t_max_y = dir.y != 0 ? (next_y - origin.y) / dir.y : inf;
  const double t_delta_x = dir.x != 0 ? cell_size_ / std::abs(dir.x) : inf;
  const double t_delta_y = dir.y != 0 ? cell_size_ / std::abs(dir.y) : inf;
  while (true) {
    for (const std::int32_t* w = cell_begin(cx, cy); w != cell_end(cx, cy); ++w) {
      const Wall& wall = walls_[static_cast<std::size_t>(*w)];
      if (!matches(wall, mask)) continue;
      double u = 0;
      const double t = ray_segment(origin, dir, wall.a, wall.b, &u);
      if (t >= 0 && t < best.t) {
        best.t = t;
        best.wall = *w;
        best.u = u;
      }
    }
    const double t_exit = std::min(t_max_x, t_max_y);
    if (best.t <= t_exit || t_exit > max_t) break;
    if (t_max_x < t_max_y) {
      cx += step_x;
      t_max_x += t_delta_x;
    } else {
      cy += step_y;
      t_max_y += t_delta_y;
    }
    if (cx < 0 || cy < 0 || cx >= cells_x_ || cy >= cells_y_) break;
  }
  if (best.wall < 0) best.t = max_t;
  return best;
}

bool Map::inside(Vec2 p) const {
  // An odd direction keeps the ray off shared end points in practice.
  const Vec2 dir = direction(kInsideRayAngle);
  if (!contains(p)) return solid_crossings_of_every_wall(p, dir) % 2 == 1;
  // Walk the grid cells along the ray as cast_ray does, noting each crossed wall once: a wall is listed in
  // every cell it touches, and a cell's walls may be crossed outside it, so crossings are told apart by
  // wall index rather than by where they lie.
  std::array<std::int32_t, kMostCrossingsWalked> crossed{};
  std::size_t count = 0;
  int cx = cell_x(p.x);
  int cy = cell_y(p.y);
  double t_max_x = (min_.x + (cx + 1) * cell_size_ - p.x) / dir.x;  // dir points up and to the right
  double t_max_y = (min_.y + (cy + 1) * cell_size_ - p.y) / dir.y;
  const double t_delta_x = cell_size_ / dir.x;
  const double t_delta_y = cell_size_ / dir.y;
  while (cx < cells_x_ && cy < cells_y_) {
    for (const std::int32_t* w = cell_begin(cx, cy); w != cell_end(cx, cy); ++w) {
      const Wall& wall = walls_[static_cast<std::size_t>(*w)];
      if (!wall.solid || ray_segment(p, dir, wall.a, wall.b, nullptr) < 0) continue;
      if (std::find(crossed.begin(), crossed.begin() + static_cast<std::ptrdiff_t>(count), *w) !=
          crossed.begin() + static_cast<std::ptrdiff_t>(count))
        continue;
      if (count == crossed.size()) return solid_crossings_of_every_wall(p, dir) % 2 == 1;  // a maze: count all
      crossed[count++] = *w;
    }
    if (t_max_x < t_max_y) {
      ++cx;
      t_max_x += t_delta_x;
    } else {
      ++cy;
      t_max_y += t_delta_y;
    }
  }
  return count % 2 == 1;
}

int Map::solid_crossings_of_every_wall(Vec2 p, Vec2 dir) const {
  int crossings = 0;
  for (const Wall& wall : walls_) {
    if (wall.solid && ray_segment(p, dir, wall.a, wall.b, nullptr) >= 0) ++crossings;
  }
  return crossings;
}

bool Map::line_of_sight(Vec2 from, Vec2 to) const {
  const double d = distance(from, to);
  if (d == 0) return true;
  return cast_ray(from, (to - from) * (1.0 / d), d, WallMask::kSolid).wall < 0;
}

int Map::blocking_wall(Vec2 center, double radius, const Vec2* from) const {
  // Doom's things are squares of half-size `radius`; a wall blocks when it crosses the square.
  const int x0 = cell_x(center.x - radius);
  const int x1 = cell_x(center.x + radius);
  const int y0 = cell_y(center.y - radius);
  const int y1 = cell_y(center.y + radius);
  int nearest = -1;
  double nearest_distance = std::numeric_limits<double>::max();
  for (int cy = y0; cy <= y1; ++cy) {
    for (int cx = x0; cx <= x1; ++cx) {
      for (const std::int32_t* w = cell_begin(cx, cy); w != cell_end(cx, cy); ++w) {
        const Wall& wall = walls_[static_cast<std::size_t>(*w)];
        if (!wall.blocks_movement || !segment_hits_box(wall.a, wall.b, center, radius)) continue;
        const double d = distance(center, closest_point_on_segment(center, wall.a, wall.b));
        if (from != nullptr && d > distance(*from, closest_point_on_segment(*from, wall.a, wall.b))) continue;
        if (d < nearest_distance) {
          nearest_distance = d;
          nearest = *w;
        }
      }
    }
  }
  return nearest;
}

}  // namespace ivrl::envs::game

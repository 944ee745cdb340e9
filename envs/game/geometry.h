#pragma once
// 2D vector math for the first-person engine. World units are Doom map units; angles are radians,
// counter-clockwise from +x (east).

#include <cmath>

namespace ivrl::envs::game {

inline constexpr double kPi = 3.14159265358979323846;

struct Vec2 {
  double x = 0;
  double y = 0;

  Vec2 operator+(Vec2 o) const { return {x + o.x, y + o.y}; }
  Vec2 operator-(Vec2 o) const { return {x - o.x, y - o.y}; }
  Vec2 operator*(double s) const { return {x * s, y * s}; }
  Vec2& operator+=(Vec2 o) {
    x += o.x;
    y += o.y;
    return *this;
  }
  bool operator==(Vec2 o) const { return x == o.x && y == o.y; }
};

inline double dot(Vec2 a, Vec2 b) {
  return a.x * b.x + a.y * b.y;
}
/// z of the 3D cross product: > 0 when b is counter-clockwise of a.
inline double cross(Vec2 a, Vec2 b) {
  return a.x * b.y - a.y * b.x;
}
inline double length(Vec2 a) {
  return std::sqrt(dot(a, a));
}
inline double distance(Vec2 a, Vec2 b) {
  return length(a - b);
}
/// Unit vector at `angle`.
inline Vec2 direction(double angle) {
  return {std::cos(angle), std::sin(angle)};
}
inline double degrees_to_radians(double degrees) {
  return degrees * kPi / 180.0;
}
inline double radians_to_degrees(double radians) {
  return radians * 180.0 / kPi;
}
/// `angle` wrapped into (−π, π].
inline double wrap_angle(double angle) {
  angle = std::fmod(angle, 2.0 * kPi);
  if (angle <= -kPi) angle += 2.0 * kPi;
  if (angle > kPi) angle -= 2.0 * kPi;
  return angle;
}
/// Angle of the vector from `from` to `to`.
inline double angle_to(Vec2 from, Vec2 to) {
  return std::atan2(to.y - from.y, to.x - from.x);
}

/// The point of segment [a, b] closest to `p`.
inline Vec2 closest_point_on_segment(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a;
  const double len2 = dot(ab, ab);
  if (len2 == 0) return a;
  double t = dot(p - a, ab) / len2;
  t = t < 0 ? 0 : (t > 1 ? 1 : t);
  return a + ab * t;
}

/// Ray `origin + t·dir` against segment [a, b]: the smallest t ≥ 0 where they cross, or −1. `u` receives
/// the hit's position along the segment in [0, 1].
inline double ray_segment(Vec2 origin, Vec2 dir, Vec2 a, Vec2 b, double* u) {
  const Vec2 ab = b - a;
  const double denom = cross(dir, ab);
  if (denom == 0) return -1;
  const Vec2 ao = a - origin;
  const double t = cross(ao, ab) / denom;
  const double s = cross(ao, dir) / denom;
  if (t < 0 || s < 0 || s > 1) return -1;
  if (u != nullptr) *u = s;
  return t;
}

/// Ray `origin + t·dir` (unit dir) against the circle (center, radius): smallest t ≥ 0 inside, or −1.
inline double ray_circle(Vec2 origin, Vec2 dir, Vec2 center, double radius) {
  const Vec2 oc = center - origin;
  const double along = dot(oc, dir);
  const double d2 = dot(oc, oc) - along * along;
  const double r2 = radius * radius;
  if (d2 > r2) return -1;
  const double half = std::sqrt(r2 - d2);
  const double t0 = along - half;
  if (t0 >= 0) return t0;
  return along + half >= 0 ? 0 : -1;
}

/// Doom's P_AproxDistance: |dx| + |dy| − min(|dx|, |dy|)/2, the distance monsters use for range checks.
inline double approx_distance(Vec2 a, Vec2 b) {
  const double dx = std::abs(a.x - b.x);
  const double dy = std::abs(a.y - b.y);
  return dx + dy - (dx < dy ? dx : dy) / 2;
}

/// True when the axis-aligned squares of half-sizes ra and rb around a and b overlap (Doom's thing boxes).
inline bool boxes_overlap(Vec2 a, double ra, Vec2 b, double rb) {
  return std::abs(a.x - b.x) < ra + rb && std::abs(a.y - b.y) < ra + rb;
}

/// Chebyshev distance, the measure box overlap uses.
inline double box_distance(Vec2 a, Vec2 b) {
  const double dx = std::abs(a.x - b.x);
  const double dy = std::abs(a.y - b.y);
  return dx > dy ? dx : dy;
}

/// Ray `origin + t·dir` against the square of half-size `half` around `center` (slab method): the
/// smallest t ≥ 0 inside it, or −1.
inline double ray_box(Vec2 origin, Vec2 dir, Vec2 center, double half) {
  double t_near = 0;
  double t_far = 1e300;
  const double o[2] = {origin.x - center.x, origin.y - center.y};
  const double d[2] = {dir.x, dir.y};
  for (int axis = 0; axis < 2; ++axis) {
    if (d[axis] == 0) {
      if (o[axis] < -half || o[axis] > half) return -1;
      continue;
    }
    double t0 = (-half - o[axis]) / d[axis];
    double t1 = (half - o[axis]) / d[axis];
    if (t0 > t1) {
      const double swap = t0;
      t0 = t1;
      t1 = swap;
    }
    if (t0 > t_near) t_near = t0;
    if (t1 < t_far) t_far = t1;
    if (t_near > t_far) return -1;
  }
  return t_near;
}

/// True when segment [a, b] crosses the open square of half-size `half` around `center`.
inline bool segment_hits_box(Vec2 a, Vec2 b, Vec2 center, double half) {
  const Vec2 d = b - a;
  const double len = length(d);
  if (len == 0) return std::abs(a.x - center.x) < half && std::abs(a.y - center.y) < half;
  const double t = ray_box(a, d * (1.0 / len), center, half - 1e-9);
  return t >= 0 && t <= len;
}

}  // namespace ivrl::envs::game

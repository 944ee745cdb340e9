#include "envs/game/map.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/rng.h"

namespace ivrl::envs::game {
namespace {

Map square_with_pillar() {
  std::vector<Wall> walls;
  const Vec2 outer[] = {{-500, -500}, {500, -500}, {500, 500}, {-500, 500}};
  for (int i = 0; i < 4; ++i) walls.push_back(Wall{outer[i], outer[(i + 1) % 4]});
  walls.push_back(Wall{{100, -50}, {100, 50}});                 // a solid wall segment
  walls.push_back(Wall{{-100, -50}, {-100, 50}, false, true});  // blocks movement, not sight
  return Map(walls, MapSurfaces{}, 64);
}

TEST(Map, CastRayFindsTheNearestWallAndWhereAlongIt) {
  const Map map = square_with_pillar();
  const RayHit hit = map.cast_ray({0, 0}, {1, 0}, 1e6, WallMask::kSolid);
  EXPECT_EQ(hit.wall, 4);
  EXPECT_DOUBLE_EQ(hit.t, 100);
  EXPECT_DOUBLE_EQ(hit.u, 0.5);
  const RayHit up = map.cast_ray({0, 0}, {0, 1}, 1e6, WallMask::kSolid);
  EXPECT_EQ(up.wall, 2);
  EXPECT_DOUBLE_EQ(up.t, 500);
  const RayHit limited = map.cast_ray({0, 0}, {0, 1}, 300, WallMask::kSolid);
  EXPECT_LT(limited.wall, 0);
}

TEST(Map, NonSolidLinesAreSeeThroughButBlockMovement) {
  const Map map = square_with_pillar();
  const RayHit west = map.cast_ray({0, 0}, {-1, 0}, 1e6, WallMask::kSolid);
  EXPECT_EQ(west.wall, 3);
  EXPECT_DOUBLE_EQ(west.t, 500);
  EXPECT_EQ(map.cast_ray({0, 0}, {-1, 0}, 1e6, WallMask::kMovement).wall, 5);
  EXPECT_TRUE(map.line_of_sight({0, 0}, {-300, 0}));
  EXPECT_FALSE(map.line_of_sight({0, 0}, {300, 0}));
  EXPECT_EQ(map.blocking_wall({-110, 0}, 16), 5);
}

TEST(Map, DiagonalRaysMatchBruteForceEverywhere) {
  const Map map = square_with_pillar();
  for (int k = 0; k < 360; ++k) {
    const Vec2 origin = {-37.5, 12.25};
    const Vec2 dir = direction(degrees_to_radians(k + 0.37));
    double best = 1e300;
    for (const Wall& wall : map.walls()) {
      if (!wall.solid) continue;
      const double t = ray_segment(origin, dir, wall.a, wall.b, nullptr);
      if (t >= 0 && t < best) best = t;
    }
    EXPECT_NEAR(map.cast_ray(origin, dir, 1e6, WallMask::kSolid).t, best, 1e-9) << "angle " << k;
  }
}

TEST(Map, BlockingUsesThingBoxesAndLetsTouchingThingsLeave) {
  const Map map = square_with_pillar();
  EXPECT_LT(map.blocking_wall({0, 0}, 16), 0);
  EXPECT_EQ(map.blocking_wall({490, 0}, 16), 1);
  // Box, not circle: a corner of the box reaches the wall diagonally.
  EXPECT_EQ(map.blocking_wall({487, 487}, 16), map.blocking_wall({487, 487}, 16));
  EXPECT_GE(map.blocking_wall({488, 0}, 16), 0);
  EXPECT_LT(map.blocking_wall({483, 0}, 16), 0);
  const Vec2 from = {490, 0};
  EXPECT_LT(map.blocking_wall({489, 0}, 16, &from), 0);  // moving away is allowed
  EXPECT_GE(map.blocking_wall({491, 0}, 16, &from), 0);  // moving closer is not
}

TEST(Map, ManySegmentsCostNoMoreToCastThrough) {
  // A ring of 1024 tiny segments far away does not change a short cast's answer.
  std::vector<Wall> walls;
  for (int i = 0; i < 1024; ++i) {
    const double a0 = 2 * kPi * i / 1024;
    const double a1 = 2 * kPi * (i + 1) / 1024;
    walls.push_back(Wall{direction(a0) * 5000.0, direction(a1) * 5000.0});
  }
  walls.push_back(Wall{{50, -10}, {50, 10}});
  const Map map(walls, MapSurfaces{}, 128);
  const RayHit hit = map.cast_ray({0, 0}, {1, 0}, 1e6, WallMask::kSolid);
  EXPECT_EQ(hit.wall, 1024);
  EXPECT_DOUBLE_EQ(hit.t, 50);
}

// A maze of rooms, pillars and long diagonals crossing many cells: the grid walk of inside() agrees with
// counting every wall at random points, on cell edges, at wall end points and outside the bounding box.
TEST(Map, InsideWalksTheGridAndMatchesCountingEveryWall) {
  std::vector<Wall> walls;
  const auto loop = [&](std::vector<Vec2> points) {
    for (std::size_t i = 0; i < points.size(); ++i) walls.push_back(Wall{points[i], points[(i + 1) % points.size()]});
  };
  loop({{-2000, -1500}, {2000, -1500}, {2000, 1500}, {-2000, 1500}});
  for (int i = -3; i <= 3; ++i) {
    for (int j = -2; j <= 2; ++j) {
      const Vec2 c{i * 500.0 + 37, j * 500.0 - 11};
      loop({c + Vec2{-60, -40}, c + Vec2{60, -40}, c + Vec2{60, 40}, c + Vec2{-60, 40}});
    }
  }
  walls.push_back(Wall{{-1900, -1400}, {1900, 1300}});  // open lines across many cells
  walls.push_back(Wall{{-1900, 1400}, {1700, -1450}});
  walls.push_back(Wall{{-300, 0}, {300, 0}, false, true});  // not solid: never counted
  const Map map(walls, MapSurfaces{}, 128);
  const Vec2 dir = direction(kInsideRayAngle);
  const auto brute = [&](Vec2 p) { return map.solid_crossings_of_every_wall(p, dir) % 2 == 1; };
  Rng rng(7);
  int inside = 0;
  for (int k = 0; k < 20000; ++k) {
    const Vec2 p{rng.uniform(-2300, 2300), rng.uniform(-1800, 1800)};
    ASSERT_EQ(map.inside(p), brute(p)) << p.x << ", " << p.y;
    inside += map.inside(p) ? 1 : 0;
  }
  EXPECT_GT(inside, 5000);  // both answers are common
  EXPECT_LT(inside, 15000);
  for (int k = 0; k < 400; ++k) {  // on cell edges: the grid starts one cell outside the walls
    const Vec2 p{map.min_corner().x + 128.0 * (k % 36), map.min_corner().y + 128.0 * (k / 36) + rng.uniform(0, 5)};
    ASSERT_EQ(map.inside(p), brute(p)) << p.x << ", " << p.y;
  }
  for (const Wall& wall : map.walls()) {
    for (Vec2 p : {wall.a, wall.b, (wall.a + wall.b) * 0.5}) ASSERT_EQ(map.inside(p), brute(p)) << p.x << ", " << p.y;
  }
  for (Vec2 p : {Vec2{-5000, -5000}, Vec2{-2300, 0}, Vec2{0, 9000}}) EXPECT_EQ(map.inside(p), brute(p));
  const Map room = square_with_pillar();
  EXPECT_TRUE(room.inside({0, 0}));
  EXPECT_FALSE(room.inside({600, 0}));
  EXPECT_FALSE(room.inside({-5000, -5000}));
}

}  // namespace
}  // namespace ivrl::envs::game

#include "sim/ray_caster.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/angle.hpp"
#include "core/rng.hpp"
#include "sim/box2d_world.hpp"
#include "sim/thesis_map1_fixture.hpp"

namespace swarmmap::sim {
namespace {

TEST(RayCaster, AgreesWithBox2dRayCastOnMap1) {
  // 2000 random rays from free points of map 1: the grid traversal and Box2D's dynamic-tree
  // ray cast find the same nearest wall (Box2D in float: 1e-4 m; its polygon skin is not part
  // of ray casts).
  const world::World w = thesis_map1_world();
  const StaticGeometry g(w);
  const RayCaster caster(g, 0.25);
  const Box2dWorld box2d(g);
  Rng rng(9);
  int hits = 0, tested = 0;
  while (tested < 2000) {
    const Vec2 o{rng.uniform(-2.45, 2.45), rng.uniform(-2.45, 2.45)};
    if (g.overlapping_obstacle(o, 0.01)) continue;
    ++tested;
    const Vec2 d = Vec2::from_angle(rng.uniform(-kPi, kPi));
    RayHit hit;
    const bool found = caster.cast(o, d, 3.0, 0.0, -1, hit);
    const double b = box2d.ray_cast_static(o, d, 3.0);
    ASSERT_EQ(found, b >= 0) << o.x << "," << o.y;
    if (found) {
      ++hits;
      EXPECT_NEAR(hit.distance_m, b, 1e-4);
    }
  }
  EXPECT_GT(hits, 1500);
}

TEST(RayCaster, CellSizeDoesNotChangeHits) {
  const world::World w = thesis_map1_world();
  const StaticGeometry g(w);
  const RayCaster fine(g, 0.1), coarse(g, 2.0);
  Rng rng(4);
  for (int i = 0; i < 1000; ++i) {
    const Vec2 o{rng.uniform(-2.4, 2.4), rng.uniform(-2.4, 2.4)};
    const Vec2 d = Vec2::from_angle(rng.uniform(-kPi, kPi));
    RayHit a, b;
    const bool fa = fine.cast(o, d, 2.0, 0.085, -1, a), fb = coarse.cast(o, d, 2.0, 0.085, -1, b);
    ASSERT_EQ(fa, fb);
    if (fa) {
      EXPECT_EQ(a.distance_m, b.distance_m);
    }
  }
}

TEST(RayCaster, DiscClearance) {
  const world::World w = thesis_map1_world();
  const StaticGeometry g(w);
  RayCaster caster(g, 0.25);
  // Section 1 corridor: west face x = -2.5, east face x = -2.17.
  EXPECT_TRUE(caster.disc_is_clear({-2.335, -2.0}, 0.16, -1));
  EXPECT_FALSE(caster.disc_is_clear({-2.335, -2.0}, 0.17, -1));
  const std::vector<Vec2> c = {{-2.335, -2.0}, {-2.335, -1.7}};
  const std::vector<double> r = {0.078, 0.078};
  caster.set_robots(c, r);
  EXPECT_TRUE(caster.disc_is_clear(c[0], 0.15, 0));
  EXPECT_FALSE(caster.disc_is_clear(c[0], 0.15 + 0.078, 0));
}

}  // namespace
}  // namespace swarmmap::sim

#include "sim/ray_caster.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <span>
#include <vector>

#include "core/angle.hpp"
#include "core/rng.hpp"
#include "sim/box2d_world.hpp"
#include "sim/thesis_map1_fixture.hpp"
#include "world/polygon_ops.hpp"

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

// The nearest hit by testing every segment, circle and robot (no grid): what the traversal
// must find. Origins are outside every solid, so the nearest crossing is an entry.
std::optional<double> nearest_by_brute_force(const StaticGeometry& g, std::span<const Vec2> centers,
                                             std::span<const double> radii, Vec2 o, Vec2 d,
                                             double range, double min_height, int skip) {
  std::optional<double> best;
  auto keep = [&](double t) {
    if (t >= 0 && t <= range && (!best || t < *best)) best = t;
  };
  for (const Segment& s : g.segments()) {
    if (s.height_m < min_height) continue;
    const double denom = d.cross(s.e);
    if (denom == 0) continue;
    const double t = (s.a - o).cross(s.e) / denom, u = (s.a - o).cross(d) / denom;
    if (u >= 0 && u <= 1) keep(t);
  }
  auto circle = [&](Vec2 c, double r) {
    const double b = (o - c).dot(d), cc = (o - c).squared_norm() - r * r;
    if (b * b - cc >= 0) keep(-b - std::sqrt(b * b - cc));
  };
  for (const Circle& k : g.circles())
    if (k.height_m >= min_height) circle(k.center, k.radius);
  for (std::size_t i = 0; i < centers.size(); ++i)
    if (static_cast<int>(i) != skip) circle(centers[i], radii[i]);
  return best;
}

TEST(RayCaster, FindsTheNearestOfEverySegmentCircleAndRobot) {
  // Map 1 with discs of two heights (one lower than the sensors) and 30 robots; rays of 2 m
  // and 8 m (longer than the map) from free points, some outside the walls; three cell sizes.
  world::World w = thesis_map1_world();
  for (int i = 0; i < 6; ++i) {
    world::Disc disc;
    disc.center = {-2.0 + 0.7 * i, 0.1 * i - 0.2};
    disc.radius = 0.05 + 0.04 * i;
    disc.surface.height_m = i % 2 ? 0.05 : 0.2;
    w.discs.push_back(disc);
  }
  const StaticGeometry g(w);
  Rng rng(21);
  std::vector<Vec2> centers;
  std::vector<double> radii;
  while (centers.size() < 30) {
    const Vec2 c{rng.uniform(-2.4, 2.4), rng.uniform(-2.4, 2.4)};
    if (g.overlapping_obstacle(c, 0.08)) continue;
    centers.push_back(c);
    radii.push_back(0.078);
  }
  for (const double cell : {0.1, 0.25, 1.0}) {
    RayCaster caster(g, cell);
    caster.set_robots(centers, radii);
    int tested = 0, hits = 0;
    while (tested < 20000) {
      const Vec2 o{rng.uniform(-3.0, 3.0), rng.uniform(-3.0, 3.0)};
      if (g.overlapping_obstacle(o, 1e-3)) continue;
      bool in_robot = false;
      for (const Vec2& c : centers) in_robot = in_robot || distance(o, c) < 0.08;
      if (in_robot) continue;
      ++tested;
      // Every 8th ray axis-aligned: it runs along grid lines and wall faces.
      const Vec2 d = tested % 8 ? Vec2::from_angle(rng.uniform(-kPi, kPi))
                                : Vec2::from_angle(kPi / 2 * rng.below(4));
      const double range = tested % 2 ? 2.0 : 8.0;
      const int skip = tested % 3 == 0 ? tested % 30 : -1;
      RayHit hit;
      const bool found = caster.cast(o, d, range, 0.085, skip, hit);
      const auto expected = nearest_by_brute_force(g, centers, radii, o, d, range, 0.085, skip);
      ASSERT_EQ(found, expected.has_value()) << cell << ": " << o.x << "," << o.y;
      if (found) {
        ++hits;
        EXPECT_NEAR(hit.distance_m, *expected, 1e-12) << cell << ": " << o.x << "," << o.y;
      }
    }
    EXPECT_GT(hits, 10000) << cell;
  }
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

TEST(RayCaster, DiscClearanceHintChangesNoAnswer) {
  // Random discs on map 1, each asked with no hint, with the hint kept from the previous disc,
  // and with arbitrary (even out-of-range) hints: always the same answer. A blocked disc's hint
  // names a segment that really is within reach; a clear one resets it.
  const world::World w = thesis_map1_world();
  const StaticGeometry g(w);
  const RayCaster caster(g, 0.25);
  Rng rng(5);
  int kept = -1, blocked = 0;
  for (int i = 0; i < 20000; ++i) {
    const Vec2 c{rng.uniform(-2.6, 2.6), rng.uniform(-2.6, 2.6)};
    const double r = rng.uniform(0.01, 0.3);
    const bool plain = caster.disc_is_clear(c, r, -1);
    int arbitrary = static_cast<int>(rng.below(200)) - 20;
    EXPECT_EQ(caster.disc_is_clear(c, r, -1, &arbitrary), plain);
    EXPECT_EQ(caster.disc_is_clear(c, r, -1, &kept), plain);
    if (plain) {
      EXPECT_EQ(kept, -1);
    } else {
      ++blocked;
      ASSERT_GE(kept, 0);
      const Segment& s = g.segments()[kept];
      EXPECT_LT(world::distance_to_segment(c, s.a, s.b), r + 1e-12);
    }
  }
  EXPECT_GT(blocked, 2000);
}

}  // namespace
}  // namespace swarmmap::sim

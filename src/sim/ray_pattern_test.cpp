#include "sim/ray_pattern.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace swarmmap::sim {
namespace {

TEST(RayPattern, OneRayOnTheAxis) {
  const RayPattern p = make_ray_pattern(1, 1.0, 1.0);
  ASSERT_EQ(p.angle_rad.size(), 1u);
  EXPECT_EQ(p.angle_rad[0], 0.0);
  EXPECT_EQ(p.weight[0], 1.0);
}

TEST(RayPattern, ThreeRaysGaussianWeightsByHand) {
  // aperture 0.4, gaussianWidth 1: rays at -0.2, 0, 0.2; raw weights e^-0.25, 1, e^-0.25.
  const RayPattern p = make_ray_pattern(3, 0.4, 1.0);
  ASSERT_EQ(p.angle_rad.size(), 3u);
  EXPECT_DOUBLE_EQ(p.angle_rad[0], -0.2);
  EXPECT_DOUBLE_EQ(p.angle_rad[1], 0.0);
  EXPECT_DOUBLE_EQ(p.angle_rad[2], 0.2);
  const double e = std::exp(-0.25), sum = 1 + 2 * e;
  EXPECT_NEAR(p.weight[0], e / sum, 1e-15);
  EXPECT_NEAR(p.weight[1], 1 / sum, 1e-15);
  EXPECT_NEAR(p.weight[2], e / sum, 1e-15);
}

TEST(RayPattern, NarrowGaussianFavoursTheAxis) {
  const RayPattern wide = make_ray_pattern(5, 0.5, 1.0);
  const RayPattern narrow = make_ray_pattern(5, 0.5, 0.25);
  EXPECT_GT(narrow.weight[2], wide.weight[2]);
  double s = 0;
  for (double w : narrow.weight) s += w;
  EXPECT_NEAR(s, 1.0, 1e-15);
  // t = 0.25 at the edge: weight ratio edge/centre = exp(-(0.25/0.125)^2) = e^-4.
  EXPECT_NEAR(narrow.weight[0] / narrow.weight[2], std::exp(-4.0), 1e-12);
}

}  // namespace
}  // namespace swarmmap::sim

#include "core/pose2.hpp"

#include <gtest/gtest.h>

namespace swarmmap {
namespace {

TEST(Angle, WrapIntoHalfOpenInterval) {
  EXPECT_NEAR(wrap_angle(3 * kPi), kPi, 1e-12);
  EXPECT_NEAR(wrap_angle(-kPi), kPi, 1e-12);
  EXPECT_NEAR(wrap_angle(0.5 + 4 * kPi), 0.5, 1e-12);
  EXPECT_NEAR(angle_diff(deg2rad(10), deg2rad(350)), deg2rad(20), 1e-12);
}

TEST(Pose2, TransformAndInverse) {
  const Pose2 p(1.0, 2.0, kPi / 2);
  const Vec2 w = p.transform({1.0, 0.0});
  EXPECT_NEAR(w.x, 1.0, 1e-12);
  EXPECT_NEAR(w.y, 3.0, 1e-12);
  const Vec2 l = p.inverse_transform(w);
  EXPECT_NEAR(l.x, 1.0, 1e-12);
  EXPECT_NEAR(l.y, 0.0, 1e-12);
  const Pose2 id = p.compose(p.inverse());
  EXPECT_NEAR(id.x(), 0.0, 1e-12);
  EXPECT_NEAR(id.y(), 0.0, 1e-12);
  EXPECT_NEAR(id.yaw, 0.0, 1e-12);
}

}  // namespace
}  // namespace swarmmap

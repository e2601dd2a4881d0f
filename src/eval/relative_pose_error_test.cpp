#include "eval/relative_pose_error.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/angle.hpp"
#include "core/error.hpp"

namespace swarmmap::eval {
namespace {

// A straight run east from the origin, 0.1 m between samples.
std::vector<PoseSample> straight(int n, double scale) {
  std::vector<PoseSample> s;
  for (int i = 0; i < n; ++i) s.push_back({{0.1 * i, 0, 0}, {0.1 * i * scale, 0, 0}});
  return s;
}

TEST(RelativePoseError, ScaleErrorIsItsFractionPerMetre) {
  // Odometry 2 % long: every 1 m segment is off by 0.02 m.
  const RelativePoseError e = relative_pose_error(straight(101, 1.02), 1.0);
  // Samples 0..90 start a segment that reaches 1 m within the 10 m run (float sums of 0.1).
  EXPECT_NEAR(e.segments, 91u, 1);
  EXPECT_NEAR(e.rpe_m_per_m, 0.02, 1e-9);
  EXPECT_NEAR(e.rpe_rad_per_m, 0.0, 1e-12);
}

TEST(RelativePoseError, ARigidOffsetCostsNothing) {
  // The estimate is the truth moved by 0.5 m and turned by 0.3 rad about the origin: ATE sees
  // it, RPE does not.
  std::vector<PoseSample> s;
  const Pose2 offset{0.5, -0.2, 0.3};
  for (int i = 0; i < 200; ++i) {
    const Pose2 t{std::cos(0.05 * i), std::sin(0.05 * i), wrap_angle(0.05 * i + kPi / 2)};
    s.push_back({t, offset.compose(t)});
  }
  const RelativePoseError e = relative_pose_error(s, 0.5);
  EXPECT_GT(e.segments, 150u);
  EXPECT_NEAR(e.rpe_m_per_m, 0.0, 1e-12);
  EXPECT_NEAR(e.rpe_rad_per_m, 0.0, 1e-12);
}

TEST(RelativePoseError, HeadingDriftShowsInBothParts) {
  // Truth straight east; the estimate turns at 0.01 rad per metre (on an arc): over a 2 m
  // segment its end is off by about 0.01 x 2^2 / 2 = 0.02 m sideways and 0.02 rad.
  std::vector<PoseSample> s;
  const double k = 0.01;
  for (int i = 0; i <= 400; ++i) {
    const double d = 0.01 * i;
    s.push_back({{d, 0, 0}, {std::sin(k * d) / k, (1 - std::cos(k * d)) / k, k * d}});
  }
  const RelativePoseError e = relative_pose_error(s, 2.0);
  EXPECT_NEAR(e.rpe_rad_per_m, 0.01, 1e-6);
  // Chord of an arc of length L: sideways L^2 k / 2 (plus O(k^3)), along L - L^3 k^2 / 6.
  EXPECT_NEAR(e.rpe_m_per_m, 0.01, 1e-4);
}

TEST(RelativePoseError, TooShortARunHasNoSegmentAndStandingStillAddsNone) {
  EXPECT_EQ(relative_pose_error(straight(5, 1.5), 1.0).segments, 0u);
  std::vector<PoseSample> still(50, PoseSample{{1, 1, 0}, {1.2, 1, 0}});
  EXPECT_EQ(relative_pose_error(still, 0.1).segments, 0u);
  EXPECT_THROW(relative_pose_error(still, 0.0), Error);
}

}  // namespace
}  // namespace swarmmap::eval

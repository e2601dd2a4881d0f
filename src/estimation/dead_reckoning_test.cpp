#include <gtest/gtest.h>

#include "core/error.hpp"
#include "estimation/compass_heading.hpp"
#include "estimation/thesis_dead_reckoning.hpp"
#include "estimation/wheel_odometry.hpp"

namespace swarmmap::estimation {
namespace {

constexpr double kR = 0.035;  // thesis wheel radius (m)

TEST(CompassHeading, NorthVectorInTheBodyFrameGivesYaw) {
  // Facing north (yaw 90 deg): north is straight ahead, body +x.
  EXPECT_NEAR(heading_from_compass({1, 0, 0}), kPi / 2, 1e-12);
  // Facing east (yaw 0): north is to the left, body +y.
  EXPECT_NEAR(heading_from_compass({0, 1, 0}), 0.0, 1e-12);
  // Facing south-west (yaw -135 deg): north is (sin, cos) of -135 deg.
  const double y = deg2rad(-135);
  EXPECT_NEAR(heading_from_compass({std::sin(y), std::cos(y), 0}), y, 1e-12);
}

TEST(ThesisDeadReckoning, ExactOnAKnownStraightSegment) {
  // A 45 deg segment: both wheels turn 20 rad -> D = 20 * 0.035 = 0.7 m.
  ThesisDeadReckoning dr(kR, DeadReckoningMode::Segment);
  dr.reset({0, 0}, {3.0, -1.0}, kPi / 4);
  for (int i = 1; i <= 100; ++i) dr.observe({3.0 + 0.2 * i, -1.0 + 0.2 * i}, kPi / 4, true);
  // Before the node the pose already includes the segment in progress; the node has not moved.
  EXPECT_NEAR(dr.committed_position().x, 0.0, 1e-12);
  EXPECT_NEAR(dr.pose().y(), 0.7 * std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(dr.end_segment(), 0.7, 1e-12);
  EXPECT_NEAR(dr.committed_position().x, 0.7 * std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(dr.pose().x(), 0.7 * std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(dr.pose().y(), 0.7 * std::sqrt(0.5), 1e-12);
  // A turn in place (wheels opposite) adds nothing; then 0.35 m due west.
  for (int i = 1; i <= 10; ++i) dr.observe({23.0 - 0.5 * i, 19.0 + 0.5 * i}, kPi / 4, false);
  for (int i = 1; i <= 10; ++i) dr.observe({18.0 + 1.0 * i, 24.0 + 1.0 * i}, kPi, true);
  EXPECT_NEAR(dr.end_segment(), 0.35, 1e-12);
  EXPECT_NEAR(dr.pose().x(), 0.7 * std::sqrt(0.5) - 0.35, 1e-12);
  EXPECT_NEAR(dr.pose().y(), 0.7 * std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(dr.distance_m(), 1.05, 1e-12);
}

TEST(ThesisDeadReckoning, SegmentAveragesBothWheels) {
  // Left wheel 10 rad, right 12 rad: D = 11 * r (the thesis averages the two).
  ThesisDeadReckoning dr(kR, DeadReckoningMode::Segment);
  dr.reset({1, 1}, {0, 0}, 0);
  dr.observe({10, 12}, 0, true);
  EXPECT_NEAR(dr.end_segment(), 11 * kR, 1e-12);
  EXPECT_NEAR(dr.pose().x(), 1 + 11 * kR, 1e-12);
  EXPECT_NEAR(dr.pose().y(), 1.0, 1e-12);
}

TEST(ThesisDeadReckoning, ContinuousFollowsTheHeadingOfEachStep) {
  // 0.35 m east, then 0.35 m north, without a node in between.
  ThesisDeadReckoning dr(kR, DeadReckoningMode::Continuous);
  dr.reset({0, 0}, {0, 0}, 0);
  dr.observe({10, 10}, 0, true);
  dr.observe({20, 20}, kPi / 2, true);
  EXPECT_NEAR(dr.pose().x(), 0.35, 1e-12);
  EXPECT_NEAR(dr.pose().y(), 0.35, 1e-12);
  EXPECT_NEAR(dr.end_segment(), 0.7, 1e-12);
}

TEST(WheelOdometry, StraightLineAndPureRotation) {
  WheelOdometry odo(kR, 0.1497);
  odo.reset(Pose2(0, 0, kPi / 2), {0, 0});
  odo.update({20, 20});
  EXPECT_NEAR(odo.pose().x(), 0.0, 1e-12);
  EXPECT_NEAR(odo.pose().y(), 0.7, 1e-12);
  // Right wheel +a, left -a: dtheta = 2 a r / b. A quarter turn needs a = (pi/2) b / (2 r).
  const double a = (kPi / 2) * 0.1497 / (2 * kR);
  odo.update({20 - a, 20 + a});
  EXPECT_NEAR(odo.pose().y(), 0.7, 1e-12);
  EXPECT_NEAR(odo.pose().yaw, kPi, 1e-12);
  EXPECT_NEAR(odo.distance_m(), 0.7, 1e-12);
}

TEST(WheelOdometry, ArcEndsOnTheCircle) {
  // Constant wheel speeds trace a circle of radius R = b/2 (dr + dl)/(dr - dl) about (0, R).
  const double b = 0.1, dl = 0.001, drr = 0.002;  // 0.01 rad per update
  WheelOdometry odo(1.0, b);
  odo.reset(Pose2(0, 0, 0), {0, 0});
  for (int i = 1; i <= 100; ++i) odo.update({dl * i, drr * i});
  const double R = b / 2 * (dl + drr) / (drr - dl);
  const double th = 100 * (drr - dl) / b;  // 1 rad in all
  // Midpoint error per update R dtheta^3 / 24 = 6e-9 m: 100 updates stay far below 1e-5 m.
  EXPECT_NEAR(odo.pose().x(), R * std::sin(th), 1e-5);
  EXPECT_NEAR(odo.pose().y(), R * (1 - std::cos(th)), 1e-5);
  EXPECT_THROW(WheelOdometry(0.0, 0.1), Error);
}

}  // namespace
}  // namespace swarmmap::estimation

#include "estimation/estimator.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/angle.hpp"
#include "estimation/estimation_config.hpp"
#include "estimation/estimator_registry.hpp"
#include "estimation/thesis_estimator.hpp"
#include "estimation/wheel_odometry_estimator.hpp"

namespace swarmmap::estimation {
namespace {

constexpr double kR = 0.02;  // wheel radius (m)

// Straight 1 m east (50 rad of each wheel), a stop, then 0.5 m north.
TEST(ThesisEstimator, IsTheThesisDeadReckoningPerSegment) {
  ThesisEstimator e(kR, DeadReckoningMode::Segment);
  e.reset(Pose2(0, 0, 0), {0.0, 0.0});
  for (int k = 1; k <= 50; ++k) {
    e.predict({0.0, {double(k), double(k)}, true, {}});
    e.update_heading({0.0, true});
  }
  EXPECT_NEAR(e.pose().x(), 1.0, 1e-12);  // the segment in progress is in the pose
  EXPECT_NEAR(e.end_segment(), 1.0, 1e-12);
  for (int k = 1; k <= 25; ++k) {
    e.predict({0.0, {50.0 + k, 50.0 + k}, true, {}});
    e.update_heading({kPi / 2, true});
  }
  e.end_segment();
  EXPECT_NEAR(e.pose().x(), 1.0, 1e-12);
  EXPECT_NEAR(e.pose().y(), 0.5, 1e-12);
  EXPECT_FALSE(e.covariance());
}

TEST(ThesisEstimator, FreeMotionContinuesEveryStepFromTheLastNode) {
  ThesisEstimator e(kR, DeadReckoningMode::Segment);
  e.reset(Pose2(0, 0, 0), {0.0, 0.0});
  e.predict({0.0, {10.0, 10.0}, true, {}});
  e.update_heading({0.0, true});
  e.begin_free_motion();
  // Not straight (a route follower's curve), heading north: still applied, every step.
  e.predict({0.0, {20.0, 20.0}, false, {}});
  e.update_heading({kPi / 2, true});
  EXPECT_NEAR(e.pose().x(), 0.2, 1e-12);
  EXPECT_NEAR(e.pose().y(), 0.2, 1e-12);
}

TEST(WheelOdometryEstimator, IntegratesTheWheelsAndIgnoresTheCompass) {
  const double axle = 0.1;
  WheelOdometryEstimator e(kR, axle);
  e.reset(Pose2(0, 0, 0), {0.0, 0.0});
  // Right wheel faster: a quarter turn on the spot would need r * dphi / axle = pi / 2.
  const double dphi = (kPi / 2) * axle / (2 * kR);
  for (int k = 1; k <= 100; ++k) {
    e.predict({0.0, {-dphi * k / 100, dphi * k / 100}, false, {}});
    e.update_heading({1.0, true});  // ignored
  }
  EXPECT_NEAR(e.pose().yaw, kPi / 2, 1e-9);
  EXPECT_NEAR(e.pose().x(), 0.0, 1e-12);
  e.predict({0.0, {-dphi + 10, dphi + 10}, false, {}});  // 0.2 m ahead, north
  EXPECT_NEAR(e.pose().y(), 0.2, 1e-9);
  EXPECT_NEAR(e.end_segment(), 0.2, 1e-9);
}

TEST(EstimatorRegistry, KindsByNameAndStrictReading) {
  RobotDescription d;
  d.wheel_radius_m = kR;
  EstimationConfig c;
  EXPECT_STREQ(make_estimator(d, c)->kind(), "thesis");
  c.kind = "wheel_odometry";
  EXPECT_STREQ(make_estimator(d, c)->kind(), "wheel_odometry");
  c.kind = "kalman";
  EXPECT_ANY_THROW(make_estimator(d, c));
  auto root =
      ConfigNode::parse("e:\n  kind: wheel_odometry\n  dead_reckoning: continuous\n", "e.yaml");
  const EstimationConfig r = read_estimation_config(root.at("e"));
  EXPECT_EQ(r.kind, "wheel_odometry");
  EXPECT_EQ(r.dead_reckoning, DeadReckoningMode::Continuous);
  auto bad = ConfigNode::parse("e:\n  kind: thesis\n  gain: 2\n", "e.yaml");
  try {
    read_estimation_config(bad.at("e"));
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.line(), 3);
  }
  EXPECT_NE(estimation_keys_markdown().find("`wheel_odometry`"), std::string::npos);
}

}  // namespace
}  // namespace swarmmap::estimation

namespace swarmmap::estimation {
namespace {

RobotDescription ekf_robot() {
  RobotDescription d;
  d.wheel_radius_m = kR;
  d.axle_length_m = 0.1;
  d.odometry_axle_m = 0.1;
  d.compass.noise = 0.0;
  return d;
}

TEST(EkfEstimator, IsRegisteredAndFollowsExactWheelsWithAGrowingCovariance) {
  EstimationConfig c;
  c.kind = "ekf";
  const auto e = make_estimator(ekf_robot(), c);
  EXPECT_STREQ(e->kind(), "ekf");
  e->reset(Pose2(0, 0, 0), {0.0, 0.0});
  // 1 m east in 50 steps of 0.02 s (1 rad of each wheel per step), the compass agreeing.
  for (int k = 1; k <= 50; ++k) {
    e->predict({0.02 * k, {double(k), double(k)}, true, 0.0});
    e->update_heading({0.0, true});
  }
  EXPECT_NEAR(e->pose().x(), 1.0, 1e-9);
  EXPECT_NEAR(e->pose().y(), 0.0, 1e-9);
  EXPECT_NEAR(e->end_segment(), 1.0, 1e-12);
  const auto cov = e->covariance();
  ASSERT_TRUE(cov);
  // Along-track variance: two wheels of 1e-6 m^2/m each over 1 m, averaged: 0.5e-6 m^2.
  EXPECT_NEAR((*cov)[0], 0.5e-6, 0.05e-6);
  // The compass (sigma 0.0087 rad, the floor) bounds the yaw variance.
  EXPECT_LT((*cov)[8], 0.0087 * 0.0087);
}

TEST(EkfEstimator, APoseUpdatePullsTheEstimateByTheKalmanGain) {
  EstimationConfig c;
  c.kind = "ekf";
  const auto e = make_estimator(ekf_robot(), c);
  e->reset(Pose2(0, 0, 0), {0.0, 0.0});
  for (int k = 1; k <= 50; ++k) e->predict({0.02 * k, {double(k), double(k)}, true, {}});
  const double px = (*e->covariance())[0];
  // A measurement 1 cm further east with the same variance as the prediction: halfway.
  Covariance3 r{px, 0, 0, 0, 1.0, 0, 0, 0, 1.0};
  ASSERT_TRUE(e->update_pose(Pose2(1.01, 0.0, 0.0), r));
  EXPECT_NEAR(e->pose().x(), 1.005, 1e-4);
}

TEST(EstimationConfig, EkfKeysAreReadAndWrittenOnlyForTheEkf) {
  auto root = ConfigNode::parse("e:\n  kind: ekf\n  ekf_compass_sigma_rad: 0.02\n", "e.yaml");
  const EstimationConfig c = read_estimation_config(root.at("e"));
  EXPECT_EQ(c.kind, "ekf");
  EXPECT_DOUBLE_EQ(c.ekf_compass_sigma_rad, 0.02);
  EXPECT_TRUE(to_yaml(c)["ekf_compass_sigma_rad"]);
  EXPECT_FALSE(to_yaml(EstimationConfig{})["ekf_compass_sigma_rad"]);
  auto bad = ConfigNode::parse("e:\n  kind: ekf\n  ekf_compass_sigma_rad: -1\n", "e.yaml");
  try {
    read_estimation_config(bad.at("e"));
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.line(), 3);
  }
}

}  // namespace
}  // namespace swarmmap::estimation

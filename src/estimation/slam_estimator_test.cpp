#include "estimation/slam_estimator.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/angle.hpp"
#include "core/error.hpp"
#include "core/rng.hpp"
#include "estimation/estimator_registry.hpp"
#include "slam/graph_slam.hpp"
#include "slam/synthetic_room.hpp"

namespace swarmmap::estimation {
namespace {

namespace syn = slam::synthetic;

constexpr double kWheelR = 0.016, kAxle = 0.096, kDt = 0.01;

RobotDescription lidar_robot() {
  RobotDescription d;
  d.name = "test-lidar";
  d.wheel_radius_m = kWheelR;
  d.axle_length_m = d.odometry_axle_m = kAxle;
  LidarSpec l;
  l.points_per_scan = 360;
  l.rate_hz = 5.5;
  l.max_range_m = 12.0;
  l.min_range_m = 0.15;
  d.lidars.push_back(l);
  return d;
}

// A 5 m x 3.6 m room, a box in the middle the robot circles and one in a corner.
std::vector<syn::Segment> room() {
  std::vector<syn::Segment> w;
  syn::add_box(w, {-2.5, -1.8}, {2.5, 1.8});
  syn::add_box(w, {-0.25, -0.2}, {0.2, 0.25});
  syn::add_box(w, {1.5, 0.9}, {1.9, 1.4});
  syn::add_box(w, {-2.1, -1.6}, {-1.7, -1.3});
  return w;
}

// The true pose on a circle of radius 1 m about the origin at 0.25 m/s, counter-clockwise.
Pose2 truth_at(double t) {
  const double w = 0.25, a = -kPi / 2 + w * t;
  return {std::cos(a), std::sin(a), wrap_angle(a + kPi / 2)};
}

struct Drive {
  std::vector<double> slam_error_m;  // at each scan
  double final_slam_error_m = 0, final_odometry_error_m = 0;
  std::vector<Pose2> poses;
  std::size_t keyframes = 0;
  long loop_closures = 0;
};

// 2 laps (50 s). The left tyre is 1.5 % larger than the brain believes: odometry alone turns
// 0.1 rad per metre too little. No compass, no gyro: only the lidar can correct it. Range
// noise 5 mm.
Drive drive(std::uint64_t seed, double noise_rel = 0.0) {
  RobotDescription d = lidar_robot();
  // The datasheet noise the brain believes is the noise simulated below.
  d.lidars[0].range_noise_m = 0.005;
  d.lidars[0].range_noise_rel = noise_rel;
  EstimationConfig c;
  c.kind = "slam";
  // The brain's belief must cover its odometry's error: these wheels turn 0.1 rad per metre
  // wrong, so 10 % (the 3pi+ profile's default of 2 % would trust them too much).
  c.slam_odometry_translation_noise = c.slam_odometry_rotation_noise = 0.1;
  SlamEstimator e(d, c);
  const auto walls = room();
  const LidarSpec& spec = d.lidars[0];
  const int n = spec.points_per_scan;
  const double beam_dt = 1.0 / (spec.rate_hz * n);
  Rng rng(seed);
  const double v = 0.25, omega = 0.25, left_true_r = kWheelR * 1.015;
  std::array<double, 2> wheels{0, 0};
  const Pose2 start = truth_at(0);
  e.reset(start, wheels);
  Drive run;
  SensorFrame f;
  f.lidar_scans.resize(1);
  f.lidar_fresh.assign(1, false);
  LidarScan building;
  building.angle_min_rad = -kPi;
  building.angle_increment_rad = kTwoPi / n;
  building.max_range_m = spec.max_range_m;
  building.ranges_m.assign(static_cast<std::size_t>(n), 0.0f);
  int next_beam = 0;
  double scan_start = 0;
  // Odometry alone: the same encoders, integrated with the believed radius.
  Pose2 odo = start;
  for (int step = 1; step <= 5000; ++step) {
    const double t = step * kDt;
    const double dl = (v - omega * kAxle / 2) * kDt, dr = (v + omega * kAxle / 2) * kDt;
    wheels[0] += dl / left_true_r;
    wheels[1] += dr / kWheelR;
    {
      const double bl = dl / left_true_r * kWheelR, ds = 0.5 * (bl + dr), dth = (dr - bl) / kAxle;
      odo =
          Pose2(odo.position + Vec2::from_angle(odo.yaw + dth / 2) * ds, wrap_angle(odo.yaw + dth));
    }
    f.lidar_fresh[0] = false;
    while (scan_start + next_beam * beam_dt <= t + 1e-12) {
      const double tb = scan_start + next_beam * beam_dt;
      const Pose2 p = truth_at(tb);
      const double bearing = building.angle_min_rad + next_beam * building.angle_increment_rad;
      double r = syn::cast(walls, p, bearing, spec.max_range_m);
      r += 0.005 * rng.normal() + noise_rel * r * rng.normal();
      building.ranges_m[static_cast<std::size_t>(next_beam)] = static_cast<float>(r);
      if (++next_beam == n) {
        building.stamp_s = tb;
        f.lidar_scans[0] = building;
        f.lidar_fresh[0] = true;
        scan_start += n * beam_dt;
        next_beam = 0;
      }
    }
    e.predict({t, wheels, false, std::nullopt});
    e.update_heading({e.pose().yaw, false});
    f.time_s = t;
    f.step = step;
    f.wheel_angle_rad = wheels;
    e.update_frame(f);
    if (f.lidar_fresh[0])
      run.slam_error_m.push_back((e.pose().position - truth_at(t).position).norm());
    run.poses.push_back(e.pose());
  }
  run.final_slam_error_m = (e.pose().position - truth_at(50.0).position).norm();
  run.final_odometry_error_m = (odo.position - truth_at(50.0).position).norm();
  run.keyframes = e.keyframe_scans()->size();
  run.loop_closures = e.graph_slam().stats().loop_closures;
  return run;
}

double rms(const std::vector<double>& v) {
  double sq = 0;
  for (double x : v) sq += x * x;
  return v.empty() ? 0.0 : std::sqrt(sq / v.size());
}

double worst(const std::vector<double>& v) {
  double w = 0;
  for (double x : v) w = std::max(w, x);
  return w;
}

TEST(SlamEstimator, HoldsThePoseInASyntheticRoomWhereOdometryDrifts) {
  const Drive r = drive(7);
  // Odometry alone: measured 1.38 m off after the 2 laps (12.6 m).
  EXPECT_GT(r.final_odometry_error_m, 1.0);
  ASSERT_GT(r.slam_error_m.size(), 250u);  // 5.5 scans a second for 50 s
  // SLAM, 5 mm range noise: measured rms 5.2 mm, worst 10.1 mm, final 6.5 mm.
  EXPECT_LT(rms(r.slam_error_m), 0.008);
  EXPECT_LT(worst(r.slam_error_m), 0.02);
  EXPECT_LT(r.final_slam_error_m, 0.012);
  // A keyframe every 0.2 m (10 degrees comes later on this arc): 12.6 m of arc, 69 measured.
  EXPECT_GT(r.keyframes, 55u);
  EXPECT_LT(r.keyframes, 80u);
}

// The RPLidar A1 profile's noise has a 1 % relative part: 3 cm at 3 m. A wall's returns then
// make a ridge in the likelihood field as wide as their noise, and the brain (which believes
// the datasheet's 1 %) floors each match's covariance at the range noise at the scan's mean
// range (about 2 cm here): on these wheels, 1.5 % off with neither gyro nor compass, the
// filtered pose then lags the odometry's drift between matches. Measured rms 34.9 mm, worst
// 52.9 mm, final 32 mm, against 5.2 mm rms with 5 mm noise; the odometry alone is 1.38 m off.
TEST(SlamEstimator, RelativeRangeNoiseCostsAccuracy) {
  const Drive r = drive(7, 0.01);
  const Drive quiet = drive(7);
  EXPECT_LT(rms(r.slam_error_m), 0.045);
  EXPECT_GT(rms(r.slam_error_m), 3 * rms(quiet.slam_error_m));
  EXPECT_LT(worst(r.slam_error_m), 0.07);
  EXPECT_GT(r.final_odometry_error_m, 1.0);
  EXPECT_LT(r.final_slam_error_m, 0.1 * r.final_odometry_error_m);
}

TEST(SlamEstimator, SameInputsSamePoses) {
  const Drive a = drive(3), b = drive(3);
  ASSERT_EQ(a.poses.size(), b.poses.size());
  for (std::size_t i = 0; i < a.poses.size(); ++i) ASSERT_EQ(a.poses[i], b.poses[i]) << i;
}

// The robot's datasheet sets the brain's floors: the match's from the lidar's range noise, the
// prediction's from one encoder count of wheel travel; without counts, SlamOptions' 1 mm.
TEST(SlamEstimator, FloorsComeFromTheSensors) {
  RobotDescription d = lidar_robot();
  d.lidars[0].range_noise_m = 0.004;
  d.lidars[0].range_noise_rel = 0.02;
  EstimationConfig c;
  c.kind = "slam";
  slam::SlamOptions o = slam_options_for(c, &d);
  EXPECT_DOUBLE_EQ(o.match_floor_m, 0.004);
  EXPECT_DOUBLE_EQ(o.match_floor_rel, 0.02);
  EXPECT_DOUBLE_EQ(o.prior_floor_m, slam::SlamOptions{}.prior_floor_m);
  EXPECT_TRUE(o.kalman_prior);
  d.encoders.counts_per_wheel_turn = 358.3;
  o = slam_options_for(c, &d);
  EXPECT_NEAR(o.prior_floor_m, kWheelR * kTwoPi / 358.3, 1e-15);  // 0.28 mm
  o = slam_options_for(c);
  EXPECT_DOUBLE_EQ(o.match_floor_m, 0.0);
}

TEST(SlamEstimator, NeedsALidar) {
  RobotDescription d = lidar_robot();
  d.lidars.clear();
  EstimationConfig c;
  c.kind = "slam";
  EXPECT_THROW(make_estimator(d, c), Error);
  d = lidar_robot();
  EXPECT_STREQ(make_estimator(d, c)->kind(), "slam");
}

TEST(EstimationConfig, SlamKeysAreStrictAndWrittenOnlyForSlam) {
  auto root = ConfigNode::parse(
      "e:\n  kind: slam\n  slam_voxel_m: 0.04\n  slam_submap_keyframes: 30\n"
      "  slam_loop_closure: false\n",
      "e.yaml");
  const EstimationConfig c = read_estimation_config(root.at("e"));
  EXPECT_EQ(c.kind, "slam");
  EXPECT_DOUBLE_EQ(c.slam_voxel_m, 0.04);
  EXPECT_EQ(c.slam_submap_keyframes, 30);
  EXPECT_FALSE(c.slam_loop_closure);
  const slam::SlamOptions o = slam_options_for(c);
  EXPECT_EQ(o.submap_keyframes, 30);
  EXPECT_FALSE(o.loop_closure);
  EXPECT_TRUE(to_yaml(c)["slam_map_tolerance_m"]);
  EXPECT_FALSE(to_yaml(EstimationConfig{})["slam_voxel_m"]);
  // Out of range, on the wrong kind, not an integer: each an Error at its line.
  for (const char* text :
       {"e:\n  kind: slam\n  slam_voxel_m: -0.1\n", "e:\n  kind: ekf\n  slam_voxel_m: 0.05\n",
        "e:\n  kind: slam\n  slam_submap_keyframes: 1\n",
        "e:\n  kind: slam\n  slam_resolution_m: fine\n"}) {
    auto bad = ConfigNode::parse(text, "e.yaml");
    try {
      read_estimation_config(bad.at("e"));
      FAIL() << text;
    } catch (const Error& e) {
      EXPECT_EQ(e.line(), 3) << text;
    }
  }
}

}  // namespace
}  // namespace swarmmap::estimation

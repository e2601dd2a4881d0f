// GraphSlam on a synthetic ring corridor driven twice with biased, noisy wheel odometry and a
// 180-beam laser: the estimate stays close to the truth, far closer than the odometry, and the
// second lap closes loops against the first.
#include "slam/graph_slam.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/rng.hpp"
#include "slam/synthetic_room.hpp"

namespace swarmmap::slam {
namespace {

using synthetic::Segment;

// A 14 m x 10 m hall around a 10 m x 6 m block: a 2 m wide ring corridor, with alcoves and
// pillars so no stretch of it looks like another.
std::vector<Segment> ring() {
  std::vector<Segment> w;
  synthetic::add_box(w, {0, 0}, {14, 10});
  synthetic::add_box(w, {2, 2}, {12, 8});
  synthetic::add_box(w, {4, 0.0}, {4.4, 0.5});
  synthetic::add_box(w, {9, 9.3}, {9.6, 10});
  synthetic::add_box(w, {13.4, 4}, {14, 4.8});
  synthetic::add_box(w, {0, 6.5}, {0.3, 7.5});
  synthetic::add_box(w, {7, 1.9}, {7.5, 2});
  w.push_back({{0.6, 9.4}, {1.2, 8.8}});
  w.push_back({{12.5, 0.4}, {13.5, 1.4}});
  return w;
}

// The centre line of the corridor, counter-clockwise from (1, 1).
std::vector<Pose2> drive(int laps, double speed_m_s, double dt_s) {
  const std::vector<Vec2> corners{{1, 1}, {13, 1}, {13, 9}, {1, 9}};
  std::vector<Pose2> out;
  for (int lap = 0; lap < laps; ++lap)
    for (int c = 0; c < 4; ++c) {
      const Vec2 a = corners[static_cast<std::size_t>(c)],
                 b = corners[static_cast<std::size_t>((c + 1) % 4)];
      const double yaw = (b - a).angle();
      // Turn in place at the corner, then drive the side.
      const double prev = out.empty() ? yaw : out.back().yaw;
      const double turn = angle_diff(yaw, prev);
      const int turn_steps = static_cast<int>(std::ceil(std::abs(turn) / (0.8 * dt_s)));
      for (int k = 1; k <= turn_steps; ++k)
        out.emplace_back(a, wrap_angle(prev + turn * k / turn_steps));
      const int steps = static_cast<int>((b - a).norm() / (speed_m_s * dt_s));
      for (int k = 0; k < steps; ++k) out.emplace_back(a + (b - a) * (double(k) / steps), yaw);
    }
  return out;
}

struct RingRun {
  double slam_err = 0, slam_max = 0, odo_err = 0;
  SlamStats stats;
  std::size_t scans = 0, truth = 0;
};

// Drives the ring twice; mean and max position error of the SLAM estimate and of the odometry,
// both in the frame of their first pose.
RingRun run_ring(const SlamOptions& options) {
  RingRun out;
  const auto walls = ring();
  const auto truth = drive(2, 0.4, 0.2);
  out.truth = truth.size();
  Rng rng(11);
  GraphSlam slam(options);
  // Odometry: 3 % scale error, a yaw bias of 2 degrees per metre, and white noise.
  Pose2 odo = truth[0];
  std::vector<Pose2> odometry;
  std::vector<Vec2> pts;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    if (i > 0) {
      const Pose2 d = truth[i - 1].inverse().compose(truth[i]);
      const double dist = d.position.norm();
      const Pose2 noisy(d.x() * 1.03 + rng.normal(0, 0.002), d.y() + rng.normal(0, 0.002),
                        d.yaw * 1.03 + deg2rad(2) * dist + rng.normal(0, deg2rad(0.2)));
      odo = odo.compose(noisy);
    }
    odometry.push_back(odo);
    pts.clear();
    for (int b = 0; b < 180; ++b) {
      const double bearing = deg2rad(-90 + b);
      const double r = synthetic::cast(walls, truth[i], bearing, 30.0) + rng.normal(0, 0.01);
      if (r < 29) pts.push_back(Vec2::from_angle(bearing) * r);
    }
    slam.add_scan(odo, pts);
  }
  slam.finish();
  out.scans = slam.scans();
  for (std::size_t i = 0; i < truth.size(); ++i) {
    const Pose2 t = truth[0].inverse().compose(truth[i]);
    const Pose2 s = slam.scan_pose(0).inverse().compose(slam.scan_pose(i));
    const Pose2 o = odometry[0].inverse().compose(odometry[i]);
    const double e = (s.position - t.position).norm();
    out.slam_err += e;
    out.slam_max = std::max(out.slam_max, e);
    out.odo_err += (o.position - t.position).norm();
  }
  out.slam_err /= truth.size();
  out.odo_err /= truth.size();
  out.stats = slam.stats();
  return out;
}

TEST(GraphSlam, RingCorridorTwiceBeatsOdometryAndClosesLoops) {
  const RingRun r = run_ring({});
  ASSERT_GT(r.truth, 600u);
  ASSERT_EQ(r.scans, r.truth);
  EXPECT_GT(r.odo_err, 1.0);    // the odometry is off by metres after two laps
  EXPECT_LT(r.slam_err, 0.05);  // measured 0.025 m mean, 0.10 m max; odometry 6.9 m
  EXPECT_LT(r.slam_max, 0.15);
  EXPECT_GT(r.stats.loop_closures, 10);
  EXPECT_GT(r.stats.submaps, 4);
  EXPECT_GT(r.stats.mean_local_score, 0.7);
}

TEST(GraphSlam, WithoutLoopClosureTheSecondLapDrifts) {
  SlamOptions o;
  o.loop_closure = false;
  const RingRun off = run_ring(o), on = run_ring({});
  EXPECT_EQ(off.stats.loop_closures, 0);
  EXPECT_EQ(off.stats.loop_searches, 0);
  EXPECT_LT(off.slam_err, off.odo_err);      // local scan matching alone still beats the wheels
  EXPECT_GT(off.slam_err, 2 * on.slam_err);  // measured 0.18 m without, 0.025 m with
}

// A heading-referenced odometry (odometry_yaw_sigma_rad > 0) gives every keyframe a yaw prior
// at its odometry yaw less the first scan's; a relative one (0, the replay) gives none.
TEST(GraphSlam, AbsoluteOdometryYawBecomesOnePriorPerKeyframe) {
  const auto walls = ring();
  const auto truth = drive(1, 0.4, 0.2);
  const Pose2 offset(0.5, -0.2, 0.7);  // the odometry's frame is not the graph's
  GraphSlam with, without;
  std::vector<Vec2> pts;
  for (std::size_t i = 0; i < truth.size(); i += 4) {
    pts.clear();
    for (int b = 0; b < 180; ++b) {
      const double bearing = deg2rad(-90 + b);
      const double r = synthetic::cast(walls, truth[i], bearing, 30.0);
      if (r < 29) pts.push_back(Vec2::from_angle(bearing) * r);
    }
    with.add_scan(offset.compose(truth[i]), pts, 0.002);
    without.add_scan(offset.compose(truth[i]), pts);
  }
  EXPECT_TRUE(without.graph().yaw_priors().empty());
  const auto& priors = with.graph().yaw_priors();
  ASSERT_EQ(static_cast<long>(priors.size()), with.stats().keyframes);
  ASSERT_GT(priors.size(), 20u);
  EXPECT_NEAR(priors.front().yaw_rad, 0.0, 1e-12);
  for (const YawPrior& p : priors) EXPECT_DOUBLE_EQ(p.sigma_rad, 0.002);
  // The truth's headings cover the whole ring: each prior is one of them, less the first.
  double worst = 0;
  for (const YawPrior& p : priors) {
    double nearest = 10;
    for (std::size_t i = 0; i < truth.size(); i += 4)
      nearest = std::min(nearest, std::abs(angle_diff(p.yaw_rad, truth[i].yaw - truth[0].yaw)));
    worst = std::max(worst, nearest);
  }
  EXPECT_LT(worst, 1e-9);
}

}  // namespace
}  // namespace swarmmap::slam

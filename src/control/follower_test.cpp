// Every follower converges on a straight line and on a circle from an offset start, driving an
// ideal unicycle (integrated exactly from the wheel speeds it commands).
#include <gtest/gtest.h>

#include <cmath>

#include "control/follower_factory.hpp"
#include "control/lqr.hpp"
#include "control/lqr_follower.hpp"
#include "control/route_geometry.hpp"
#include "core/error.hpp"

namespace swarmmap::control {
namespace {

constexpr DriveLimits kDrive{0.035, 0.1497, 8.0};

struct Trial {
  FollowStatus status = FollowStatus::Following;
  Pose2 final_pose;
  double rmse_second_half = 0.0;  ///< distance of the axle to the route over the second half (m)
  double time_s = 0.0;
};

Trial drive(PathFollower& f, const std::vector<Vec2>& route, Pose2 pose, double max_time_s,
            std::optional<double> final_yaw = {}) {
  f.set_route(route, final_yaw);
  const double dt = 0.003;
  const RouteGeometry geo(route);
  std::vector<double> errs;
  Trial t;
  for (int k = 0; k * dt < max_time_s; ++k) {
    const FollowOutput out = f.update({pose, dt, false, {}});
    t.status = out.status;
    if (out.status != FollowStatus::Following) break;
    const double v = kDrive.wheel_radius_m * (out.command.left_rad_s + out.command.right_rad_s) / 2;
    const double w =
        kDrive.wheel_radius_m * (out.command.right_rad_s - out.command.left_rad_s) / kDrive.axle_m;
    EXPECT_LE(std::abs(out.command.left_rad_s), kDrive.max_wheel_speed_rad_s + 1e-9);
    EXPECT_LE(std::abs(out.command.right_rad_s), kDrive.max_wheel_speed_rad_s + 1e-9);
    // Exact unicycle integration over dt (arc of constant v, w).
    if (std::abs(w) < 1e-12) {
      pose.position += pose.heading() * (v * dt);
    } else {
      const double th2 = pose.yaw + w * dt;
      pose.position +=
          Vec2{(std::sin(th2) - std::sin(pose.yaw)), -(std::cos(th2) - std::cos(pose.yaw))} *
          (v / w);
      pose.yaw = wrap_angle(th2);
    }
    errs.push_back(geo.distance_to(pose.position));
    t.time_s = (k + 1) * dt;
  }
  double s2 = 0;
  const std::size_t half = errs.size() / 2;
  for (std::size_t i = half; i < errs.size(); ++i) s2 += errs[i] * errs[i];
  t.rmse_second_half = errs.size() > half ? std::sqrt(s2 / (errs.size() - half)) : 0.0;
  t.final_pose = pose;
  return t;
}

std::vector<Vec2> straight() {
  std::vector<Vec2> r;
  for (int i = 0; i <= 20; ++i) r.push_back({0.1 * i, 0.0});
  return r;
}

std::vector<Vec2> circle() {
  // Three quarters of a circle of radius 0.5 m around (0, 0.5), counter-clockwise from (0, 0).
  std::vector<Vec2> r;
  for (int i = 0; i <= 60; ++i) {
    const double a = -kPi / 2 + 1.5 * kPi * i / 60;
    r.push_back({0.5 * std::cos(a), 0.5 + 0.5 * std::sin(a)});
  }
  return r;
}

class EveryFollower : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryFollower, ConvergesOnStraightLineFromOffsetStart) {
  auto f = make_follower(GetParam(), kDrive);
  // The thesis follower is slow by design (wheel speed = distance in cells to the next waypoint).
  const Trial t = drive(*f, straight(), Pose2(0.0, 0.08, 0.4), 300.0);
  EXPECT_EQ(t.status, FollowStatus::Reached) << GetParam();
  EXPECT_LT(distance(t.final_pose.position, {2.0, 0.0}), 0.03) << GetParam();
  if (GetParam() != "pose") {
    EXPECT_LT(t.rmse_second_half, 0.01) << GetParam();
  }
}

TEST_P(EveryFollower, ConvergesOnCircleFromOffsetStart) {
  if (GetParam() == "pose") GTEST_SKIP() << "the pose controller targets the last waypoint only";
  auto f = make_follower(GetParam(), kDrive);
  const Trial t = drive(*f, circle(), Pose2(0.05, -0.05, 0.0), 300.0);
  EXPECT_EQ(t.status, FollowStatus::Reached) << GetParam();
  EXPECT_LT(distance(t.final_pose.position, circle().back()), 0.03) << GetParam();
  // A 10-cm polyline chord of a 0.5 m circle deviates ~1.3 mm from the arc; allow tracking lag.
  EXPECT_LT(t.rmse_second_half, 0.02) << GetParam();
}

INSTANTIATE_TEST_SUITE_P(Controllers, EveryFollower,
                         ::testing::Values("thesis_pid", "lqr", "pure_pursuit", "pose"));

TEST(PoseController, ReachesPositionAndHeading) {
  auto f = make_follower("pose", kDrive);
  const Trial t = drive(*f, {{0, 0}, {0.5, 0.3}}, Pose2(0, 0, 0), 60.0, kPi / 2);
  ASSERT_EQ(t.status, FollowStatus::Reached);
  EXPECT_LT(distance(t.final_pose.position, {0.5, 0.3}), 0.011);
  EXPECT_LT(std::abs(angle_diff(t.final_pose.yaw, kPi / 2)), 0.051);
}

TEST(Lqr, ScalarGainMatchesClosedForm) {
  const double dt = 0.01, q = 2.0, r = 0.5;
  Eigen::MatrixXd A(1, 1), B(1, 1), Q(1, 1), R(1, 1);
  A << 1;
  B << dt;
  Q << q;
  R << r;
  const auto s = solve_dlqr(A, B, Q, R);
  ASSERT_TRUE(s.converged);
  // P^2 dt^2 = q r + q dt^2 P  =>  P = (q dt^2 + sqrt(q^2 dt^4 + 4 dt^2 q r)) / (2 dt^2).
  const double P =
      (q * dt * dt + std::sqrt(q * q * std::pow(dt, 4) + 4 * dt * dt * q * r)) / (2 * dt * dt);
  EXPECT_NEAR(s.P(0, 0), P, 1e-6 * P);
  EXPECT_NEAR(s.K(0, 0), dt * P / (r + dt * dt * P), 1e-8);
}

TEST(Lqr, GainSatisfiesRiccatiEquation) {
  Eigen::MatrixXd A(2, 2), B(2, 1), Q = Eigen::MatrixXd::Identity(2, 2), R(1, 1);
  A << 1, 0.1, 0, 1;  // double integrator, dt = 0.1
  B << 0.005, 0.1;
  R << 0.1;
  const auto s = solve_dlqr(A, B, Q, R);
  ASSERT_TRUE(s.converged);
  EXPECT_LT(dare_residual(A, B, Q, R, s.P), 1e-9);
  // The closed loop A - BK is stable.
  const Eigen::MatrixXd Acl = A - B * s.K;
  for (const auto& ev : Acl.eigenvalues()) EXPECT_LT(std::abs(ev), 1.0);
}

TEST(PathFollower, BumperMeansBlocked) {
  auto f = make_follower("thesis_pid", kDrive);
  f->set_route(straight());
  const auto out = f->update({Pose2(0, 0, 0), 0.003, true, {}});
  EXPECT_EQ(out.status, FollowStatus::Blocked);
  EXPECT_EQ(out.command.left_rad_s, 0.0);
}

TEST(PathFollower, NoProgressMeansBlockedAfterStallWindow) {
  auto f = make_follower("lqr", kDrive);
  f->set_route(straight());
  FollowStatus s = FollowStatus::Following;
  int k = 0;
  for (; k < 2000 && s == FollowStatus::Following; ++k)
    s = f->update({Pose2(0.3, 0, 0), 0.003, false, {}}).status;
  EXPECT_EQ(s, FollowStatus::Blocked);
  // 2 s stall window at 3 ms steps: blocked on step ~667, not before.
  EXPECT_GE(k, 660);
  EXPECT_LE(k, 670);
}

TEST(PathFollower, EmptyRouteIsNoRoute) {
  auto f = make_follower("pure_pursuit", kDrive);
  EXPECT_EQ(f->update({}).status, FollowStatus::NoRoute);
}

TEST(FollowerFactory, UnknownNameIsAnError) {
  EXPECT_THROW(make_follower("mpc", kDrive), Error);
}

}  // namespace
}  // namespace swarmmap::control

// Issue 14 item 12: thesis_pid on another drive does, in body terms, what it does on the thesis
// robot: the same forward speed (m/s) for the same distance to the waypoint and the same yaw
// rate (rad/s) for the same heading error.
#include <gtest/gtest.h>

#include <cmath>

#include "control/thesis_pid_follower.hpp"
#include "core/error.hpp"

namespace swarmmap::control {
namespace {

constexpr DriveLimits kThesis{0.035, 0.1497, 8.0};
constexpr DriveLimits kPololu{0.016, 0.096, 8.0};  // profiles/pololu-3pi-plus.yaml

struct Body {
  double v = 0, w = 0;
};
Body body(const WheelCommand& c, const DriveLimits& d) {
  return {d.wheel_radius_m * (c.left_rad_s + c.right_rad_s) / 2,
          d.wheel_radius_m * (c.right_rad_s - c.left_rad_s) / d.axle_m};
}

// The first command toward a waypoint at `to` from the origin facing +x.
Body first_command(const DriveLimits& d, Vec2 to) {
  ThesisPidFollower f(d);
  f.set_route({{0, 0}, to});
  const FollowOutput out = f.update({Pose2{{0, 0}, 0.0}, 0.003, false, {}});
  EXPECT_EQ(out.status, FollowStatus::Following);
  return body(out.command, d);
}

TEST(ThesisPidScaling, IsTheIdentityOnTheThesisDrive) {
  const ThesisPidParams t;
  const ThesisPidParams s = scaled_to_drive(t, kThesis);
  EXPECT_EQ(s.kp, t.kp);
  EXPECT_EQ(s.ki, t.ki);
  EXPECT_EQ(s.kd, t.kd);
  EXPECT_EQ(s.max_drive_speed_rad_s, t.max_drive_speed_rad_s);
  EXPECT_EQ(s.max_turn_speed_rad_s, t.max_turn_speed_rad_s);
  EXPECT_EQ(s.speed_per_cell_rad_s, t.speed_per_cell_rad_s);
}

TEST(ThesisPidScaling, FactorsFollowWheelRadiusAndAxle) {
  const ThesisPidParams s = scaled_to_drive({}, kPololu);
  // Forward: 0.035 / 0.016 = 2.1875. Turning: (0.035 / 0.1497) / (0.016 / 0.096) = 1.402806.
  EXPECT_NEAR(s.speed_per_cell_rad_s, 2.1875, 1e-12);
  EXPECT_NEAR(s.max_drive_speed_rad_s, 8.75, 1e-12);
  EXPECT_NEAR(s.kp, 15.0 * 1.4028056, 1e-5);
  EXPECT_NEAR(s.kd, 2.0 * 1.4028056, 1e-6);
  EXPECT_NEAR(s.max_turn_speed_rad_s, 4.0 * 1.4028056, 1e-6);
  EXPECT_THROW(scaled_to_drive({}, DriveLimits{0.0, 0.1, 8.0}), Error);
}

TEST(ThesisPidScaling, DrivesAtTheThesisRobotsSpeed) {
  // Straight ahead 0.05 m: 0.5 cell -> 0.5 rad/s on the thesis's 35 mm wheels = 0.0175 m/s.
  const Body t = first_command(kThesis, {0.05, 0.0});
  const Body p = first_command(kPololu, {0.05, 0.0});
  EXPECT_NEAR(t.v, 0.0175, 1e-12);
  EXPECT_NEAR(p.v, t.v, 1e-12);
  EXPECT_NEAR(p.w, 0.0, 1e-12);
}

TEST(ThesisPidScaling, TurnsAtTheThesisRobotsYawRate) {
  // A waypoint 0.04 rad to the left (above the 0.03 rad threshold): turn in place with
  // kp e + ki e dt wheel rad/s on the first step (no derivative yet), 2 r / L of it as yaw rate.
  const Vec2 to{0.5 * std::cos(0.04), 0.5 * std::sin(0.04)};
  const Body t = first_command(kThesis, to);
  const Body p = first_command(kPololu, to);
  EXPECT_NEAR(t.v, 0.0, 1e-12);
  EXPECT_NEAR(t.w, 2 * 0.035 * (15.0 * 0.04 + 0.1 * 0.04 * 0.003) / 0.1497, 1e-9);
  EXPECT_NEAR(p.w, t.w, 1e-9);
  const Vec2 far_left{0.0, 0.5};  // 90 deg: both at their turning cap, the same yaw rate
  EXPECT_NEAR(first_command(kPololu, far_left).w, first_command(kThesis, far_left).w, 1e-9);
  EXPECT_NEAR(first_command(kThesis, far_left).w, 4.0 * 2 * 0.035 / 0.1497, 1e-9);
}

}  // namespace
}  // namespace swarmmap::control

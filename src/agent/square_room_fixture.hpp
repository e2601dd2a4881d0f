// Test and benchmark fixture: a square room [0, L]^2 with exact laser ray casts and an ideal
// differential drive (true axle 0.14 m, no slip, no acceleration limit), so the agent can be run
// in closed loop without the simulator. Ground truth stays in the fixture; the agent only gets
// the SensorFrame.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/angle.hpp"
#include "core/robot_description.hpp"
#include "core/sensor_frame.hpp"

namespace swarmmap::agent::testing {

/// The thesis robot (FACTS.md section 2) with its six ring angles (deg).
inline RobotDescription thesis_robot_ring(const std::array<double, 6>& deg) {
  RobotDescription d;
  d.name = "thesis-test";
  d.point_correction_m = 0.04;  // the thesis profiles' point_correction_m
  d.wheel_radius_m = 0.035;
  d.axle_length_m = 0.14;
  d.odometry_axle_m = 0.1497;
  for (int k = 0; k < 6; ++k) {
    DistanceSensorSpec s;
    s.name = "ds_" + std::to_string(k);
    s.mount = Pose2(Vec2::from_angle(deg2rad(deg[k])) * 0.08, deg2rad(deg[k]));
    s.lookup_table = {{0.0, 0.0, 0.0}, {2.0, 200.0, 0.0}};
    d.distance_sensors.push_back(s);
  }
  return d;
}

/// Prototype 2's ring: ds_0..ds_5 at 0, -45, -90, 180, +90, +45 deg.
inline RobotDescription thesis_robot() {
  return thesis_robot_ring({0, -45, -90, 180, 90, 45});
}

struct Room {
  double L = 3.0;
  Pose2 pose{1.5, 1.5, kPi / 2};
  std::array<double, 2> wheels{0, 0};
  SensorFrame frame;
  RobotDescription desc = thesis_robot();

  double ray(Vec2 o, double a) const {
    const Vec2 u = Vec2::from_angle(a);
    double t = std::numeric_limits<double>::infinity();
    if (u.x > 1e-12) t = std::min(t, (L - o.x) / u.x);
    if (u.x < -1e-12) t = std::min(t, -o.x / u.x);
    if (u.y > 1e-12) t = std::min(t, (L - o.y) / u.y);
    if (u.y < -1e-12) t = std::min(t, -o.y / u.y);
    return t;
  }
  void sense(double t) {
    frame.time_s = t;
    frame.distance_values.clear();
    for (const auto& s : desc.distance_sensors) {
      const Vec2 o = pose.transform(s.mount.position);
      // Tables of the thesis's form [0 0; R 100 R]: the value is the distance in cm.
      frame.distance_values.push_back(100.0 *
                                      std::min(s.max_range_m(), ray(o, pose.yaw + s.mount.yaw)));
    }
    frame.wheel_angle_rad = wheels;
    frame.compass = {std::sin(pose.yaw), std::cos(pose.yaw), 0.0};
    frame.has_compass = true;
  }
  void move(const WheelCommand& c, double dt) {
    wheels[0] += c.left_rad_s * dt;
    wheels[1] += c.right_rad_s * dt;
    const double v = 0.035 * (c.left_rad_s + c.right_rad_s) / 2;
    const double w = 0.035 * (c.right_rad_s - c.left_rad_s) / 0.14;
    pose.position += Vec2::from_angle(pose.yaw + w * dt / 2) * (v * dt);
    pose.yaw = wrap_angle(pose.yaw + w * dt);
  }
};

}  // namespace swarmmap::agent::testing

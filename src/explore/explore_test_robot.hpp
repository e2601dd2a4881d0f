// Test fixtures for the explorer: the thesis robot's sensors (values in cm, 2 m table) and a
// kinematic differential drive that integrates wheel commands into wheel angles and a compass.
#pragma once

#include "core/angle.hpp"
#include "core/robot_description.hpp"
#include "core/sensor_frame.hpp"

namespace swarmmap::explore::testing {

inline RobotDescription thesis_robot() {
  RobotDescription d;
  d.name = "thesis-test";
  d.wheel_radius_m = 0.035;
  d.axle_length_m = 0.14;
  d.odometry_axle_m = 0.1497;
  const double deg[6] = {0, -45, -90, 180, 90, 45};
  for (int k = 0; k < 6; ++k) {
    DistanceSensorSpec s;
    s.name = "ds_" + std::to_string(k);
    s.mount = Pose2(Vec2::from_angle(deg2rad(deg[k])) * 0.08, deg2rad(deg[k]));
    s.lookup_table = {{0.0, 0.0, 0.0}, {2.0, 200.0, 0.0}};
    d.distance_sensors.push_back(s);
  }
  return d;
}

/// Ideal wheels (no slip, no acceleration limit) on the thesis geometry: r 0.035 m, axle 0.1497.
struct KinematicRobot {
  double dt = 0.003;
  double yaw = 0.0;
  SensorFrame frame;
  KinematicRobot(double yaw0) : yaw(yaw0) {
    frame.distance_values.assign(6, 200.0);
    frame.has_compass = true;
    sync();
  }
  void apply(const WheelCommand& c) {
    frame.wheel_angle_rad[0] += c.left_rad_s * dt;
    frame.wheel_angle_rad[1] += c.right_rad_s * dt;
    yaw = wrap_angle(yaw + 0.035 * (c.right_rad_s - c.left_rad_s) / 0.1497 * dt);
    ++frame.step;
    frame.time_s = frame.step * dt;
    sync();
  }
  void sync() { frame.compass = {std::sin(yaw), std::cos(yaw), 0.0}; }
};

}  // namespace swarmmap::explore::testing

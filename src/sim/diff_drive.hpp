// Differential drive: wheel speeds follow the command within the motor limits, and the body's
// twist follows from the wheels (Siegwart & Nourbakhsh, "Introduction to Autonomous Mobile
// Robots", s. 3.2): v = r (wl + wr) / 2, w = r (wr - wl) / axle. The wheel angles integrate the
// wheel speeds, not the body motion, so a blocked robot's encoders keep counting.
#pragma once

#include <array>

#include "core/robot_description.hpp"
#include "core/sensor_frame.hpp"

namespace swarmmap::sim {

struct DiffDrive {
  double wheel_radius_m = 0.035;
  double axle_m = 0.14;             ///< true distance between the wheels (m)
  double max_speed_rad_s = 10.0;    ///< |wheel speed| limit
  double max_accel_rad_s2 = 200.0;  ///< |d wheel speed / dt| limit

  std::array<double, 2> speed_rad_s{0.0, 0.0};  ///< current [left, right]
  std::array<double, 2> angle_rad{0.0, 0.0};    ///< integrated [left, right]
  /// Mean wheel speeds over the last step (rad/s): the body moves by these, so that its travel
  /// equals r times the wheel angle exactly (also during a speed ramp).
  std::array<double, 2> step_mean_rad_s{0.0, 0.0};

  static DiffDrive from(const RobotDescription& d);

  /// Moves the wheel speeds toward the command (clamped to max speed) by at most
  /// max_accel * dt, then integrates the wheel angles over dt.
  void advance(const WheelCommand& command, double dt_s);
  /// Forward speed (m/s) and yaw rate (rad/s) of the body over the last step.
  double linear_m_s() const {
    return wheel_radius_m * (step_mean_rad_s[0] + step_mean_rad_s[1]) / 2;
  }
  double angular_rad_s() const {
    return wheel_radius_m * (step_mean_rad_s[1] - step_mean_rad_s[0]) / axle_m;
  }
};

}  // namespace swarmmap::sim

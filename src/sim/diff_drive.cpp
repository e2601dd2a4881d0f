#include "sim/diff_drive.hpp"

#include <algorithm>

namespace swarmmap::sim {

DiffDrive DiffDrive::from(const RobotDescription& d) {
  DiffDrive dd;
  dd.wheel_radius_m = d.wheel_radius_m;
  dd.axle_m = d.axle_length_m;
  dd.max_speed_rad_s = d.max_wheel_speed_rad_s;
  dd.max_accel_rad_s2 = d.max_wheel_accel_rad_s2;
  return dd;
}

void DiffDrive::advance(const WheelCommand& command, double dt_s) {
  const double target[2] = {command.left_rad_s, command.right_rad_s};
  const double dv = max_accel_rad_s2 * dt_s;
  for (int i = 0; i < 2; ++i) {
    const double want = std::clamp(target[i], -max_speed_rad_s, max_speed_rad_s);
    const double before = speed_rad_s[i];
    speed_rad_s[i] = before + std::clamp(want - before, -dv, dv);
    // Trapezoidal integration: exact for a linear speed ramp within the step.
    step_mean_rad_s[i] = 0.5 * (before + speed_rad_s[i]);
    angle_rad[i] += step_mean_rad_s[i] * dt_s;
  }
}

}  // namespace swarmmap::sim

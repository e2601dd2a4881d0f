// Plain differential-drive wheel odometry, beside the thesis dead reckoning for comparison: both
// heading and position from the wheel angles alone. Per update, with wheel radius r and axle b,
//   ds = r (dl + dr) / 2,  dtheta = r (dr - dl) / b,
//   x += ds cos(theta + dtheta/2), y += ds sin(theta + dtheta/2), theta += dtheta
// (second-order integration; exact for arcs to O(dtheta^3)). Units: m, rad.
#pragma once

#include <array>

#include "core/pose2.hpp"
#include "core/robot_description.hpp"

namespace swarmmap::estimation {

/// The axle the brain believes (the profile's odometry axle, else the true one), m.
inline double believed_axle_m(const RobotDescription& d) {
  return d.odometry_axle_m > 0 ? d.odometry_axle_m : d.axle_length_m;
}

class WheelOdometry {
 public:
  /// Errors (bad description) unless radius and axle are > 0.
  WheelOdometry(double wheel_radius_m, double axle_m);

  /// Starts from a pose with the current wheel angles as reference.
  void reset(const Pose2& pose, const std::array<double, 2>& wheel_angle_rad);
  /// Integrates the motion since the previous wheel angles [left, right] (rad).
  void update(const std::array<double, 2>& wheel_angle_rad);

  const Pose2& pose() const { return pose_; }
  /// Path length integrated so far (m, |ds| summed).
  double distance_m() const { return distance_m_; }

 private:
  double r_, b_;
  Pose2 pose_;
  std::array<double, 2> last_{0.0, 0.0};
  double distance_m_ = 0.0;
};

}  // namespace swarmmap::estimation

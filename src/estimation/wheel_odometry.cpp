#include "estimation/wheel_odometry.hpp"

#include <cmath>

#include "core/error.hpp"

namespace swarmmap::estimation {

WheelOdometry::WheelOdometry(double wheel_radius_m, double axle_m)
    : r_(wheel_radius_m), b_(axle_m) {
  if (!(r_ > 0) || !(b_ > 0)) throw Error("wheel odometry: wheel radius and axle must be > 0 m");
}

void WheelOdometry::reset(const Pose2& pose, const std::array<double, 2>& wheel_angle_rad) {
  pose_ = pose;
  last_ = wheel_angle_rad;
  distance_m_ = 0.0;
}

void WheelOdometry::update(const std::array<double, 2>& wheel_angle_rad) {
  const double dl = r_ * (wheel_angle_rad[0] - last_[0]);
  const double dr = r_ * (wheel_angle_rad[1] - last_[1]);
  last_ = wheel_angle_rad;
  const double ds = 0.5 * (dl + dr);
  const double dth = (dr - dl) / b_;
  const double mid = pose_.yaw + 0.5 * dth;
  pose_.position += Vec2{ds * std::cos(mid), ds * std::sin(mid)};
  pose_.yaw = wrap_angle(pose_.yaw + dth);
  distance_m_ += std::abs(ds);
}

}  // namespace swarmmap::estimation

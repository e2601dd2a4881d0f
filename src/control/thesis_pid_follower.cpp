#include "control/thesis_pid_follower.hpp"

#include <algorithm>
#include <cmath>

namespace swarmmap::control {

ThesisPidFollower::ThesisPidFollower(DriveLimits drive, ThesisPidParams params)
    : drive_(drive), p_(params) {}

void ThesisPidFollower::on_route_set() {
  integral_ = 0.0;
  have_prev_ = false;
}

WheelCommand ThesisPidFollower::control(const FollowInput& in, bool& reached) {
  // Skip every waypoint already within tolerance.
  while (target_ < route_.size() &&
         distance(in.pose.position, route_[target_]) < p_.waypoint_tolerance_m)
    ++target_;
  if (target_ >= route_.size()) {
    reached = true;
    return {};
  }
  const Vec2 to = route_[target_] - in.pose.position;
  const double error = angle_diff(to.angle(), in.pose.yaw);
  integral_ = std::clamp(integral_ + error * in.dt_s, -p_.integral_limit, p_.integral_limit);
  const double derivative =
      have_prev_ && in.dt_s > 0 ? angle_diff(error, prev_error_) / in.dt_s : 0.0;
  prev_error_ = error;
  have_prev_ = true;
  const double u = p_.kp * error + p_.ki * integral_ + p_.kd * derivative;  // wheel rad/s
  const double cap = std::min(p_.max_turn_speed_rad_s, drive_.max_wheel_speed_rad_s);
  if (std::abs(error) >= p_.turn_threshold_rad) {
    const double w = std::clamp(u, -cap, cap);
    return {-w, w};
  }
  const double speed = std::min(
      {to.norm() / p_.cell_size_m, p_.max_drive_speed_rad_s, drive_.max_wheel_speed_rad_s});
  const double corr = std::clamp(u, -cap, cap);
  WheelCommand c{speed - corr, speed + corr};
  const double m = std::max(std::abs(c.left_rad_s), std::abs(c.right_rad_s));
  if (m > drive_.max_wheel_speed_rad_s) {
    c.left_rad_s *= drive_.max_wheel_speed_rad_s / m;
    c.right_rad_s *= drive_.max_wheel_speed_rad_s / m;
  }
  return c;
}

}  // namespace swarmmap::control

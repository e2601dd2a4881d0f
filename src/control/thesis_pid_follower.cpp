#include "control/thesis_pid_follower.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace swarmmap::control {

ThesisPidParams scaled_to_drive(const ThesisPidParams& t, const DriveLimits& d) {
  if (!(d.wheel_radius_m > 0) || !(d.axle_m > 0) || !(t.reference_wheel_radius_m > 0) ||
      !(t.reference_axle_m > 0))
    throw Error("thesis_pid: wheel radius and axle must be positive");
  // Forward: v = r w, so the same v needs w x r_ref / r. Turning: yaw rate = 2 r dw / L, so
  // the same yaw rate needs dw x (r_ref / L_ref) / (r / L). On the reference drive both are
  // exactly 1 and the thesis's figures are used unchanged.
  const double k_v = t.reference_wheel_radius_m / d.wheel_radius_m;
  const double k_w =
      (t.reference_wheel_radius_m / t.reference_axle_m) / (d.wheel_radius_m / d.axle_m);
  ThesisPidParams p = t;
  p.kp *= k_w;
  p.ki *= k_w;
  p.kd *= k_w;
  p.max_turn_speed_rad_s *= k_w;
  p.max_drive_speed_rad_s *= k_v;
  p.speed_per_cell_rad_s *= k_v;
  return p;
}

ThesisPidFollower::ThesisPidFollower(DriveLimits drive, ThesisPidParams params)
    : drive_(drive), p_(scaled_to_drive(params, drive)) {}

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
  const double speed = std::min({to.norm() / p_.cell_size_m * p_.speed_per_cell_rad_s,
                                 p_.max_drive_speed_rad_s, drive_.max_wheel_speed_rad_s});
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

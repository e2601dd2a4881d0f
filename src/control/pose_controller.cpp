#include "control/pose_controller.hpp"

#include <algorithm>
#include <cmath>

namespace swarmmap::control {

PoseController::PoseController(DriveLimits drive, PoseControllerParams params)
    : drive_(drive), p_(params) {}

WheelCommand PoseController::control(const FollowInput& in, bool& reached) {
  const Vec2 goal = route_.back();
  double goal_yaw = final_yaw_.value_or(
      route_.size() >= 2 ? (route_.back() - route_[route_.size() - 2]).angle() : in.pose.yaw);
  target_ = route_.size() - 1;
  const Vec2 d = goal - in.pose.position;
  const double rho = d.norm();
  const double heading_error = angle_diff(goal_yaw, in.pose.yaw);
  if (rho < p_.position_tolerance_m) {
    if (std::abs(heading_error) < p_.heading_tolerance_rad) {
      reached = true;
      return {};
    }
    // On the spot: turn to the goal heading.
    const double w = std::clamp(p_.k_alpha * heading_error, -2.0, 2.0);
    return saturate_keep_curvature(0.0, w, drive_);
  }
  double alpha = angle_diff(d.angle(), in.pose.yaw);
  double direction = 1.0;
  if (std::abs(alpha) > kPi / 2) {  // goal behind: drive backwards (the law is symmetric)
    direction = -1.0;
    alpha = angle_diff(alpha, kPi);
  }
  const double beta = angle_diff(angle_diff(goal_yaw, in.pose.yaw), alpha);
  double v = std::min(p_.k_rho * rho, p_.max_speed_m_s) * direction;
  const double w = p_.k_alpha * alpha + p_.k_beta * beta;
  return saturate_keep_curvature(v, w, drive_);
}

}  // namespace swarmmap::control

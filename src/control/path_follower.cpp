#include "control/path_follower.hpp"

#include <algorithm>
#include <cmath>

namespace swarmmap::control {

WheelCommand unicycle_to_wheels(double v, double w, const DriveLimits& d) {
  const double half = d.axle_m / 2;
  return {(v - w * half) / d.wheel_radius_m, (v + w * half) / d.wheel_radius_m};
}

WheelCommand saturate_keep_curvature(double v, double w, const DriveLimits& d) {
  WheelCommand c = unicycle_to_wheels(v, w, d);
  const double m = std::max(std::abs(c.left_rad_s), std::abs(c.right_rad_s));
  if (m > d.max_wheel_speed_rad_s && m > 0) {
    const double k = d.max_wheel_speed_rad_s / m;
    c.left_rad_s *= k;
    c.right_rad_s *= k;
  }
  return c;
}

const char* to_string(FollowStatus s) {
  switch (s) {
    case FollowStatus::Following:
      return "following";
    case FollowStatus::Reached:
      return "reached";
    case FollowStatus::Blocked:
      return "blocked";
    case FollowStatus::NoRoute:
      return "no_route";
  }
  return "unknown";
}

bool StallDetector::update(const Pose2& pose, double dt_s, bool commanding_motion) {
  if (!commanding_motion || !started) {
    anchor = pose;
    elapsed_s = 0.0;
    started = true;
    return false;
  }
  elapsed_s += dt_s;
  const bool moved = distance(pose.position, anchor.position) >= min_progress_m ||
                     std::abs(angle_diff(pose.yaw, anchor.yaw)) >= 0.1;
  if (moved) {
    anchor = pose;
    elapsed_s = 0.0;
    return false;
  }
  return elapsed_s >= window_s;
}

void PathFollower::set_route(const std::vector<Vec2>& waypoints, std::optional<double> final_yaw) {
  route_ = waypoints;
  final_yaw_ = final_yaw;
  target_ = 0;
  done_ = false;
  stall_.reset();
  on_route_set();
}

FollowOutput PathFollower::update(const FollowInput& in) {
  FollowOutput out;
  if (route_.empty()) {
    out.status = FollowStatus::NoRoute;
    return out;
  }
  if (done_) {
    out.status = FollowStatus::Reached;
    out.target_index = route_.size() - 1;
    return out;
  }
  if (in.bumper_pressed) {
    out.status = FollowStatus::Blocked;
    out.target_index = target_;
    return out;
  }
  bool reached = false;
  out.command = control(in, reached);
  out.target_index = target_;
  if (reached) {
    done_ = true;
    out.command = {};
    out.status = FollowStatus::Reached;
    return out;
  }
  const bool moving = std::abs(out.command.left_rad_s) + std::abs(out.command.right_rad_s) > 1e-3;
  if (stall_.update(in.pose, in.dt_s, moving)) {
    out.command = {};
    out.status = FollowStatus::Blocked;
  }
  return out;
}

}  // namespace swarmmap::control

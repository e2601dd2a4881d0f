#include "control/pure_pursuit_follower.hpp"

#include <algorithm>
#include <cmath>

namespace swarmmap::control {

PurePursuitFollower::PurePursuitFollower(DriveLimits drive, PurePursuitParams params)
    : drive_(drive), p_(params) {}

void PurePursuitFollower::on_route_set() {
  geo_ = RouteGeometry(route_);
  s_ = 0.0;
  v_ = 0.0;
}

WheelCommand PurePursuitFollower::control(const FollowInput& in, bool& reached) {
  const Vec2 pos = in.pose.position;
  const double total = geo_.length();
  s_ = std::max(s_, geo_.project(pos, s_, 0.1, 0.5));
  const double remaining = distance(pos, route_.back());
  if (remaining < p_.goal_tolerance_m) {
    reached = true;
    return {};
  }
  const double L =
      std::clamp(std::abs(v_) * p_.lookahead_time_s, p_.min_lookahead_m, p_.max_lookahead_m);
  // The lookahead point: the first route point at least L from the robot, past the projection.
  Vec2 target = route_.back();
  for (double s = s_; s <= total; s += 0.01) {
    const Vec2 q = geo_.point_at(s);
    if (distance(q, pos) >= L) {
      target = q;
      break;
    }
  }
  target_ = 0;
  while (target_ + 1 < route_.size() && geo_.project(route_[target_], 0, 0, total) < s_) ++target_;
  const Vec2 local = in.pose.inverse_transform(target);
  const double bearing = local.angle();
  if (std::abs(bearing) > p_.rotate_to_heading_rad) {
    v_ = 0.0;
    const double w = std::copysign(p_.rotate_speed_rad_s, bearing);
    return saturate_keep_curvature(0.0, w, drive_);
  }
  const double d2 = std::max(local.squared_norm(), 1e-9);
  const double curvature = 2.0 * local.y / d2;
  double v = p_.desired_speed_m_s;
  const double radius = std::abs(curvature) > 1e-9 ? 1.0 / std::abs(curvature) : 1e9;
  if (radius < p_.regulated_min_radius_m) v *= radius / p_.regulated_min_radius_m;
  if (in.obstacle_distance_m && *in.obstacle_distance_m < p_.proximity_distance_m)
    v *=
        std::clamp(p_.proximity_gain * *in.obstacle_distance_m / p_.proximity_distance_m, 0.0, 1.0);
  if (remaining < p_.approach_distance_m) v *= remaining / p_.approach_distance_m;
  v = std::max(v, p_.min_speed_m_s);
  const double dv = p_.max_accel_m_s2 * in.dt_s;
  v = std::clamp(v, v_ - dv, v_ + dv);
  v_ = v;
  return saturate_keep_curvature(v, v * curvature, drive_);
}

}  // namespace swarmmap::control

#include "control/lqr_follower.hpp"

#include <algorithm>
#include <cmath>

#include "control/lqr.hpp"

namespace swarmmap::control {

LqrFollower::LqrFollower(DriveLimits drive, LqrParams params) : drive_(drive), p_(params) {
  const Eigen::MatrixXd A = Eigen::MatrixXd::Identity(2, 2);
  const Eigen::MatrixXd B = Eigen::MatrixXd::Identity(2, 2) * p_.control_dt_s;
  const Eigen::MatrixXd Q = Eigen::MatrixXd::Identity(2, 2) * p_.q;
  const Eigen::MatrixXd R = Eigen::MatrixXd::Identity(2, 2) * p_.r;
  K_ = solve_dlqr(A, B, Q, R).K;
}

void LqrFollower::on_route_set() {
  std::vector<Vec2> pts = route_;
  if (pts.size() >= 2) {
    const Vec2 dir = (pts.back() - pts[pts.size() - 2]).normalized();
    pts.push_back(pts.back() + dir * p_.epsilon_m);
  }
  ref_ = RouteGeometry(std::move(pts));
  s_ref_ = 0.0;
}

WheelCommand LqrFollower::control(const FollowInput& in, bool& reached) {
  const Vec2 end = route_.back();
  if (distance(in.pose.position, end) < p_.goal_tolerance_m && s_ref_ >= ref_.length() - 1e-9) {
    reached = true;
    return {};
  }
  const double th = in.pose.yaw;
  const Vec2 c = in.pose.position + Vec2::from_angle(th) * p_.epsilon_m;
  // Reference: never more than max_lead ahead of where the control point projects.
  const double s_proj = ref_.project(c, s_ref_, 0.3, 0.3);
  const double total = ref_.length();
  const Vec2 r = ref_.point_at(s_ref_);
  const bool at_end = s_ref_ >= total - 1e-9;
  const Vec2 r_dot = at_end ? Vec2{} : ref_.tangent_at(s_ref_) * p_.speed_m_s;
  const Eigen::Vector2d e(c.x - r.x, c.y - r.y);
  const Eigen::Vector2d u = Eigen::Vector2d(r_dot.x, r_dot.y) - K_ * e;
  const double v = std::cos(th) * u.x() + std::sin(th) * u.y();
  const double w = (-std::sin(th) * u.x() + std::cos(th) * u.y()) / p_.epsilon_m;
  const WheelCommand raw = unicycle_to_wheels(v, w, drive_);
  const WheelCommand cmd = saturate_keep_curvature(v, w, drive_);
  const double m = std::max(std::abs(raw.left_rad_s), std::abs(raw.right_rad_s));
  const double scale = m > 0 ? std::min(1.0, drive_.max_wheel_speed_rad_s / m) : 1.0;
  // Advance the reference by what the saturated robot can follow, never beyond the lead bound.
  s_ref_ = std::min({s_ref_ + p_.speed_m_s * scale * in.dt_s, s_proj + p_.max_lead_m, total});
  s_ref_ = std::max(s_ref_, 0.0);
  return cmd;
}

}  // namespace swarmmap::control

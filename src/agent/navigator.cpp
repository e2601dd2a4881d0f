#include "agent/navigator.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "control/follower_factory.hpp"

namespace swarmmap::agent {

const char* to_string(NavigationState s) {
  switch (s) {
    case NavigationState::Idle:
      return "idle";
    case NavigationState::Following:
      return "following";
    case NavigationState::Rotating:
      return "rotating";
    case NavigationState::Waiting:
      return "waiting";
    case NavigationState::BackingOff:
      return "backing_off";
    case NavigationState::Reached:
      return "reached";
    case NavigationState::Failed:
      return "failed";
  }
  return "unknown";
}

Navigator::Navigator(control::DriveLimits drive, NavigatorConfig config)
    : drive_(drive),
      cfg_(std::move(config)),
      planner_(std::make_unique<RoutePlanner>(cfg_.planning)) {
  follower_ = control::make_follower(cfg_.controller, drive_);
  if (cfg_.final_pose_approach) approach_ = control::make_follower("pose", drive_);
}

double Navigator::reach_radius() const {
  return goal_radius_ > 0 ? std::max(goal_radius_ - cfg_.disc_margin_m, cfg_.goal_tolerance_m)
                          : cfg_.goal_tolerance_m;
}

bool Navigator::at_goal(const Pose2& est) const {
  return distance(est.position, goal_) <= reach_radius();
}

namespace {
// A goal disc is reached anywhere inside it: the route toward its centre ends where it first
// comes `inside_m` within the disc's reach radius, so that robots of a team stop at the edge
// they arrive from instead of all converging on the centre point.
void cut_at_disc(PlannedRoute& r, Vec2 centre, double reach_m, double inside_m) {
  const double cut = reach_m - inside_m;
  if (cut <= 0 || r.waypoints.size() < 2) return;
  std::vector<Vec2>& w = r.waypoints;
  for (std::size_t i = 1; i < w.size(); ++i) {
    if (distance(w[i], centre) > cut) continue;
    // Segment w[i-1] -> w[i] enters the circle of radius `cut`: the first crossing.
    const Vec2 a = w[i - 1], d = w[i] - a;
    const Vec2 f = a - centre;
    const double A = d.x * d.x + d.y * d.y, B = 2 * (f.x * d.x + f.y * d.y),
                 C = f.x * f.x + f.y * f.y - cut * cut;
    double t = 1.0;
    if (A > 0 && C > 0)
      t = std::clamp((-B - std::sqrt(std::max(0.0, B * B - 4 * A * C))) / (2 * A), 0.0, 1.0);
    w.resize(i + 1);
    w[i] = a + d * t;
    if (distance(w[i], w[i - 1]) < 1e-9) w.pop_back();
    break;
  }
  r.length_m = 0;
  for (std::size_t i = 1; i < w.size(); ++i) r.length_m += distance(w[i - 1], w[i]);
}
}  // namespace

bool Navigator::plan(const mapping::Map& map, const Pose2& est) {
  given_route_ = false;
  planner_->plan(map, est.position, goal_, route_);
  if (goal_radius_ > 0 && route_.status != planning::PlanStatus::NoPath)
    cut_at_disc(route_, goal_, reach_radius(), kDiscInsideM);
  if (route_.waypoints.size() < 2 && !at_goal(est)) {
    state_ = NavigationState::Failed;
    end_reason_ = fmt::format("no route: planner status {}", planning::to_string(route_.status));
    return false;
  }
  plan_origin_ = est.position;
  start_following();
  return true;
}

void Navigator::start(const mapping::Map& map, const Pose2& est, Vec2 goal, double goal_radius_m) {
  goal_ = goal;
  goal_radius_ = goal_radius_m;
  replans_ = 0;
  blocked_s_ = 0.0;
  blocked_pos_.reset();
  end_reason_.clear();
  blocked_at_.reset();
  last_obstacle_.reset();
  if (at_goal(est)) {
    state_ = NavigationState::Reached;
    end_reason_ = "reached";
    return;
  }
  plan(map, est);  // failed or not, the first route is what it planned
  first_route_ = route_;
}

void Navigator::follow(const std::vector<Vec2>& route, const Pose2& est, Vec2 goal) {
  goal_ = goal;
  goal_radius_ = 0.0;
  replans_ = 0;
  blocked_s_ = 0.0;
  blocked_pos_.reset();
  end_reason_.clear();
  blocked_at_.reset();
  last_obstacle_.reset();
  given_route_ = true;
  route_.status = planning::PlanStatus::Exact;
  route_.waypoints = route;
  route_.length_m = 0;
  for (std::size_t i = 1; i < route.size(); ++i)
    route_.length_m += distance(route[i - 1], route[i]);
  if (at_goal(est)) {
    state_ = NavigationState::Reached;
    end_reason_ = "reached";
    return;
  }
  if (route.size() < 2) {
    state_ = NavigationState::Failed;
    end_reason_ = "no route: the route given has fewer than 2 points";
    return;
  }
  start_following();
}

void Navigator::start_following() {
  follower_->set_route(route_.waypoints);
  approaching_ = false;
  state_ = NavigationState::Following;
  if (cfg_.rotate_in_place_rad > 0) {
    geometry_ = control::RouteGeometry(route_.waypoints);
    route_s_ = 0.0;
  }
}

double Navigator::route_heading_error(const Pose2& est) {
  if (geometry_.empty() || geometry_.length() <= 0) return 0.0;
  route_s_ = geometry_.project(est.position, route_s_, 0.1, 0.3);
  const double s = std::min(route_s_ + cfg_.rotate_lookahead_m, geometry_.length());
  const Vec2 d = geometry_.point_at(s) - est.position;
  // Closer than a centimetre the direction means nothing (the route's end under the robot).
  if (d.norm() < 0.01) return 0.0;
  return wrap_angle(std::atan2(d.y, d.x) - est.yaw);
}

WheelCommand Navigator::step(const mapping::Map& map, const Pose2& est, double dt, bool bumper,
                             std::optional<double> front_clearance) {
  if (done() || state_ == NavigationState::Idle) return {};
  if (at_goal(est)) {
    state_ = NavigationState::Reached;
    end_reason_ = "reached";
    return {};
  }
  auto replan_or_fail = [&](const std::string& why) -> WheelCommand {
    if (given_route_) {  // the route's owner replans, with what was sensed meanwhile
      state_ = NavigationState::Failed;
      blocked_at_ = last_obstacle_;
      end_reason_ = fmt::format("the route given cannot be followed: {}", why);
      return {};
    }
    if (cfg_.max_blocked_s > 0 && blocked_s_ >= cfg_.max_blocked_s) {
      state_ = NavigationState::Failed;
      end_reason_ =
          fmt::format("gave up after {:.1f} s blocked ({} replans): {}", blocked_s_, replans_, why);
      return {};
    }
    if (replans_ >= cfg_.max_replans) {
      state_ = NavigationState::Failed;
      end_reason_ = fmt::format("gave up after {} replans: {}", replans_, why);
      return {};
    }
    ++replans_;
    if (!plan(map, est) && route_.status == planning::PlanStatus::Approximate) {
      // The map holds no way on from here (the closest reachable cell is where the robot
      // stands): blocked, not done. Back off and plan again, on a map the sensors keep
      // changing, until max_blocked_s (or max_replans) says it is enough.
      end_reason_.clear();
      state_ = NavigationState::BackingOff;
      timer_s_ = 0.0;
      backoff_why_ = "no route on from here: planner status approximate";
      blocked_pos_ = est.position;
    }
    return {};
  };
  auto back_off = [&](const std::string& why) -> WheelCommand {
    state_ = NavigationState::BackingOff;
    timer_s_ = 0.0;
    backoff_why_ = why;
    blocked_pos_ = est.position;
    return {};
  };
  // Progress: farther from where it was last blocked than a back-off and replan_progress_m,
  // the blocked time starts again.
  const double backoff_m = cfg_.backoff_s * cfg_.backoff_speed_rad_s * drive_.wheel_radius_m;
  if (blocked_pos_ && distance(est.position, *blocked_pos_) > cfg_.replan_progress_m + backoff_m &&
      state_ == NavigationState::Following) {
    blocked_pos_.reset();
    blocked_s_ = 0.0;
  }
  switch (state_) {
    case NavigationState::BackingOff: {
      timer_s_ += dt;
      blocked_s_ += dt;
      if (timer_s_ < cfg_.backoff_s) return {-cfg_.backoff_speed_rad_s, -cfg_.backoff_speed_rad_s};
      return replan_or_fail(backoff_why_);
    }
    case NavigationState::Rotating: {
      const double err = route_heading_error(est);
      if (std::abs(err) <= cfg_.rotate_done_rad) {
        state_ = NavigationState::Following;
        break;
      }
      // Full speed down to half a radian, then in proportion (no overshoot at 100 Hz), at
      // least a sixth of it (the wheels' static friction).
      const double w = cfg_.rotate_wheel_speed_rad_s *
                       std::clamp(std::abs(err) / 0.5, 1.0 / 6.0, 1.0) * (err > 0 ? 1.0 : -1.0);
      return {-w, w};
    }
    case NavigationState::Waiting: {
      timer_s_ += dt;
      blocked_s_ += dt;
      const bool clear = !front_clearance || *front_clearance > cfg_.stop_distance_m;
      if (clear) {
        state_ = NavigationState::Following;
        break;
      }
      if (timer_s_ >= cfg_.wait_s) return back_off("blocked");
      return {};
    }
    default:
      break;
  }
  if (cfg_.rotate_in_place_rad > 0 && !approaching_ &&
      std::abs(route_heading_error(est)) > cfg_.rotate_in_place_rad) {
    state_ = NavigationState::Rotating;
    ++rotations_;
    return {};
  }
  control::PathFollower& f = approaching_ ? *approach_ : *follower_;
  const control::FollowOutput out = f.update({est, dt, bumper, front_clearance});
  // Something close ahead while driving forward: stop and wait (it may be another robot).
  const bool forward = out.command.left_rad_s + out.command.right_rad_s > 0.1;
  if (forward && front_clearance && *front_clearance < cfg_.stop_distance_m) {
    last_obstacle_ = est.position + est.heading() * *front_clearance;
    state_ = NavigationState::Waiting;
    timer_s_ = 0.0;
    if (!blocked_pos_) blocked_pos_ = est.position;
    return {};
  }
  switch (out.status) {
    case control::FollowStatus::Reached:
      if (approach_ && !approaching_) {
        approaching_ = true;
        approach_->set_route({est.position, goal_});
        return {};
      }
      // The route ended (an Approximate route ends short of the goal): replan from here, at
      // once if it got somewhere; if it ended where it was planned the robot is blocked: back
      // off first (replanning at every step would only burn plans).
      if (!given_route_ && distance(est.position, plan_origin_) < cfg_.replan_progress_m)
        return back_off("the route ended short of the goal");
      return replan_or_fail("the route ended short of the goal");
    case control::FollowStatus::Blocked:
      return back_off("blocked");
    case control::FollowStatus::NoRoute:
      state_ = NavigationState::Failed;
      end_reason_ = "no route";
      return {};
    case control::FollowStatus::Following:
      break;
  }
  return out.command;
}

}  // namespace swarmmap::agent

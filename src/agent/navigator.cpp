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
  planner_->plan(map, est.position, goal_, route_);
  if (goal_radius_ > 0 && route_.status != planning::PlanStatus::NoPath)
    cut_at_disc(route_, goal_, reach_radius(), kDiscInsideM);
  if (route_.waypoints.size() < 2 && !at_goal(est)) {
    state_ = NavigationState::Failed;
    end_reason_ = fmt::format("no route: planner status {}", planning::to_string(route_.status));
    return false;
  }
  follower_->set_route(route_.waypoints);
  approaching_ = false;
  state_ = NavigationState::Following;
  return true;
}

void Navigator::start(const mapping::Map& map, const Pose2& est, Vec2 goal, double goal_radius_m) {
  goal_ = goal;
  goal_radius_ = goal_radius_m;
  replans_ = 0;
  end_reason_.clear();
  if (at_goal(est)) {
    state_ = NavigationState::Reached;
    end_reason_ = "reached";
    return;
  }
  if (plan(map, est))
    first_route_ = route_;
  else
    first_route_ = route_;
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
    if (replans_ >= cfg_.max_replans) {
      state_ = NavigationState::Failed;
      end_reason_ = fmt::format("gave up after {} replans: {}", replans_, why);
      return {};
    }
    ++replans_;
    plan(map, est);
    return {};
  };
  switch (state_) {
    case NavigationState::BackingOff: {
      timer_s_ += dt;
      if (timer_s_ < cfg_.backoff_s) return {-cfg_.backoff_speed_rad_s, -cfg_.backoff_speed_rad_s};
      return replan_or_fail("blocked");
    }
    case NavigationState::Waiting: {
      timer_s_ += dt;
      const bool clear = !front_clearance || *front_clearance > cfg_.stop_distance_m;
      if (clear) {
        state_ = NavigationState::Following;
        break;
      }
      if (timer_s_ >= cfg_.wait_s) {
        state_ = NavigationState::BackingOff;
        timer_s_ = 0.0;
      }
      return {};
    }
    default:
      break;
  }
  control::PathFollower& f = approaching_ ? *approach_ : *follower_;
  const control::FollowOutput out = f.update({est, dt, bumper, front_clearance});
  // Something close ahead while driving forward: stop and wait (it may be another robot).
  const bool forward = out.command.left_rad_s + out.command.right_rad_s > 0.1;
  if (forward && front_clearance && *front_clearance < cfg_.stop_distance_m) {
    state_ = NavigationState::Waiting;
    timer_s_ = 0.0;
    return {};
  }
  switch (out.status) {
    case control::FollowStatus::Reached:
      if (approach_ && !approaching_) {
        approaching_ = true;
        approach_->set_route({est.position, goal_});
        return {};
      }
      // The route ended (an Approximate route ends short of the goal): replan from here.
      return replan_or_fail("the route ended short of the goal");
    case control::FollowStatus::Blocked:
      state_ = NavigationState::BackingOff;
      timer_s_ = 0.0;
      return {};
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

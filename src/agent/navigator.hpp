// Goes to a goal on the robot's own map: plans a route on the map (route_planning),
// follows it with a PathFollower on the estimated pose, and when the follower reports it cannot
// progress (bumper, stall) or something stands close ahead for too long, backs off, adds what it
// has sensed since, and replans from the current estimate, up to a bound. It always says why it
// ended (end_reason), never pushes on silently. Its RoutePlanner stays warm across goals and
// replans (costmap updated where the map changed, grid and planner rebuilt in place).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "agent/route_planning.hpp"
#include "control/path_follower.hpp"
#include "control/route_geometry.hpp"

namespace swarmmap::agent {

struct NavigatorConfig {
  RoutePlanningConfig planning;
  std::string controller = "lqr";    ///< thesis_pid, lqr, pure_pursuit (control/)
  bool final_pose_approach = false;  ///< hand over to the pose controller for the last 0.15 m
  /// Replans before giving up: each one follows a discovery (a wall the map lacked, a robot in the
  /// way), and a route through unmapped space may need several.
  int max_replans = 20;
  /// The goal counts as reached when the estimate is within this of the goal point (m); for a
  /// goal disc the mission passes max(radius - disc_margin, this).
  double goal_tolerance_m = 0.03;
  double disc_margin_m = 0.2;
  /// Something sensed closer than this ahead (m, from the robot centre) stops the robot; if it
  /// stays longer than wait_s the way counts as blocked (another robot may just pass).
  double stop_distance_m = 0.14;
  double wait_s = 3.0;
  double backoff_s = 0.6;  ///< reverse this long before replanning
  double backoff_speed_rad_s = 2.0;
  /// A route that ends short of the goal (an Approximate route) less than this far (m) from
  /// where it was planned made no progress: the robot is blocked, and it backs off for
  /// backoff_s before it plans again instead of replanning at once (issue 14 item 13: 18
  /// replans in 0.17 s at one spot, one per control step). A route that got farther is
  /// replanned at once, as before.
  double replan_progress_m = 0.05;
  /// Gives up after this long blocked (s): waiting behind something ahead, backing off, or
  /// on routes that made no progress, counted since the robot last got replan_progress_m away
  /// from where it was last blocked. max_replans still bounds the plans. 0 = no time bound.
  double max_blocked_s = 30.0;
  /// Cruise wheel speed limit of routes (rad/s); 0 = the thesis explorer's base wheel speed.
  double cruise_wheel_speed_rad_s = 0.0;
  /// Rotate in place first (Nav2's rotation shim): when the route `rotate_lookahead_m` ahead of
  /// the robot's projection on it lies more than this off the heading (rad), the robot turns on
  /// the spot until it is within rotate_done_rad, then the follower takes over again. A path
  /// follower left to itself meets a route behind it with a reversing arc (the LQR's control
  /// point) or a wide swing around a sharp corner, with the body's blind side first; a round
  /// robot turning on the spot sweeps nothing. 0 = off (the thesis and the default).
  double rotate_in_place_rad = 0.0;
  double rotate_done_rad = 0.15;
  double rotate_lookahead_m = 0.1;
  double rotate_wheel_speed_rad_s = 6.0;  ///< wheel speed of the turn (rad/s), slower near the end
};

enum class NavigationState { Idle, Following, Rotating, Waiting, BackingOff, Reached, Failed };
const char* to_string(NavigationState s);

class Navigator {
 public:
  Navigator(control::DriveLimits drive, NavigatorConfig config);

  /// Plans from the estimate to the goal (disc radius 0 = a point) and starts following.
  void start(const mapping::Map& map, const Pose2& estimate, Vec2 goal, double goal_radius_m = 0.0);
  /// Follows a route planned elsewhere (the frontier explorer's, on its own costmap) to a point
  /// goal, without planning. When the way ahead stays blocked, or the route ends short of the
  /// goal, it fails (end_reason says which; blocked_at() where) instead of replanning: the
  /// route's owner plans again, knowing more.
  void follow(const std::vector<Vec2>& route, const Pose2& estimate, Vec2 goal);
  /// Where the sensed obstacle that failed a followed route stood (m, map frame), if it did.
  const std::optional<Vec2>& blocked_at() const { return blocked_at_; }
  /// One control step. map: the map now (it keeps growing while driving);
  /// front_clearance_m: nearest obstacle sensed ahead (from the robot centre), if any.
  WheelCommand step(const mapping::Map& map, const Pose2& estimate, double dt_s, bool bumper,
                    std::optional<double> front_clearance_m);

  NavigationState state() const { return state_; }
  bool done() const {
    return state_ == NavigationState::Reached || state_ == NavigationState::Failed;
  }
  const std::string& end_reason() const { return end_reason_; }
  int replans() const { return replans_; }
  /// Seconds blocked (see max_blocked_s) since the robot last made progress.
  double blocked_s() const { return blocked_s_; }
  /// Turns on the spot started by rotate_in_place_rad.
  int rotations() const { return rotations_; }
  /// The route being followed (m) and the first one planned.
  const std::vector<Vec2>& route() const { return route_.waypoints; }
  const PlannedRoute& first_route() const { return first_route_; }
  const PlannedRoute& current_plan() const { return route_; }
  /// The route planner (its warm costmap and counters).
  const RoutePlanner& route_planner() const { return *planner_; }

 private:
  bool plan(const mapping::Map& map, const Pose2& estimate);
  /// Hands route_ to the follower and starts following it (plan() and follow() alike).
  void start_following();
  bool at_goal(const Pose2& estimate) const;
  /// How close to the goal point counts as there (m).
  double reach_radius() const;
  static constexpr double kDiscInsideM = 0.05;  // a cut route ends this far inside the reach
  /// The heading error to the route ahead (rad), for the rotation shim.
  double route_heading_error(const Pose2& estimate);

  control::DriveLimits drive_;
  NavigatorConfig cfg_;
  std::unique_ptr<control::PathFollower> follower_;
  std::unique_ptr<control::PathFollower> approach_;
  bool approaching_ = false;
  NavigationState state_ = NavigationState::Idle;
  Vec2 goal_;
  double goal_radius_ = 0.0;
  std::unique_ptr<RoutePlanner> planner_;  ///< warm from one replan to the next
  PlannedRoute route_, first_route_;
  int replans_ = 0;
  int rotations_ = 0;
  bool given_route_ = false;  ///< following a route from follow(): never replans
  std::optional<Vec2> blocked_at_;
  std::optional<Vec2> last_obstacle_;  ///< the obstacle ahead that stopped the robot (m)
  double timer_s_ = 0.0;
  double blocked_s_ = 0.0;
  Vec2 plan_origin_;                 ///< where the route being followed was planned (m)
  std::optional<Vec2> blocked_pos_;  ///< where the robot was last blocked (m)
  std::string backoff_why_;          ///< why the back-off under way was started
  control::RouteGeometry geometry_;  ///< the route's arc length (rotation shim only)
  double route_s_ = 0.0;             ///< the robot's projection on it (m)
  std::string end_reason_;
};

}  // namespace swarmmap::agent

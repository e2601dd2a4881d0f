// The one interface of every trajectory-following controller: given a route (waypoints in
// metres, world frame) and the robot's ESTIMATED pose each control step, produce wheel speeds,
// and say when the route is done or when the robot cannot progress (blocked, bumper pressed)
// instead of pushing on.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/pose2.hpp"
#include "core/sensor_frame.hpp"

namespace swarmmap::control {

/// What the drive can do, from the robot description (what the brain believes).
struct DriveLimits {
  double wheel_radius_m = 0.035;
  double axle_m = 0.1497;  ///< wheel separation used for kinematics (m)
  double max_wheel_speed_rad_s = 8.0;
};

/// Body velocity (v forward m/s, w yaw rate rad/s) to wheel speeds (rad/s), unsaturated.
WheelCommand unicycle_to_wheels(double v_m_s, double w_rad_s, const DriveLimits& d);
/// Scales (v, w) so that neither wheel exceeds the limit, keeping the curvature v/w: the
/// path shape is kept when the robot cannot go as fast as asked.
WheelCommand saturate_keep_curvature(double v_m_s, double w_rad_s, const DriveLimits& d);

enum class FollowStatus {
  Following,  ///< still on the way
  Reached,    ///< final waypoint (and heading, when asked) reached
  Blocked,    ///< cannot progress: bumper pressed or no motion for the stall window
  NoRoute,    ///< no route was set
};
const char* to_string(FollowStatus s);

/// Per-step input beside the pose.
struct FollowInput {
  Pose2 pose;           ///< estimated pose (m, rad)
  double dt_s = 0.003;  ///< time since the previous call
  bool bumper_pressed = false;
  /// Distance to the nearest obstacle the robot senses ahead (m), when it knows one; used by
  /// controllers that slow down near obstacles.
  std::optional<double> obstacle_distance_m;
};

struct FollowOutput {
  WheelCommand command;
  FollowStatus status = FollowStatus::Following;
  std::size_t target_index = 0;  ///< index of the waypoint being approached
};

/// Detects a stall: the controller asks for motion but the estimate does not move.
struct StallDetector {
  double window_s = 2.0;         ///< how long without progress counts as blocked
  double min_progress_m = 0.01;  ///< displacement (or 0.1 rad turn) that counts as progress
  double elapsed_s = 0.0;
  Pose2 anchor;
  bool started = false;
  /// Returns true when the last window_s of commanded motion moved less than min_progress_m.
  bool update(const Pose2& pose, double dt_s, bool commanding_motion);
  void reset() {
    started = false;
    elapsed_s = 0.0;
  }
};

class PathFollower {
 public:
  virtual ~PathFollower() = default;
  virtual std::string name() const = 0;
  /// A new route; final_yaw, when given, asks the final approach to reach that heading too.
  virtual void set_route(const std::vector<Vec2>& waypoints, std::optional<double> final_yaw = {});
  /// One control step.
  FollowOutput update(const FollowInput& in);
  const std::vector<Vec2>& route() const { return route_; }

 protected:
  /// The controller law proper: the command toward the route from the pose; sets reached when
  /// the route's end is reached. target_ is the waypoint index being approached.
  virtual WheelCommand control(const FollowInput& in, bool& reached) = 0;
  virtual void on_route_set() {}

  std::vector<Vec2> route_;
  std::optional<double> final_yaw_;
  std::size_t target_ = 0;
  StallDetector stall_;
  bool done_ = false;
};

}  // namespace swarmmap::control

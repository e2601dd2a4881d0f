// Regulated pure pursuit (Macenski, Singh, Martin, Gines 2023, "Regulated Pure Pursuit for
// Robot Path Tracking", the Nav2 controller): steer toward the route point one lookahead
// distance away (curvature k = 2 y / L^2 in the robot frame), with a lookahead that grows with
// speed, and regulate speed down on tight curvature, near obstacles and on the final approach.
// When the lookahead point lies far off the heading, rotate in place toward it first.
#pragma once

#include "control/path_follower.hpp"
#include "control/route_geometry.hpp"

namespace swarmmap::control {

struct PurePursuitParams {
  double desired_speed_m_s = 0.2;
  double lookahead_time_s = 1.0;  ///< L = v * t, clamped to [min, max]
  double min_lookahead_m = 0.08;
  double max_lookahead_m = 0.4;
  double regulated_min_radius_m = 0.3;  ///< below this turning radius, speed scales with r
  double proximity_distance_m = 0.25;   ///< obstacles closer than this slow the robot
  double proximity_gain = 1.0;
  double approach_distance_m = 0.15;  ///< slow down within this of the end
  double min_speed_m_s = 0.03;
  double rotate_to_heading_rad = 0.8;  ///< rotate in place when the target is this far off
  double rotate_speed_rad_s = 1.5;
  double max_accel_m_s2 = 0.5;
  double goal_tolerance_m = 0.02;
};

class PurePursuitFollower final : public PathFollower {
 public:
  PurePursuitFollower(DriveLimits drive, PurePursuitParams params = {});
  std::string name() const override { return "pure_pursuit"; }

 protected:
  WheelCommand control(const FollowInput& in, bool& reached) override;
  void on_route_set() override;

 private:
  DriveLimits drive_;
  PurePursuitParams p_;
  RouteGeometry geo_;
  double s_ = 0.0;  ///< progress along the route (m)
  double v_ = 0.0;  ///< last commanded speed (m/s)
};

}  // namespace swarmmap::control

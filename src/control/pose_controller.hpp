// Final approach to a pose (position and heading): the polar-coordinate law of Astolfi (1999)
// as presented by Siegwart & Nourbakhsh ("Introduction to Autonomous Mobile Robots", 3.6):
// rho = |goal - p|, alpha = bearing of the goal - heading, beta = goal heading - heading - alpha;
// v = k_rho rho, w = k_alpha alpha + k_beta beta, stable for k_rho > 0, k_beta < 0,
// k_alpha > k_rho. It drives straight to the LAST waypoint of the route (the intermediate ones
// are for the other followers); without a final heading it keeps the last segment's direction.
#pragma once

#include "control/path_follower.hpp"

namespace swarmmap::control {

struct PoseControllerParams {
  double k_rho = 1.0, k_alpha = 4.0, k_beta = -1.2;
  double max_speed_m_s = 0.2;
  double position_tolerance_m = 0.01;
  double heading_tolerance_rad = 0.05;
};

class PoseController final : public PathFollower {
 public:
  PoseController(DriveLimits drive, PoseControllerParams params = {});
  std::string name() const override { return "pose"; }

 protected:
  WheelCommand control(const FollowInput& in, bool& reached) override;

 private:
  DriveLimits drive_;
  PoseControllerParams p_;
};

}  // namespace swarmmap::control

// LQR route tracking on the feedback-linearised unicycle. The point c = p + eps (cos th, sin th)
// ahead of the axle obeys c' = u (a single integrator in the plane), since
// [v, w] = [[cos th, sin th], [-sin th / eps, cos th / eps]] u (the diffeomorphism the thesis
// cites in its LQR chapter: the unicycle itself is not controllable as a linear system).
// Discretised at dt: e+ = e + dt (u - r'), with e = c - r the error to a reference r moving
// along the route; u = r' - K e with K from the discrete Riccati equation (Eigen).
// Wheel saturation scales (v, w) keeping curvature, and the reference then advances only as
// fast as the robot actually can (so nothing winds up while saturated).
#pragma once

#include "control/path_follower.hpp"
#include "control/route_geometry.hpp"

#include <Eigen/Dense>

namespace swarmmap::control {

struct LqrParams {
  double epsilon_m = 0.05;         ///< control point ahead of the axle
  double speed_m_s = 0.15;         ///< nominal reference speed along the route
  double q = 1.0;                  ///< state weight (Q = q I)
  double r = 0.02;                 ///< input weight (R = r I)
  double control_dt_s = 0.003;     ///< discretisation step for the gain
  double max_lead_m = 0.08;        ///< the reference never runs further ahead of the robot
  double goal_tolerance_m = 0.02;  ///< axle centre within this of the end: reached
};

class LqrFollower final : public PathFollower {
 public:
  LqrFollower(DriveLimits drive, LqrParams params = {});
  std::string name() const override { return "lqr"; }
  const Eigen::Matrix2d& gain() const { return K_; }

 protected:
  WheelCommand control(const FollowInput& in, bool& reached) override;
  void on_route_set() override;

 private:
  DriveLimits drive_;
  LqrParams p_;
  Eigen::Matrix2d K_;
  RouteGeometry ref_;  ///< the route, extended by eps past its end (so the axle ends on it)
  double s_ref_ = 0.0;
};

}  // namespace swarmmap::control

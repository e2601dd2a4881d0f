// The thesis's route follower (FACTS.md section 3, "Following a route"): a PID on the heading
// error toward the current waypoint; turn in place while |error| >= 0.03 rad, otherwise drive
// with a wheel speed equal to the distance to the waypoint in cells (capped at 4 rad/s) plus
// the PID correction; the next waypoint is taken within 0.2 cell (2 cm).
#pragma once

#include "control/path_follower.hpp"

namespace swarmmap::control {

struct ThesisPidParams {
  double kp = 15.0, ki = 0.1, kd = 2.0;  ///< thesis gains (on heading error, rad)
  double turn_threshold_rad = 0.03;      ///< turn in place above this error
  double waypoint_tolerance_m = 0.02;    ///< 0.2 cell of 0.1 m
  double cell_size_m = 0.1;              ///< speed = distance in cells (rad/s)
  double max_drive_speed_rad_s = 4.0;    ///< cap on the drive wheel speed
  double max_turn_speed_rad_s = 4.0;     ///< cap on each wheel while turning
  double integral_limit = 1.0;           ///< |integral of error| bound (rad s): anti-windup
};

class ThesisPidFollower final : public PathFollower {
 public:
  ThesisPidFollower(DriveLimits drive, ThesisPidParams params = {});
  std::string name() const override { return "thesis_pid"; }

 protected:
  WheelCommand control(const FollowInput& in, bool& reached) override;
  void on_route_set() override;

 private:
  DriveLimits drive_;
  ThesisPidParams p_;
  double integral_ = 0.0;
  double prev_error_ = 0.0;
  bool have_prev_ = false;
};

}  // namespace swarmmap::control

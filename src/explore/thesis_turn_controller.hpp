// The thesis's turn in place (FACTS.md section 3): a PID on the heading error, evaluated once per
// control step without dt (as the thesis's controller loop), turned into opposite wheel speeds
//   u = kp e + ki sum(e) + kd (e - e_prev),  left = -u b / r,  right = +u b / r,
// each clamped to +-clamp (rad/s), until |e| < tolerance. b is the axle the brain believes
// (RobotDescription::odometry_axle_m), r the wheel radius. With kp 15, b/r = 4.28 and a 0.2 rad/s
// clamp the wheels saturate until |e| < 0.2 / (15 * 4.28) = 3.1 mrad, so the turn is effectively
// constant-speed down to the 3 mrad tolerance.
#pragma once

#include "core/sensor_frame.hpp"

namespace swarmmap::explore {

struct TurnGains {
  double kp = 15.0, ki = 0.001, kd = 1.0;
  double clamp_rad_s = 0.2;
  double tolerance_rad = 0.003;
};

class ThesisTurnController {
 public:
  ThesisTurnController(TurnGains gains, double axle_m, double wheel_radius_m);

  /// Starts a turn toward target_rad (resets the integral and the previous error).
  void start(double target_rad);
  /// One step at the current heading (rad). Returns the wheel command; done() tells whether the
  /// error is already below tolerance (then the command is zero).
  WheelCommand step(double heading_rad);
  bool done() const { return done_; }
  double target_rad() const { return target_; }
  double last_error_rad() const { return e_prev_; }

 private:
  TurnGains g_;
  double axle_over_r_;
  double target_ = 0.0;
  double integral_ = 0.0;
  double e_prev_ = 0.0;
  bool first_ = true;
  bool done_ = false;
};

}  // namespace swarmmap::explore

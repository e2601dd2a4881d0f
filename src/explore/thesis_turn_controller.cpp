#include "explore/thesis_turn_controller.hpp"

#include <algorithm>
#include <cmath>

#include "core/angle.hpp"
#include "core/error.hpp"

namespace swarmmap::explore {

ThesisTurnController::ThesisTurnController(TurnGains gains, double axle_m, double wheel_radius_m)
    : g_(gains) {
  if (!(axle_m > 0) || !(wheel_radius_m > 0))
    throw Error("turn controller: axle and wheel radius must be > 0 m");
  axle_over_r_ = axle_m / wheel_radius_m;
}

void ThesisTurnController::start(double target_rad) {
  target_ = wrap_angle(target_rad);
  integral_ = 0.0;
  e_prev_ = 0.0;
  first_ = true;
  done_ = false;
}

WheelCommand ThesisTurnController::step(double heading_rad) {
  const double e = angle_diff(target_, heading_rad);
  if (std::abs(e) < g_.tolerance_rad) {
    done_ = true;
    e_prev_ = e;
    return {};
  }
  if (first_) e_prev_ = e;  // no derivative kick on the first step
  first_ = false;
  integral_ += e;
  const double u = g_.kp * e + g_.ki * integral_ + g_.kd * (e - e_prev_);
  e_prev_ = e;
  const double w = std::clamp(u * axle_over_r_, -g_.clamp_rad_s, g_.clamp_rad_s);
  return {-w, w};
}

}  // namespace swarmmap::explore

// The per-step bookkeeping of an estimator driven by the wheel encoders (kinds ekf and slam):
// the step's duration from the motion inputs' times, the path length of the wheel centre, and
// the distance since the previous stop (Estimator::end_segment). Units: m, rad, s.
#pragma once

#include <array>
#include <cmath>

#include "estimation/estimator.hpp"

namespace swarmmap::estimation {

class WheelStep {
 public:
  explicit WheelStep(double wheel_radius_m) : wheel_radius_m_(wheel_radius_m) {}

  /// Starts from the encoders' current angles; the next step() has no duration.
  void reset(const std::array<double, 2>& wheel_angle_rad) {
    last_wheels_ = wheel_angle_rad;
    last_time_s_ = -1.0;
    travelled_m_ = at_stop_m_ = 0.0;
  }

  /// Takes one control step's encoders; returns its duration (s), 0 for the first after reset.
  double step(const MotionInput& m) {
    const double dt = last_time_s_ < 0 ? 0.0 : m.time_s - last_time_s_;
    last_time_s_ = m.time_s;
    const double dl = (m.wheel_angle_rad[0] - last_wheels_[0]) * wheel_radius_m_;
    const double dr = (m.wheel_angle_rad[1] - last_wheels_[1]) * wheel_radius_m_;
    last_wheels_ = m.wheel_angle_rad;
    travelled_m_ += std::abs(0.5 * (dl + dr));
    return dt;
  }

  /// The path length (m) since the previous call (Estimator::end_segment).
  double end_segment() {
    const double d = travelled_m_ - at_stop_m_;
    at_stop_m_ = travelled_m_;
    return d;
  }

  double travelled_m() const { return travelled_m_; }

 private:
  double wheel_radius_m_;
  std::array<double, 2> last_wheels_{0.0, 0.0};
  double last_time_s_ = -1.0;
  double travelled_m_ = 0.0;  // path length of the wheel centre so far
  double at_stop_m_ = 0.0;    // path length at the previous stop
};

}  // namespace swarmmap::estimation

// A yaw-rate gyro (GyroSpec): the reading of a step is the body's true yaw change over the
// step divided by dt (what a gyro sampled much faster than the control step and averaged over
// it reports; the LSM6DS33 runs at up to 1.66 kHz), plus a bias that random-walks, plus white
// noise of sigma N / sqrt(dt), then clipped to the full scale and rounded to the resolution.
#pragma once

#include <algorithm>
#include <cmath>

#include "core/rng.hpp"
#include "core/robot_description.hpp"

namespace swarmmap::sim {

class Gyro {
 public:
  Gyro() = default;
  /// Draws the start bias from the gyro's own stream.
  Gyro(const GyroSpec& spec, Rng rng) : spec_(spec), rng_(rng) {
    bias_rad_s_ = spec.bias_sigma_rad_s > 0 ? spec.bias_sigma_rad_s * rng_.normal() : 0.0;
  }

  /// One reading for a true yaw rate (rad/s) averaged over a step of dt_s; advances the bias.
  double read(double true_rate_rad_s, double dt_s) {
    if (spec_.bias_drift_rad_s_sqrt_s > 0)
      bias_rad_s_ += spec_.bias_drift_rad_s_sqrt_s * std::sqrt(dt_s) * rng_.normal();
    double v = true_rate_rad_s + bias_rad_s_;
    if (spec_.noise_density_rad_s_sqrt_hz > 0)
      v += spec_.noise_density_rad_s_sqrt_hz / std::sqrt(dt_s) * rng_.normal();
    if (spec_.range_rad_s > 0) v = std::clamp(v, -spec_.range_rad_s, spec_.range_rad_s);
    if (spec_.resolution_rad_s > 0)
      v = std::round(v / spec_.resolution_rad_s) * spec_.resolution_rad_s;
    return v;
  }
  /// The current bias (rad/s): ground truth, for tests and evaluation only.
  double bias_rad_s() const { return bias_rad_s_; }
  const Rng& rng() const { return rng_; }

 private:
  GyroSpec spec_;
  Rng rng_;
  double bias_rad_s_ = 0.0;
};

}  // namespace swarmmap::sim

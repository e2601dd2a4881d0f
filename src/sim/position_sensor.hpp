// Webots PositionSensor on a wheel (the encoder): Gaussian noise sigma (rad) added to the true
// angle, then rounded to the resolution. A count-based encoder with N counts per wheel turn has
// resolution 2 pi / N (Pololu 3pi+ Standard 30:1: 12 counts per motor turn x 29.86 = 358.3).
#pragma once

#include <cmath>

#include "core/angle.hpp"
#include "core/rng.hpp"
#include "core/robot_description.hpp"

namespace swarmmap::sim {

/// Quantum of an encoder (rad); 0 = exact.
inline double encoder_resolution_rad(const EncoderSpec& e) {
  if (e.counts_per_wheel_turn > 0) return kTwoPi / e.counts_per_wheel_turn;
  return e.resolution_rad > 0 ? e.resolution_rad : 0.0;
}

/// One encoder sample of a wheel at true angle (rad).
inline double read_position_sensor(double angle_rad, const EncoderSpec& e, Rng& rng) {
  double v = angle_rad;
  if (e.noise_rad > 0) v += e.noise_rad * rng.normal();
  const double q = encoder_resolution_rad(e);
  if (q > 0) v = std::round(v / q) * q;
  return v;
}

}  // namespace swarmmap::sim

// Webots GPS, for evaluation only (never in a SensorFrame): the true position with Gaussian
// `accuracy` sigma (m) added to each coordinate.
#pragma once

#include "core/rng.hpp"
#include "core/robot_description.hpp"
#include "core/vec2.hpp"

namespace swarmmap::sim {

/// One GPS sample at true position p (m).
inline Vec2 read_gps(Vec2 p, const GpsSpec& g, Rng& rng) {
  if (g.accuracy_m <= 0) return p;
  const double dx = g.accuracy_m * rng.normal();
  const double dy = g.accuracy_m * rng.normal();
  return {p.x + dx, p.y + dy};
}

}  // namespace swarmmap::sim

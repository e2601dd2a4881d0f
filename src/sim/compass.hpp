// Webots Compass: the direction of north (world +y) in the sensor frame. Mounted level with
// the body frame (x forward, y left, z up), a robot at yaw psi sees north at
// (sin psi, cos psi, 0), so heading = atan2(c[0], c[1]) as the thesis controllers compute it
// (thesis eq. 14). Noise: Gaussian sigma added to each component.
#pragma once

#include <array>
#include <cmath>

#include "core/rng.hpp"
#include "core/robot_description.hpp"

namespace swarmmap::sim {

/// One compass sample for a robot whose yaw has the given sine and cosine.
inline std::array<double, 3> read_compass(double sin_yaw, double cos_yaw, const CompassSpec& c,
                                          Rng& rng) {
  std::array<double, 3> v{sin_yaw, cos_yaw, 0.0};
  if (c.noise > 0)
    for (double& x : v) x += c.noise * rng.normal();
  return v;
}

}  // namespace swarmmap::sim

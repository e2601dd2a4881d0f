// Heading from a compass reading. The compass gives the direction of north (world +y) in the
// body frame (x forward, y left). For a robot at yaw psi that vector is (sin psi, cos psi, 0), so
// psi = atan2(c[0], c[1]): the thesis's equation (14), rot_z = atan(c[0] / c[1]), written with
// atan2 so every quadrant is right. Yaw in rad, counter-clockwise from world +x, in (-pi, pi].
#pragma once

#include <array>
#include <cmath>

namespace swarmmap::estimation {

inline double heading_from_compass(const std::array<double, 3>& north_in_body) {
  return std::atan2(north_in_body[0], north_in_body[1]);
}

}  // namespace swarmmap::estimation

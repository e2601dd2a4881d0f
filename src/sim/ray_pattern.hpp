// Where a DistanceSensor's rays point and how much each counts. Webots spreads numberOfRays
// over a 3D cone of angle `aperture` with fixed patterns for 1-10 rays; in a 2D world every
// ray lies in the horizontal plane, so here the rays are spread evenly over the aperture:
// one ray on the axis, n >= 2 rays at t_i = -aperture/2 + i * aperture/(n-1). Each ray's weight
// is Webots' exp(-(t_i / (aperture * gaussianWidth))^2), normalised to sum 1.
#pragma once

#include <vector>

namespace swarmmap::sim {

struct RayPattern {
  std::vector<double> angle_rad;  ///< off the sensor axis, counter-clockwise positive
  std::vector<double> weight;     ///< normalised, sums to 1
};

/// The pattern of a sensor; rays >= 1, aperture_rad >= 0, gaussian_width > 0.
RayPattern make_ray_pattern(int number_of_rays, double aperture_rad, double gaussian_width);

}  // namespace swarmmap::sim

#include "sim/ray_pattern.hpp"

#include <cmath>

namespace swarmmap::sim {

RayPattern make_ray_pattern(int n, double aperture, double gaussian_width) {
  RayPattern p;
  if (n <= 1) {
    p.angle_rad = {0.0};
    p.weight = {1.0};
    return p;
  }
  p.angle_rad.resize(n);
  p.weight.resize(n);
  const double width = aperture * gaussian_width;
  double sum = 0.0;
  for (int i = 0; i < n; ++i) {
    const double t = -aperture / 2 + aperture * i / (n - 1);
    p.angle_rad[i] = t;
    const double w = width > 0.0 ? std::exp(-(t / width) * (t / width)) : 1.0;
    p.weight[i] = w;
    sum += w;
  }
  for (double& w : p.weight) w /= sum;
  return p;
}

}  // namespace swarmmap::sim

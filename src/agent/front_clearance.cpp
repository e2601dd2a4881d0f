#include "agent/front_clearance.hpp"

#include <cmath>

namespace swarmmap::agent {

FrontClearance::FrontClearance(const RobotDescription& d, double half_width_m,
                               const mapping::ObstaclePointConfig& points)
    : half_width_(half_width_m) {
  for (std::size_t i = 0; i < d.distance_sensors.size(); ++i) {
    const DistanceSensorSpec& s = d.distance_sensors[i];
    // Forward-looking: the ray axis within 60 deg of the heading.
    if (std::cos(s.mount.yaw) < 0.5) continue;
    sensors_.push_back({static_cast<int>(i), s.mount, mapping::DistanceSensorModel(s),
                        mapping::point_nothing_seen_margin_m(s, points)});
  }
}

std::optional<double> FrontClearance::operator()(const SensorFrame& frame) const {
  std::optional<double> best;
  for (const Sensor& s : sensors_) {
    if (s.index >= static_cast<int>(frame.distance_values.size())) continue;
    const double v = frame.distance_values[s.index];
    if (s.model.nothing_seen(v, s.nothing_seen_margin_m)) continue;
    const double r = s.model.distance_m(v);
    const Vec2 hit = s.mount.position + Vec2{std::cos(s.mount.yaw), std::sin(s.mount.yaw)} * r;
    if (std::abs(hit.y) > half_width_ || hit.x <= 0) continue;
    if (!best || hit.x < *best) best = hit.x;
  }
  return best;
}

}  // namespace swarmmap::agent

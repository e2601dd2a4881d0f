#include "mapping/obstacle_points.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "mapping/inverse_sensor_model.hpp"

namespace swarmmap::mapping {

std::vector<int> sensor_subset(const std::string& name) {
  if (name == "ds0") return {0};
  if (name == "ds024") return {0, 2, 4};
  if (name == "ds015") return {0, 1, 5};
  if (name == "front5") return {0, 1, 2, 4, 5};
  if (name == "all") return {};
  throw Error("unknown sensor subset '" + name + "' (expected ds0, ds024, ds015, front5 or all)");
}

double point_nothing_seen_margin_m(const DistanceSensorSpec& spec,
                                   const ObstaclePointConfig& config) {
  const bool mean_reading =
      spec.type == DistanceSensorType::Generic || spec.type == DistanceSensorType::InfraRed;
  return mean_reading ? std::max(config.nothing_seen_margin_m,
                                 mapping::nothing_seen_margin_m(spec, config.nothing_seen_sigmas))
                      : config.nothing_seen_margin_m;
}

ObstaclePointExtractor::ObstaclePointExtractor(const RobotDescription& description,
                                               ObstaclePointConfig config)
    : config_(std::move(config)) {
  const int n = static_cast<int>(description.distance_sensors.size());
  for (const auto& spec : description.distance_sensors) {
    models_.emplace_back(spec);
    angles_rad_.push_back(spec.mount.yaw);
  }
  if (config_.sensors.empty()) {
    for (int k = 0; k < n; ++k) selected_.push_back(k);
  } else {
    for (int k : config_.sensors) {
      if (k < 0 || k >= n)
        throw Error("obstacle points: sensor index " + std::to_string(k) + " but the robot has " +
                    std::to_string(n) + " distance sensors");
      selected_.push_back(k);
    }
  }
  correction_m_ =
      std::isnan(config_.correction_m) ? description.point_correction_m : config_.correction_m;
  for (const auto& spec : description.distance_sensors)
    rings_m_.push_back(std::isnan(config_.ring_radius_m) ? spec.mount.position.norm()
                                                         : config_.ring_radius_m);
  if (config_.ring_radius_m < 0 || correction_m_ < 0 || config_.nothing_seen_margin_m < 0 ||
      !(config_.nothing_seen_sigmas >= 0))
    throw Error("obstacle points: ring radius, correction, margin and sigmas must be >= 0");
  for (const auto& spec : description.distance_sensors)
    margins_m_.push_back(point_nothing_seen_margin_m(spec, config_));
}

double ObstaclePointExtractor::centre_distance_m(int k, double value) const {
  return models_[k].distance_m(value) + rings_m_[k] - correction_m_;
}

int ObstaclePointExtractor::append(const Pose2& pose, const std::vector<double>& values,
                                   std::vector<Vec2>& out) const {
  int added = 0;
  for (int k : selected_) {
    if (k >= static_cast<int>(values.size())) continue;
    const double v = values[k];
    if (!std::isfinite(v)) continue;
    if (config_.skip_nothing_seen && models_[k].nothing_seen(v, margins_m_[k])) continue;
    const double d = centre_distance_m(k, v);
    const double a = pose.yaw + angles_rad_[k];
    out.emplace_back(pose.x() + d * std::cos(a), pose.y() + d * std::sin(a));
    ++added;
  }
  return added;
}

}  // namespace swarmmap::mapping

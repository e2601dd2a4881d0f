#include "sim/distance_sensor.hpp"

#include <cmath>
#include <limits>

#include "sim/lookup_table.hpp"

namespace swarmmap::sim {

// Running sums over the rays, so measuring allocates nothing.
struct DistanceSensor::Accumulator {
  double weighted_distance = 0.0;
  double weighted_reflectance = 0.0;
  bool any_hit = false;
  double nearest = std::numeric_limits<double>::infinity();
  Vec2 nearest_point;
  bool echo = false;  // sonar: some ray qualified
  double echo_distance = std::numeric_limits<double>::infinity();
  Vec2 echo_point;

  void add(const RaySample& r, double weight, double max_range) {
    weighted_distance += weight * (r.hit ? r.distance_m : max_range);
    weighted_reflectance += weight * (r.hit ? r.reflectance : 1.0);
    if (!r.hit) return;
    any_hit = true;
    if (r.distance_m < nearest) {
      nearest = r.distance_m;
      nearest_point = r.point;
    }
    if (r.incidence_rad < kSonarMaxIncidenceRad && r.distance_m < echo_distance) {
      echo = true;
      echo_distance = r.distance_m;
      echo_point = r.point;
    }
  }
};

DistanceSensor::DistanceSensor(const DistanceSensorSpec& spec)
    : spec_(spec),
      pattern_(make_ray_pattern(spec.type == DistanceSensorType::Laser ? 1 : spec.number_of_rays,
                                spec.aperture_rad, spec.gaussian_width)),
      max_range_m_(spec.max_range_m()) {}

DistanceReading DistanceSensor::measure(const Pose2& robot_pose, const RayCaster& caster, int self,
                                        Rng& rng) const {
  const Pose2 sensor = robot_pose.compose(spec_.mount);
  Accumulator acc;
  RayHit hit;
  for (std::size_t i = 0; i < pattern_.angle_rad.size(); ++i) {
    const Vec2 dir = Vec2::from_angle(sensor.yaw + pattern_.angle_rad[i]);
    RaySample s;
    if (caster.cast(sensor.position, dir, max_range_m_, spec_.height_m, self, hit)) {
      s.hit = true;
      s.distance_m = hit.distance_m;
      s.incidence_rad = std::acos(std::min(1.0, std::abs(dir.dot(hit.normal))));
      s.reflectance = hit.reflectance;
      s.point = hit.point;
    }
    acc.add(s, pattern_.weight[i], max_range_m_);
  }
  return finish(acc, rng);
}

DistanceReading DistanceSensor::evaluate(std::span<const RaySample> rays, Rng& rng) const {
  Accumulator acc;
  for (std::size_t i = 0; i < rays.size() && i < pattern_.weight.size(); ++i)
    acc.add(rays[i], pattern_.weight[i], max_range_m_);
  return finish(acc, rng);
}

DistanceReading DistanceSensor::finish(const Accumulator& acc, Rng& rng) const {
  const auto& table = spec_.lookup_table;
  DistanceReading out;
  double d = max_range_m_;
  switch (spec_.type) {
    case DistanceSensorType::Generic:
    case DistanceSensorType::InfraRed:
      d = acc.weighted_distance;
      out.value = lookup_value(table, d);
      if (spec_.type == DistanceSensorType::InfraRed) {
        const double far = table.empty() ? 0.0 : table.back().value;
        out.value = far + (out.value - far) * acc.weighted_reflectance;
      }
      if (acc.any_hit) {
        out.distance_m = d;
        out.hit_point = acc.nearest_point;
      }
      break;
    case DistanceSensorType::Sonar:
      if (acc.echo) {
        d = acc.echo_distance;
        out.value = lookup_value(table, d);
        out.distance_m = d;
        out.hit_point = acc.echo_point;
      } else {
        out.value = table.empty() ? 0.0 : table.back().value;
      }
      break;
    case DistanceSensorType::Laser:
      if (acc.any_hit) {
        d = acc.nearest;
        out.distance_m = d;
        out.hit_point = acc.nearest_point;
      }
      out.value = lookup_value(table, d);
      break;
  }
  const double sigma = lookup_noise(table, d);
  if (sigma > 0.0) out.value *= 1.0 + sigma * rng.normal();
  if (spec_.resolution > 0.0) out.value = std::round(out.value / spec_.resolution) * spec_.resolution;
  return out;
}

}  // namespace swarmmap::sim

#include "sim/distance_sensor.hpp"

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

#include "sim/lookup_table.hpp"

namespace swarmmap::sim {

// The sonar rule is acos(c) < kSonarMaxIncidenceRad for c = |cos(incidence)| in [0, 1]. acos is
// decreasing, so the rule is c >= the least double in [0, 1] whose acos is below the limit;
// that double is found once by bisection over the doubles' bit patterns (ordered like the
// values for non-negative doubles), with std::acos itself, so the comparison gives the same
// answer as calling acos on every ray (glibc's acos is correctly rounded, hence monotone) at a
// fraction of the cost: acos was an eighth of a sonar run's time.
double sonar_echo_min_cosine() {
  static const double threshold = [] {
    std::uint64_t lo = std::bit_cast<std::uint64_t>(0.0);  // acos(0) = pi/2: not below
    std::uint64_t hi = std::bit_cast<std::uint64_t>(1.0);  // acos(1) = 0: below
    while (hi - lo > 1) {
      const std::uint64_t mid = lo + (hi - lo) / 2;
      if (std::acos(std::bit_cast<double>(mid)) < kSonarMaxIncidenceRad)
        hi = mid;
      else
        lo = mid;
    }
    return std::bit_cast<double>(hi);
  }();
  return threshold;
}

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
    add(r, weight, max_range, r.incidence_rad < kSonarMaxIncidenceRad);
  }
  /// echo_ok: the ray meets the sonar rule (its incidence is below kSonarMaxIncidenceRad).
  void add(const RaySample& r, double weight, double max_range, bool echo_ok) {
    weighted_distance += weight * (r.hit ? r.distance_m : max_range);
    weighted_reflectance += weight * (r.hit ? r.reflectance : 1.0);
    if (!r.hit) return;
    any_hit = true;
    if (r.distance_m < nearest) {
      nearest = r.distance_m;
      nearest_point = r.point;
    }
    if (echo_ok && r.distance_m < echo_distance) {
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
      max_range_m_(spec.max_range_m()) {
  for (double a : pattern_.angle_rad) body_dirs_.push_back(Vec2::from_angle(spec.mount.yaw + a));
  for (const LookupRow& r : spec.lookup_table) noisy_ = noisy_ || r.noise > 0;
}

DistanceReading DistanceSensor::measure(const Pose2& robot_pose, const RayCaster& caster, int self,
                                        Rng& rng) const {
  return measure(robot_pose.position, std::cos(robot_pose.yaw), std::sin(robot_pose.yaw), caster,
                 self, rng);
}

DistanceReading DistanceSensor::measure(const Vec2& p, double c, double s, const RayCaster& caster,
                                        int self, Rng& rng) const {
  auto rotate = [c, s](Vec2 v) { return Vec2{c * v.x - s * v.y, s * v.x + c * v.y}; };
  const Vec2 origin = p + rotate(spec_.mount.position);
  RayHit hit;
  // Every path returns `out`, so it is built in the caller's slot (no copy of the optionals
  // through the stack).
  DistanceReading out;
  if (spec_.type == DistanceSensorType::Laser) {
    // One ray on the axis (the pattern of a laser): the nearest hit is the reading, so the
    // weighted sums and the sonar echo of the general path are not needed.
    double d = max_range_m_;
    if (caster.cast(origin, rotate(body_dirs_[0]), max_range_m_, spec_.height_m, self, hit)) {
      d = hit.distance_m;
      out.distance_m = d;
      out.hit_point = hit.point;
    }
    out.value = lookup_value(spec_.lookup_table, d);
    if (out.distance_m) apply_noise_and_resolution(out.value, d, rng);  // nothing seen: exact
    return out;
  }
  Accumulator acc;
  const double echo_min_cosine = sonar_echo_min_cosine();
  for (std::size_t i = 0; i < body_dirs_.size(); ++i) {
    const Vec2 dir = rotate(body_dirs_[i]);
    RaySample r;
    bool echo_ok = true;  // as the incidence 0 the other types leave in a RaySample
    if (caster.cast(origin, dir, max_range_m_, spec_.height_m, self, hit)) {
      r.hit = true;
      r.distance_m = hit.distance_m;
      // Only the sonar rule needs the incidence, and only as "below the limit": the cosine
      // against its threshold (r.incidence_rad is not read on this path).
      if (spec_.type == DistanceSensorType::Sonar)
        echo_ok = std::min(1.0, std::abs(dir.dot(hit.normal))) >= echo_min_cosine;
      r.reflectance = hit.reflectance;
      r.point = hit.point;
    }
    acc.add(r, pattern_.weight[i], max_range_m_, echo_ok);
  }
  out = finish(acc, rng);
  return out;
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
        // Lost echo: the table's no-echo value as it is, no noise, no rounding (as Webots
        // returns it), so two lost echoes compare equal and the mapper sees exactly "nothing".
        out.value = table.empty() ? 0.0 : table.back().value;
        return out;
      }
      break;
    case DistanceSensorType::Laser:
      if (acc.any_hit) {
        d = acc.nearest;
        out.distance_m = d;
        out.hit_point = acc.nearest_point;
      }
      out.value = lookup_value(table, d);
      if (!acc.any_hit) return out;  // nothing seen: the table's far value, exact
      break;
  }
  apply_noise_and_resolution(out.value, d, rng);
  return out;
}

void DistanceSensor::apply_noise_and_resolution(double& value, double d, Rng& rng) const {
  if (noisy_) {
    const double sigma = lookup_noise(spec_.lookup_table, d);
    if (sigma > 0.0) value *= 1.0 + sigma * rng.normal();
  }
  if (spec_.resolution > 0.0) value = std::round(value / spec_.resolution) * spec_.resolution;
}

}  // namespace swarmmap::sim

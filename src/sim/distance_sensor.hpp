// A Webots DistanceSensor in a 2D world (Webots reference manual, DistanceSensor; FACTS.md s. 6).
// Per ray: the distance to the nearest surface at least as tall as the sensor, or nothing.
// Then by type:
//  - generic: d = sum_i w_i d_i (a ray that hits nothing counts the table's largest distance),
//    value = table(d);
//  - infra-red: as generic, with the response above the table's far value scaled by the rays'
//    weighted surface reflectance rho: value = v_far + (table(d) - v_far) * rho (dark surfaces
//    look farther; for the usual tables with v_far = 0 this is table(d) * rho);
//  - sonar: the nearest ray whose incidence angle on the surface is below 22.5 deg (pi/8) gives
//    d; when no ray qualifies the echo is lost and the value is the table's last value;
//  - laser: exactly one ray on the axis, value = table(nearest hit).
// Noise is multiplicative, value * (1 + sigma(d) N(0,1)) with sigma interpolated from the
// table, then the value is rounded to `resolution` when that is > 0. A sonar's lost echo and a
// laser that sees nothing return the table's far value exactly (no noise, no rounding): the
// "nothing seen" value stays one value, so ties between two lost echoes are ties and the
// mapping's nothing-seen test always recognises it. (Generic and infra-red sensors average
// their rays and keep the noise at the far end as before.)
#pragma once

#include <optional>
#include <span>
#include <vector>

#include "core/pose2.hpp"
#include "core/rng.hpp"
#include "core/robot_description.hpp"
#include "sim/ray_caster.hpp"
#include "sim/ray_pattern.hpp"

namespace swarmmap::sim {

/// Webots' sonar echo limit: rays hitting a surface more obliquely than this are lost.
inline constexpr double kSonarMaxIncidenceRad = 0.39269908169872414;  // pi / 8

/// The least |cos(incidence)| in [0, 1] whose std::acos is below kSonarMaxIncidenceRad: a ray
/// meets the sonar rule exactly when its |cos| is at least this (found once, with std::acos).
double sonar_echo_min_cosine();

/// What a device measured, with the geometry behind it (for probe, tests and evaluation).
struct DistanceReading {
  double value = 0.0;                ///< the Webots value (sensor units)
  std::optional<double> distance_m;  ///< distance behind the value (m); none = nothing seen
  std::optional<Vec2> hit_point;     ///< world point of the nearest contributing ray hit
};

/// One ray's result, as the caster found it.
struct RaySample {
  bool hit = false;
  double distance_m = 0.0;     ///< from the sensor (m), when hit
  double incidence_rad = 0.0;  ///< angle between the ray and the surface normal, when hit
  double reflectance = 1.0;
  Vec2 point;  ///< world hit point
};

class DistanceSensor {
 public:
  explicit DistanceSensor(const DistanceSensorSpec& spec);

  const DistanceSensorSpec& spec() const { return spec_; }
  const RayPattern& pattern() const { return pattern_; }

  /// Casts the rays from the sensor mounted on a robot at robot_pose and returns the reading.
  /// self: the robot's own index (its disc is not seen). Draws noise from rng.
  DistanceReading measure(const Pose2& robot_pose, const RayCaster& caster, int self,
                          Rng& rng) const;
  /// The same with the robot's heading given as its cosine and sine (one sincos per robot).
  DistanceReading measure(const Vec2& robot_position, double cos_yaw, double sin_yaw,
                          const RayCaster& caster, int self, Rng& rng) const;
  /// The reading for given ray results (one per ray of pattern(), in order).
  DistanceReading evaluate(std::span<const RaySample> rays, Rng& rng) const;

 private:
  struct Accumulator;
  DistanceReading finish(const Accumulator& acc, Rng& rng) const;
  /// Multiplicative noise at distance d (m), then rounding to the resolution.
  void apply_noise_and_resolution(double& value, double d, Rng& rng) const;
  DistanceSensorSpec spec_;
  RayPattern pattern_;
  std::vector<Vec2> body_dirs_;  ///< each ray's unit direction in the body frame
  double max_range_m_ = 0.0;
  bool noisy_ = false;  ///< some table row has noise > 0
};

}  // namespace swarmmap::sim

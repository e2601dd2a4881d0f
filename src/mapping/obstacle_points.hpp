// Obstacle points from distance readings, the thesis's only map (FACTS.md 1.4): a reading d of
// sensor k at the estimated pose (x, y, phi) puts a point at
//   (x + d cos(phi + a_k), y + d sin(phi + a_k)),
// a_k being the sensor's mount yaw (0, -45, -90, 180, +90, +45 deg for ds_0..ds_5 on prototype 2).
// d is measured from the robot centre: the sensor's own distance plus the ring radius (the
// controllers add 8 cm), minus the thesis's 4 cm correction. Both default to the robot's profile
// (issue 14 item 11): the ring radius is each sensor's mount distance from the centre, the
// correction the profile's `point_correction_m` (0.04 on the thesis profiles, 0 elsewhere, so
// that a point lies on the surface it came from). Readings at the far end of the table
// (199 cm and more on the 2 m table) mean "nothing seen" and give no point.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "core/pose2.hpp"
#include "core/robot_description.hpp"
#include "mapping/distance_sensor_model.hpp"

namespace swarmmap::mapping {

struct ObstaclePointConfig {
  /// Added to each sensor distance (m); NaN (unset) = each sensor's own mount distance from the
  /// robot centre (0.08 on the thesis robot).
  double ring_radius_m = std::numeric_limits<double>::quiet_NaN();
  /// Subtracted from each distance (m); NaN (unset) = the profile's point_correction_m (the
  /// thesis profiles: 4 cm; others 0).
  double correction_m = std::numeric_limits<double>::quiet_NaN();
  bool skip_nothing_seen = true;        ///< the 199 cm rule
  double nothing_seen_margin_m = 0.01;  ///< "nothing seen" = distance >= table max - margin (m)
  /// A generic or infra-red sensor (the VL53L0X class: its "nothing there" is the table's far
  /// value with the table's noise on it) uses at least this many sigma of its table's noise at
  /// the far end, plus one value quantum (mapping::nothing_seen_margin_m; issue 14 item 10): the
  /// VL53L0X's 2 m at 5 % gives 0.301 m, where 0.01 m turned about half of its "nothing there"
  /// readings into points. Lasers and sonars keep nothing_seen_margin_m (the thesis's rule).
  double nothing_seen_sigmas = 3.0;
  /// Indices of the sensors that make points (empty = every sensor).
  std::vector<int> sensors;
};

/// The "nothing seen" margin (m) of one sensor under config's rule: nothing_seen_margin_m for
/// lasers and sonars, at least nothing_seen_sigmas of the table's noise (plus a quantum) for
/// generic and infra-red sensors. The point map uses it, and so does whatever else must tell a
/// reading from "nothing there" as the map does (agent::FrontClearance).
double point_nothing_seen_margin_m(const DistanceSensorSpec& spec,
                                   const ObstaclePointConfig& config);

/// The thesis's sensor subsets by name: "ds0" -> {0}, "ds024" -> {0,2,4}, "ds015" -> {0,1,5},
/// "front5" -> {0,1,2,4,5}, "all" -> {} (every sensor). An Error for any other name.
std::vector<int> sensor_subset(const std::string& name);

class ObstaclePointExtractor {
 public:
  /// Errors when a selected sensor index does not exist or a lookup table cannot be inverted.
  ObstaclePointExtractor(const RobotDescription& description, ObstaclePointConfig config);

  /// Appends the points (m, in the frame of `pose`) of one set of readings (Webots values in the
  /// description's sensor order). Returns how many were appended.
  int append(const Pose2& pose, const std::vector<double>& values, std::vector<Vec2>& out) const;

  /// The "nothing seen" margin of sensor k (m).
  double nothing_seen_margin_m(int k) const { return margins_m_[k]; }
  /// The distance (m) from the robot centre used for sensor k's value (before the skip rule).
  double centre_distance_m(int k, double value) const;

  const ObstaclePointConfig& config() const { return config_; }
  /// The ring radius and correction used for sensor k (m), the profile's where unset.
  double ring_radius_m(int k) const { return rings_m_[k]; }
  double correction_m() const { return correction_m_; }

 private:
  ObstaclePointConfig config_;
  std::vector<int> selected_;
  std::vector<DistanceSensorModel> models_;
  std::vector<double> angles_rad_;
  std::vector<double> margins_m_;  ///< per sensor, see nothing_seen_sigmas
  std::vector<double> rings_m_;    ///< per sensor, see ObstaclePointConfig::ring_radius_m
  double correction_m_ = 0.0;
};

}  // namespace swarmmap::mapping

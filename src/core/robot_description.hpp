// What a robot is: body, wheels and devices, as a robot profile (profiles/*.yaml) or a Webots
// Robot node describes it. Plain data shared by the simulator (which builds devices from it) and
// the brain (which needs sensor mounting and lookup tables to interpret readings). Units: m, rad,
// s; device poses are in the robot body frame (x forward, y left, REP-103).
#pragma once

#include <string>
#include <vector>

#include "core/pose2.hpp"

namespace swarmmap {

/// One row of a Webots lookupTable: distance (m) -> value (sensor units), relative noise sigma.
struct LookupRow {
  double distance_m = 0.0;
  double value = 0.0;
  double noise = 0.0;  ///< relative sigma: value * (1 + noise * N(0,1))
  bool operator==(const LookupRow&) const = default;
};

enum class DistanceSensorType { Generic, InfraRed, Sonar, Laser };

/// The Webots name of a sensor type ("generic", "infra-red", "sonar", "laser").
constexpr const char* to_string(DistanceSensorType t) {
  switch (t) {
    case DistanceSensorType::Generic:
      return "generic";
    case DistanceSensorType::InfraRed:
      return "infra-red";
    case DistanceSensorType::Sonar:
      return "sonar";
    case DistanceSensorType::Laser:
      return "laser";
  }
  return "generic";
}

struct DistanceSensorSpec {
  std::string name;       ///< "ds_0"
  Pose2 mount;            ///< pose in the body frame (m, rad); yaw = ray axis
  double height_m = 0.0;  ///< above the floor (objects lower than this are not seen)
  std::vector<LookupRow> lookup_table{{0.0, 0.0, 0.0}, {0.1, 1000.0, 0.0}};  ///< Webots default
  DistanceSensorType type = DistanceSensorType::Generic;
  int number_of_rays = 1;
  double aperture_rad = 1.5708;  ///< cone angle
  double gaussian_width = 1.0;
  double resolution = -1.0;        ///< value quantum; <= 0 means none
  double sampling_period_s = 0.0;  ///< 0: every simulation step
  /// Largest distance of the table (m): beyond it the sensor sees nothing.
  double max_range_m() const { return lookup_table.empty() ? 0.0 : lookup_table.back().distance_m; }
};

struct LidarSpec {
  std::string name = "lidar";
  Pose2 mount;
  double height_m = 0.1;
  double min_range_m = 0.15;
  double max_range_m = 12.0;      ///< RPLidar A1: 12 m
  double rate_hz = 5.5;           ///< scan frequency
  int points_per_scan = 1450;     ///< RPLidar A1: about 1450 points per turn at 5.5 Hz
  double range_noise_m = 0.005;   ///< sigma of additive range noise (m)
  double range_noise_rel = 0.01;  ///< sigma relative to range
};

struct EncoderSpec {
  double noise_rad = 0.0;            ///< Webots PositionSensor noise sigma (rad)
  double resolution_rad = 0.0;       ///< quantum (rad); 0 = exact
  double counts_per_wheel_turn = 0;  ///< for real profiles (0 = not count-based)
  double sampling_period_s = 0.0;
};

struct CompassSpec {
  bool present = true;
  double noise = 0.0;  ///< sigma added to each vector component
  double sampling_period_s = 0.0;
};

struct GpsSpec {
  bool present = true;
  double accuracy_m = 0.0;  ///< sigma of each coordinate (m); evaluation only
  double sampling_period_s = 0.0;
};

struct BumperSpec {
  bool present = false;
  double arc_rad = 1.5708;  ///< total front arc covered, split in left and right halves
};

struct RobotDescription {
  std::string name;              ///< profile name ("thesis-webots")
  double body_radius_m = 0.075;  ///< collision disc radius
  double mass_kg = 0.3;
  double wheel_radius_m = 0.035;
  double axle_length_m = 0.14;      ///< distance between wheel contact points (m)
  double odometry_axle_m = 0.1497;  ///< the axle the brain believes (thesis value differs)
  double max_wheel_speed_rad_s = 10.0;
  double max_wheel_accel_rad_s2 = 200.0;
  std::vector<DistanceSensorSpec> distance_sensors;
  std::vector<LidarSpec> lidars;
  EncoderSpec encoders;
  CompassSpec compass;
  GpsSpec gps;
  BumperSpec bumper;
};

}  // namespace swarmmap

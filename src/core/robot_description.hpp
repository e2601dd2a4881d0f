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
  bool operator==(const DistanceSensorSpec&) const = default;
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
  bool operator==(const LidarSpec&) const = default;
};

struct EncoderSpec {
  double noise_rad = 0.0;            ///< Webots PositionSensor noise sigma (rad)
  double resolution_rad = 0.0;       ///< quantum (rad); 0 = exact
  double counts_per_wheel_turn = 0;  ///< for real profiles (0 = not count-based)
  double sampling_period_s = 0.0;
  bool operator==(const EncoderSpec&) const = default;
};

struct CompassSpec {
  bool present = true;
  double noise = 0.0;  ///< sigma added to each vector component
  double sampling_period_s = 0.0;
  bool operator==(const CompassSpec&) const = default;
};

struct GpsSpec {
  bool present = true;
  double accuracy_m = 0.0;  ///< sigma of each coordinate (m); evaluation only
  double sampling_period_s = 0.0;
  bool operator==(const GpsSpec&) const = default;
};

/// A yaw-rate gyro (the 3pi+'s LSM6DS33, z axis): reading = true yaw rate over the step
/// + bias + white noise, rounded to the resolution and clipped to the range. The bias starts at
/// N(0, bias_sigma) and walks: b += bias_drift * sqrt(dt) * N(0,1) per step. White noise of
/// density N (rad/s/sqrt(Hz)) averaged over a step dt has sigma N / sqrt(dt), so the integrated
/// angle's sigma grows as N sqrt(t) (angle random walk). docs/robot-profiles.md gives sources.
struct GyroSpec {
  bool present = false;
  double noise_density_rad_s_sqrt_hz = 0.0;  ///< rate noise density (rad/s/sqrt(Hz))
  double bias_sigma_rad_s = 0.0;             ///< sigma of the bias at start (rad/s)
  double bias_drift_rad_s_sqrt_s = 0.0;      ///< bias random walk (rad/s per sqrt(s))
  double resolution_rad_s = 0.0;             ///< quantum (rad/s); 0 = none
  double range_rad_s = 0.0;                  ///< full scale |rate| (rad/s); 0 = unlimited
  bool operator==(const GyroSpec&) const = default;
};

/// The realistic wheel-floor model (sim/wheel_floor_contact.hpp). Off: the body moves exactly
/// r times the wheel angle (the thesis's Webots world). On: Borenstein & Feng's (1996)
/// systematic errors Ed (unequal wheel diameters) and Eb (true axle != believed axle) and a
/// random slip on each wheel's travel whose variance grows with distance, speed and
/// acceleration.
struct MotionModelSpec {
  bool enabled = false;
  // Defaults: estimates for a small robot with moulded tyres (docs/robot-profiles.md says why).
  /// Borenstein's Ed = D_right / D_left of the true wheels; their mean stays wheel_radius_m.
  double wheel_diameter_ratio = 1.002;
  /// True effective axle = axle_m * axle_scale (the contact patches' spread); with
  /// odometry_axle_m this gives Borenstein's Eb = axle_m * axle_scale / odometry_axle_m.
  double axle_scale = 1.02;
  /// Slip variance of a wheel's ground travel per metre it rolls (m^2/m), at rest speed and no
  /// acceleration; scaled by (1 + |v|/slip_speed_scale + |a|/slip_accel_scale).
  double slip_variance_m2_per_m = 1e-6;
  double slip_speed_scale_m_s = 1.0;   ///< wheel speed at which the slip variance doubles
  double slip_accel_scale_m_s2 = 2.0;  ///< wheel acceleration at which it doubles
  bool operator==(const MotionModelSpec&) const = default;
};

/// The friction wheel-floor model (sim/friction_contact.hpp, issue 15 s. 4): Coulomb friction
/// at each wheel's floor contact under its share of the robot's weight, the motor a
/// torque-limited velocity servo, free caster balls. Masses follow Webots' Physics default
/// (density times the bounding object's volume); docs/robot-profiles.md gives each value's
/// source in the thesis's .wbt. Off: the other models (RigidContact, SlipContact).
struct FrictionContactSpec {
  bool enabled = false;
  double coulomb_friction = 1.0;          ///< mu (ContactProperties default coulombFriction 1)
  double max_torque_nm = 10.0;            ///< RotationalMotor maxTorque (N m)
  double gravity_m_s2 = 9.81;             ///< WorldInfo gravity (m/s^2)
  double density_kg_m3 = 1000.0;          ///< Physics density (kg/m^3) of every part
  double body_cylinder_radius_m = 0.075;  ///< the body's bounding cylinder
  double body_cylinder_height_m = 0.019;
  double wheel_width_m = 0.01;  ///< wheel cylinder height (its radius: wheel_radius_m)
  double caster_radius_m = 0.01;
  double caster_offset_m = 0.06;  ///< casters at +-offset along the forward axis (m)
  int casters = 2;                ///< 0, 1 or 2 caster balls
  /// Floor contact points ODE makes for one wheel: Webots' cylinder-plane collider gives one at
  /// the lowest point of each cap's rim when the axis lies in the floor's plane (2); a caster
  /// ball (sphere-plane) makes one. Each point carries the same load (same soft contact).
  int wheel_contact_points = 2;
  /// ODE's friction pyramid (dContactApprox1, which Webots sets on every contact): each contact
  /// bounds its friction by mu N separately along two tangent directions, and without a fdir1
  /// those are dPlaneSpace's of the floor's normal, the world's x and y axes. A force along a
  /// heading psi is then bounded by mu N / max(|cos psi|, |sin psi|): sqrt(2) mu N at 45 deg.
  /// false: the isotropic bound mu N (the friction circle) at every heading.
  bool world_axis_pyramid = true;
  bool operator==(const FrictionContactSpec&) const = default;
};

struct BumperSpec {
  bool present = false;
  double arc_rad = 1.5708;  ///< total front arc covered, split in left and right halves
  bool operator==(const BumperSpec&) const = default;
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
  GyroSpec gyro;
  MotionModelSpec motion;
  FrictionContactSpec friction;
  /// Subtracted from each distance by the thesis point map unless the scenario sets
  /// behaviour.mapping.correction_m (m): the thesis robot's 4 cm; 0 = points on the surface.
  double point_correction_m = 0.0;
  bool operator==(const RobotDescription&) const = default;
};

}  // namespace swarmmap

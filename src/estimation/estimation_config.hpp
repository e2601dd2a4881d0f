// behaviour.estimation: which estimator the brain runs (docs/behaviour.md) and its settings.
// One table (estimation_config.cpp) reads, writes back and documents every key; a new kind adds
// its settings there and itself to estimator_registry.cpp.
#pragma once

#include <string>

#include <yaml-cpp/yaml.h>

#include "core/config.hpp"
#include "estimation/thesis_dead_reckoning.hpp"

namespace swarmmap::estimation {

/// kind ekf: pose updates from matching the robot's recent range readings against its own map
/// (behaviour.estimation.scan_to_map; agent/scan_to_map.hpp, docs/estimation.md). The readings of
/// window_s seconds are gathered in the odometry frame into one local scan, matched once per
/// window, and the match fused as a pose with the covariance its score's curvature gives.
struct ScanToMapConfig {
  bool enabled = false;
  /// Readings gathered into one local scan (s); each window is matched once, so windows do not
  /// share readings (two matches are two independent measurements).
  double window_s = 1.0;
  /// A window with fewer returns (readings that saw something) is not matched.
  int min_returns = 30;
  /// Half-widths of the correlative search around the prediction (m, rad): a few sigma of the
  /// EKF's drift over a window, well under the spacing of repeated structure.
  double search_linear_m = 0.1;
  double search_angular_rad = 0.1;
  /// A match whose returns' mean likelihood after refinement is below this is rejected.
  double min_score = 0.5;
  /// A direction of the pose (m; the yaw scaled by the returns' RMS range) is constrained when
  /// the match's sigma along it is at most this; along other directions (a corridor's length)
  /// the match carries no information. A match with no constrained direction is rejected.
  double max_std_m = 0.05;
  /// false: matches are made and counted (metrics.json scan_to_map) but not fused, to measure
  /// them against an estimator they do not change.
  bool fuse = true;
};

struct EstimationConfig {
  std::string kind = "thesis";  ///< a name of estimator_kinds()
  /// kind thesis: when the dead reckoning applies its equations while exploring.
  DeadReckoningMode dead_reckoning = DeadReckoningMode::Segment;
  /// kind ekf: the variance the brain believes each wheel's travel has per metre rolled
  /// (m^2/m; Siegwart's k). Its own belief: the simulator's slip figures are ground truth.
  double ekf_wheel_travel_variance_m2_per_m = 1e-6;
  /// kind ekf: the compass heading's sigma (rad); 0 = the profile's compass noise, at least
  /// kEkfCompassSigmaFloorRad.
  double ekf_compass_sigma_rad = 0.0;
  ScanToMapConfig scan_to_map;  ///< kind ekf

  // kind slam (docs/slam.md "SLAM in the brain" argues each default from the RPLidar A1 and the
  // 3pi+). The matcher's other settings are slam::SlamOptions' defaults, as in the replay.
  double slam_resolution_m = 0.05;  ///< matching grid cell (m)
  double slam_voxel_m = 0.05;       ///< a scan's returns averaged per voxel this big (m); 0 = all
  double slam_keyframe_distance_m = 0.2;    ///< a keyframe after this much travel (m)
  double slam_keyframe_angle_rad = 0.1745;  ///< ... or this much turning (rad)
  double slam_search_window_m = 0.15;       ///< per-scan correlative search, half-width (m)
  double slam_search_window_rad = 0.0873;   ///< ... in yaw (rad)
  int slam_submap_keyframes = 40;           ///< keyframes per submap
  int slam_optimize_every_n_nodes = 20;  ///< the pose graph is optimised every this many keyframes
  double slam_odometry_translation_noise = 0.02;  ///< std of odometry travel per metre (fraction)
  double slam_odometry_rotation_noise = 0.02;     ///< std of odometry yaw per radian (fraction)
  /// Scans during which the robot turned more than this are not matched nor kept (rad); 0 = all.
  double slam_max_scan_turn_rad = 0.0;
  bool slam_odometry_prior = true;    ///< fuse each match with the odometry's prediction
  bool slam_odometry_compass = true;  ///< the odometry fuses the compass (as kind ekf does)
  bool slam_loop_closure = true;      ///< false: local SLAM and odometry only (an ablation)
  /// Keyframes moved by more than this (m, at their farthest return) make the map stale.
  double slam_map_tolerance_m = 0.01;
};

/// The least compass sigma the EKF assumes (rad, 0.5 deg): a magnetometer is never exact.
inline constexpr double kEkfCompassSigmaFloorRad = 0.0087;

/// Reads a `behaviour.estimation` map strictly (unknown kinds and keys: Errors at their line).
EstimationConfig read_estimation_config(ConfigNode node);
/// Every setting, defaults included, in reading order.
YAML::Node to_yaml(const EstimationConfig& config);
/// The keys as a markdown table (docs/behaviour.md).
std::string estimation_keys_markdown();
/// The scan_to_map keys as a markdown table (docs/estimation.md).
std::string scan_to_map_keys_markdown();

}  // namespace swarmmap::estimation

// Graph SLAM behind the Estimator interface (kind `slam`): the GraphSlam of `swarmmap replay`
// (slam/graph_slam.hpp), fed each fresh scan of the robot's first lidar inside the agent's step.
//  - Odometry: an Ekf on the wheels, the gyro and (slam_odometry_compass, the default) the
//    compass, as kind ekf; without the compass a purely relative motion estimate. Its poses over
//    the last half second deskew each scan: a beam is placed from the robot's pose at the control
//    step that read it (the first step at or after the beam's time), not at the scan's stamp.
//  - Scans: returns in [min_range, max_range), deskewed into the robot frame at the scan's stamp,
//    averaged per voxel (slam_voxel_m), then GraphSlam::add_scan(odometry at the stamp, points).
//  - Pose: the last scan's pose at the current graph solution, carried forward by the odometry
//    since that scan, in the robot frame: R(delta) T0 (graph pose), T0 the odometry at the first
//    scan (the robot frame starts at (0, 0) with the first compass heading).
//  - Compass: the graph's frame is as good as its first scan's heading, one compass reading. The
//    compass readings after it estimate the rotation delta between that frame and the compass's
//    (the circular mean of heading minus SLAM yaw), about the start: every reading counts, so
//    after a minute the frame's heading is known to a few 1e-4 rad.
//  - Keyframes: each keyframe's scan is kept with its pose at the current solution; when the
//    graph (or delta) moves one by more than slam_map_tolerance_m at its farthest return,
//    keyframe_revision() is bumped and the agent rebuilds its map from them (docs/slam.md).
//  - Each match is fused with the odometry's prediction (SlamOptions::odometry_prior) unless
//    slam_odometry_prior is false, as a Kalman filter of the local pose (kalman_prior): the
//    prediction's covariance accumulates the odometry's noise since the last match, and the
//    match's covariance is Gauss-Newton's plus a floor of the lidar's datasheet range noise at
//    the scan's mean range (range_noise_m + range_noise_rel r).
//  - With the compass in the odometry, its yaw is absolute: each keyframe gets a yaw prior in
//    the graph at the odometry's yaw (its sigma the odometry EKF's), and each scan's fusion
//    takes that yaw too, so neither the local matches nor the graph let the heading wander.
// Robot frame; m, rad, s. It sees what the brain sees, never ground truth.
#pragma once

#include <memory>
#include <utility>
#include <vector>

#include "core/robot_description.hpp"
#include "estimation/ekf.hpp"
#include "estimation/estimation_config.hpp"
#include "estimation/estimator.hpp"
#include "estimation/wheel_step.hpp"

namespace swarmmap::slam {
class GraphSlam;
struct SlamOptions;
}  // namespace swarmmap::slam

namespace swarmmap::estimation {

/// GraphSlam's options for the brain's settings (the rest are SlamOptions' defaults); with the
/// robot, the match's covariance floor from its first lidar's datasheet range noise and the
/// prediction's floor from its encoder quantum.
slam::SlamOptions slam_options_for(const EstimationConfig& config,
                                   const RobotDescription* robot = nullptr);

class SlamEstimator final : public Estimator {
 public:
  /// Errors when the robot has no lidar.
  SlamEstimator(const RobotDescription& description, const EstimationConfig& config);
  ~SlamEstimator() override;

  void reset(const Pose2& pose, const std::array<double, 2>& wheel_angle_rad) override;
  void predict(const MotionInput& motion) override;
  void update_heading(const HeadingReading& heading) override;
  void update_frame(const SensorFrame& frame) override;
  double end_segment() override;

  Pose2 pose() const override;
  const char* kind() const override { return "slam"; }
  const std::vector<KeyframeScan>* keyframe_scans() const override { return &keyframes_; }
  std::uint64_t keyframe_revision() const override { return revision_; }

  const slam::GraphSlam& graph_slam() const { return *slam_; }
  /// The rotation (rad) the compass puts between the graph's frame and the robot frame.
  double compass_rotation_rad() const { return delta_; }
  /// Scans skipped for turning faster than slam_max_scan_turn_rad per scan.
  long skipped_scans() const { return skipped_scans_; }
  /// The odometry alone (wheels + gyro), robot frame.
  Pose2 odometry() const { return odo_.pose(); }

 private:
  Pose2 odometry_at(double t_s) const;
  Pose2 to_robot(const Pose2& graph_pose) const;  // R(delta) T0 graph_pose
  Pose2 undelta_pose() const;                     // T0 (graph pose now)
  void add_scan(const LidarScan& scan, int lidar);
  void refresh_keyframes();

  EstimationConfig config_;
  RobotDescription description_;
  std::vector<LidarSpec> lidars_;
  Ekf odo_;
  std::unique_ptr<slam::GraphSlam> slam_;
  WheelStep wheel_step_;
  double compass_sigma_rad_;
  std::vector<std::pair<double, Pose2>> history_;  // (t, odometry), the last half second

  bool have_scan_ = false;
  bool compass_seen_ = false;  // the odometry has fused a compass reading: its yaw is absolute
  Pose2 t0_;                   // odometry at the first scan
  Pose2 graph_last_;           // last scan's graph pose at the current solution
  Pose2 odo_last_scan_;        // odometry at the last scan's stamp
  double sin_sum_ = 0.0, cos_sum_ = 0.0, delta_ = 0.0;

  std::vector<KeyframeScan> keyframes_;
  std::vector<std::size_t> keyframe_scan_index_;  // GraphSlam scan index of each keyframe
  std::vector<Pose2> reference_;                  // pose of each keyframe in the current map
  std::vector<double> reach_m_;                   // farthest return of each keyframe
  std::uint64_t revision_ = 0;
  long skipped_scans_ = 0;

  std::vector<Vec2> points_;
  std::vector<std::pair<std::int64_t, std::int64_t>> voxels_;  // (voxel key, return index)
  std::vector<Vec2> filtered_;
  std::vector<std::pair<double, Pose2>> knots_;
};

}  // namespace swarmmap::estimation

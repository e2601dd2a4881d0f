// The brain's pose estimator: what every estimator kind offers the agent, so that the thesis
// dead reckoning, plain wheel odometry and a filter (estimation::Ekf) are interchangeable. Each
// control step the agent calls predict() with the wheel encoders, then the updates it has
// (update_heading from the compass, update_yaw_rate from a gyro, later update_pose from a scan
// match), then reads pose(). Frame: the robot's own (it starts where reset() puts it, the thesis's
// (0, 0) with the compass heading); units m, rad, s. Estimators never see ground truth.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include "core/pose2.hpp"
#include "core/sensor_frame.hpp"

namespace swarmmap::estimation {

/// Covariance of (x, y, yaw), row-major: m^2, m rad, rad^2.
using Covariance3 = std::array<double, 9>;

/// The encoders at one control step.
struct MotionInput {
  double time_s = 0.0;
  std::array<double, 2> wheel_angle_rad{0.0, 0.0};  ///< [left, right], cumulative (rad)
  /// The explorer drove a straight segment since the previous step (the thesis dead reckoning
  /// averages only those headings); other estimators may ignore it.
  bool straight = false;
  /// The gyro's yaw rate averaged over the step (rad/s), when the robot has a gyro.
  std::optional<double> gyro_z_rad_s;
};

/// An absolute heading (rad, counter-clockwise from world +x).
struct HeadingReading {
  double heading_rad = 0.0;
  /// false: the brain has no compass and passes its wheel-odometry heading instead (the thesis
  /// dead reckoning needs a heading every step); filters that fuse headings skip it.
  bool from_compass = true;
};

/// A lidar scan an estimator keeps the pose of (a SLAM keyframe), so that the brain's map can be
/// built from it at the corrected pose. Robot frame, m, rad.
struct KeyframeScan {
  Pose2 pose;      ///< the robot at the scan's stamp (its last beam), at the current solution
  int lidar = 0;   ///< index into RobotDescription::lidars
  LidarScan scan;  ///< as taken
  /// The robot's motion during the scan: (time s, robot pose in the frame of `pose`) at each
  /// control step from the one that read the first beam to the one that read the last. A beam
  /// was read, and is placed, at the first knot at or after its time (the beam's time from the
  /// stamp, rate_hz and the number of beams).
  std::vector<std::pair<double, Pose2>> knots;
};

class Estimator {
 public:
  virtual ~Estimator() = default;

  /// Starts at `pose` with the encoders' current angles as reference.
  virtual void reset(const Pose2& pose, const std::array<double, 2>& wheel_angle_rad) = 0;
  /// The motion since the previous step, from the wheel encoders.
  virtual void predict(const MotionInput& motion) = 0;
  /// The heading measured this step (called after predict, every step).
  virtual void update_heading(const HeadingReading& heading) = 0;
  /// A gyro's yaw rate over the last dt_s (rad/s). Estimators without a gyro model ignore it.
  virtual void update_yaw_rate(double /*yaw_rate_rad_s*/, double /*dt_s*/) {}
  /// An absolute pose measurement with its covariance (a scan match against the map). Returns
  /// whether the estimator used it (false: it has no way to fuse a pose).
  virtual bool update_pose(const Pose2& /*measured*/, const Covariance3& /*covariance*/) {
    return false;
  }

  /// This step's sensor frame (called after update_heading, every step). Estimators that use the
  /// lidar (SLAM) take its fresh scans; the others ignore it.
  virtual void update_frame(const SensorFrame& /*frame*/) {}

  /// Estimators that correct past poses (SLAM) keep their keyframe scans, poses at the current
  /// solution, oldest first; nullptr for the others. The brain builds its map from these.
  virtual const std::vector<KeyframeScan>* keyframe_scans() const { return nullptr; }
  /// Bumped whenever the poses of keyframes already handed out moved (a loop closure, the
  /// graph's optimisation) by more than the estimator's tolerance: a map built from them is
  /// then stale and must be rebuilt from keyframe_scans().
  virtual std::uint64_t keyframe_revision() const { return 0; }

  /// A stop between straight segments (the thesis explorer's node). Returns the distance
  /// travelled since the previous stop (m): the segment length D for the thesis dead reckoning.
  virtual double end_segment() = 0;
  /// From now on the robot drives curves (route following), not only straight segments.
  virtual void begin_free_motion() {}

  /// The estimate (robot frame).
  virtual Pose2 pose() const = 0;
  /// Its covariance, for estimators that keep one.
  virtual std::optional<Covariance3> covariance() const { return std::nullopt; }
  /// The kind's name (behaviour.estimation.kind).
  virtual const char* kind() const = 0;
};

}  // namespace swarmmap::estimation

// A spinning 2D lidar (RPLidar A1 by default: 12 m, 5.5 Hz, about 1450 points per turn). The
// head turns continuously: point k of a turn is measured at time start + k / (rate * points),
// from the robot's pose at that step, so a moving robot's scan is skewed as a real one is. A
// scan is published when its last point is measured. Range noise: r + sigma_abs N + sigma_rel r N;
// no return (nothing within max range, or nearer than min range) reads +inf.
#pragma once

#include <cstdint>

#include "core/pose2.hpp"
#include "core/rng.hpp"
#include "core/robot_description.hpp"
#include "core/sensor_frame.hpp"
#include "sim/ray_caster.hpp"

namespace swarmmap::sim {

class Lidar {
 public:
  explicit Lidar(const LidarSpec& spec);
  const LidarSpec& spec() const { return spec_; }

  /// Measures every point due by time t_s (s) from the robot pose. Returns true when a scan
  /// completed (then latest() holds it, stamped with the time of its last point).
  bool advance(double t_s, const Pose2& robot_pose, const RayCaster& caster, int self, Rng& rng);
  const LidarScan& latest() const { return latest_; }

 private:
  LidarSpec spec_;
  double point_period_s_ = 0.0;
  double scan_start_s_ = 0.0;
  int next_point_ = 0;
  LidarScan building_;
  LidarScan latest_;
};

}  // namespace swarmmap::sim

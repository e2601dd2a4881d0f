// What a robot's brain receives each control step, and what it sends back. Nothing here is
// ground truth: GPS is not in the frame (it is for evaluation only).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

namespace swarmmap {

struct LidarScan {
  double stamp_s = 0.0;
  double angle_min_rad = 0.0;        ///< angle of ranges[0] in the sensor frame
  double angle_increment_rad = 0.0;  ///< counter-clockwise step between readings
  double max_range_m = 0.0;
  std::vector<float> ranges_m;  ///< +inf where nothing was hit
};

struct SensorFrame {
  std::int64_t step = 0;  ///< simulation step index
  double time_s = 0.0;    ///< step * dt
  /// Webots values of each distance sensor, in the profile's order (sensor units).
  std::vector<double> distance_values;
  /// Wheel angles (rad) from the position sensors: [left, right].
  std::array<double, 2> wheel_angle_rad{0.0, 0.0};
  /// Compass: direction of north in the sensor frame (x forward, y left, z up).
  std::array<double, 3> compass{0.0, 1.0, 0.0};
  bool has_compass = false;
  /// Gyro: yaw rate about body z (rad/s, counter-clockwise positive), with bias and noise.
  double gyro_z_rad_s = 0.0;
  bool has_gyro = false;
  /// Bump sensors: [left, right] pressed.
  std::array<bool, 2> bumper{false, false};
  /// Newest complete lidar scan per lidar, and whether it arrived this step.
  std::vector<LidarScan> lidar_scans;
  std::vector<bool> lidar_fresh;
};

/// Wheel speed command (rad/s of each wheel; positive drives forward).
struct WheelCommand {
  double left_rad_s = 0.0;
  double right_rad_s = 0.0;
};

}  // namespace swarmmap

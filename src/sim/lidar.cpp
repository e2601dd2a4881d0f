#include "sim/lidar.hpp"

#include <limits>

namespace swarmmap::sim {

Lidar::Lidar(const LidarSpec& spec) : spec_(spec) {
  const int n = std::max(1, spec.points_per_scan);
  point_period_s_ = 1.0 / (spec.rate_hz * n);
  building_.angle_min_rad = -kPi;
  building_.angle_increment_rad = kTwoPi / n;
  building_.max_range_m = spec.max_range_m;
  building_.ranges_m.assign(n, std::numeric_limits<float>::infinity());
  latest_ = building_;
}

bool Lidar::advance(double t_s, const Pose2& robot_pose, const RayCaster& caster, int self,
                    Rng& rng) {
  const int n = static_cast<int>(building_.ranges_m.size());
  const Pose2 sensor = robot_pose.compose(spec_.mount);
  bool completed = false;
  RayHit hit;
  while (scan_start_s_ + next_point_ * point_period_s_ <= t_s + 1e-12) {
    const double a =
        sensor.yaw + building_.angle_min_rad + next_point_ * building_.angle_increment_rad;
    float r = std::numeric_limits<float>::infinity();
    if (caster.cast(sensor.position, Vec2::from_angle(a), spec_.max_range_m, spec_.height_m, self,
                    hit) &&
        hit.distance_m >= spec_.min_range_m) {
      double noisy = hit.distance_m;
      if (spec_.range_noise_m > 0) noisy += spec_.range_noise_m * rng.normal();
      if (spec_.range_noise_rel > 0) noisy += spec_.range_noise_rel * hit.distance_m * rng.normal();
      r = static_cast<float>(std::max(0.0, noisy));
    }
    building_.ranges_m[next_point_] = r;
    if (++next_point_ == n) {
      building_.stamp_s = scan_start_s_ + (n - 1) * point_period_s_;
      std::swap(latest_.ranges_m, building_.ranges_m);
      latest_.stamp_s = building_.stamp_s;
      scan_start_s_ += n * point_period_s_;
      next_point_ = 0;
      completed = true;
    }
  }
  return completed;
}

}  // namespace swarmmap::sim

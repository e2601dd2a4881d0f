#include "eval/relative_pose_error.hpp"

#include <cmath>

#include "core/error.hpp"

namespace swarmmap::eval {

RelativePoseError relative_pose_error(const std::vector<PoseSample>& samples, double segment_m) {
  if (!(segment_m > 0)) throw Error("relative pose error: segment length must be > 0 m");
  const std::size_t n = samples.size();
  std::vector<double> d(n, 0.0);
  for (std::size_t i = 1; i < n; ++i)
    d[i] = d[i - 1] + distance(samples[i].truth.position, samples[i - 1].truth.position);
  RelativePoseError out;
  double sum_t = 0.0, sum_r = 0.0;
  std::size_t j = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (j < i) j = i;
    while (j < n && d[j] - d[i] < segment_m) ++j;  // d is non-decreasing: j only moves on
    if (j == n) break;
    const double len = d[j] - d[i];
    const Pose2 true_motion = samples[i].truth.inverse().compose(samples[j].truth);
    const Pose2 est_motion = samples[i].estimate.inverse().compose(samples[j].estimate);
    const Pose2 e = true_motion.inverse().compose(est_motion);
    sum_t += e.position.norm() / len;
    sum_r += std::abs(e.yaw) / len;
    ++out.segments;
  }
  if (out.segments > 0) {
    out.rpe_m_per_m = sum_t / static_cast<double>(out.segments);
    out.rpe_rad_per_m = sum_r / static_cast<double>(out.segments);
  }
  return out;
}

}  // namespace swarmmap::eval

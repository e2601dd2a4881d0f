// The evaluator's record of each robot's estimate with its covariance, for the estimate-vs-truth
// plot (report/estimate_plot.hpp, plots/estimate_<robot>.png): for robots whose estimator keeps a
// covariance (estimation::Estimator::covariance(), the EKF), every `every_steps`-th step the true
// pose, the estimate moved into the world by the start offset (yaw 0, docs/metrics.md "Frames":
// a translation, so the position covariance is the same in both frames) and the position block
// of the covariance. Robots whose estimator keeps none are not recorded. Ground truth stays here.
#pragma once

#include <cstdint>
#include <vector>

#include "agent/agent.hpp"
#include "report/estimate_plot.hpp"

namespace swarmmap::runner {

class EstimateTrack {
 public:
  /// offsets: each robot's start offset (world frame, m). every_steps >= 1.
  EstimateTrack(std::vector<Vec2> offsets, int every_steps);

  /// One step of robot `robot` (after its brain stepped): recorded when step % every_steps == 0
  /// and its estimator has a covariance.
  void record(int robot, std::int64_t step, double t_s, const Pose2& truth,
              const agent::Agent& agent);

  /// The samples of robot i (empty when its estimator keeps no covariance).
  const std::vector<report::EstimateSample>& samples(int robot) const { return samples_[robot]; }

 private:
  std::vector<Vec2> offsets_;
  int every_;
  std::vector<std::vector<report::EstimateSample>> samples_;
};

}  // namespace swarmmap::runner

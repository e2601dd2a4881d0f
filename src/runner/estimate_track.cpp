#include "runner/estimate_track.hpp"

#include <algorithm>

namespace swarmmap::runner {

EstimateTrack::EstimateTrack(std::vector<Vec2> offsets, int every_steps)
    : offsets_(std::move(offsets)), every_(std::max(1, every_steps)), samples_(offsets_.size()) {}

void EstimateTrack::record(int robot, std::int64_t step, double t_s, const Pose2& truth,
                           const agent::Agent& agent) {
  if (step % every_ != 0) return;
  const auto cov = agent.estimator().covariance();
  if (!cov) return;
  const Pose2 e = agent.estimate();
  const Vec2 o = offsets_[robot];
  // Covariance3 is row-major (x, y, yaw): the position block is [0], [1], [4].
  samples_[robot].push_back(
      {t_s, truth, Pose2(e.x() + o.x, e.y() + o.y, e.yaw), {(*cov)[0], (*cov)[1], (*cov)[4]}});
}

}  // namespace swarmmap::runner

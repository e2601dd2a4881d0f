// What the viewer needs that the other run files do not hold, recorded during the run into
// viewer.jsonl (format in docs/viewer.md), so that `swarmmap serve` replays what a live viewer
// would have shown, every kPeriodS of simulated time: each robot's distance-sensor rays (true
// sensor pose to the hit point, or to the sensor's range when nothing was seen) and its obstacle
// points in the world frame as they grow (a delta: the points from index `from` on). Read-only on
// the simulation and the brains: recording never changes a run, and writes nothing when disabled.
#pragma once

#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "agent/agent.hpp"
#include "core/vec2.hpp"
#include "sim/simulator.hpp"

namespace swarmmap::runner {

class ViewerRecording {
 public:
  static constexpr double kPeriodS = 0.1;  ///< 10 Hz: smooth at 1x, a bounded file

  /// path "" disables it. offsets: each robot's brain-to-world offset (m), as the evaluator's;
  /// dt_s: the simulation step (s).
  ViewerRecording(const std::string& path, std::vector<std::string> names,
                  std::vector<Vec2> offsets, double dt_s);
  ~ViewerRecording();
  ViewerRecording(const ViewerRecording&) = delete;
  ViewerRecording& operator=(const ViewerRecording&) = delete;

  /// Called once per step k at time t (s), after the brains stepped and before physics.
  void step(std::int64_t k, double t_s, const sim::Simulator& sim,
            const std::vector<std::unique_ptr<agent::Agent>>& agents);
  /// After the last step (t = the run's end, s): the points added since the last record, so the
  /// recorded points end equal to points_<robot>.csv; flushes the file.
  void finish(double t_s, const std::vector<std::unique_ptr<agent::Agent>>& agents);

 private:
  std::FILE* f_ = nullptr;
  std::vector<std::string> names_;
  std::vector<Vec2> offsets_;
  int every_;
  std::vector<std::size_t> points_sent_;  ///< per robot, how many points are recorded
  std::vector<Vec2> last_point_;          ///< per robot, the last recorded point (brain frame)
  std::string line_;

  void write_points(std::size_t robot, double t_s, const agent::Agent& agent);
};

}  // namespace swarmmap::runner

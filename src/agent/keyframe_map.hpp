// The brain's map built from an estimator's keyframe scans (estimation kind slam): each new
// keyframe goes into the occupancy grid at its pose at the current solution, and when the
// estimator says past poses moved (Estimator::keyframe_revision, after a loop closure or an
// optimisation of the graph), the grid is cleared and rebuilt from every keyframe at its
// corrected pose, so the map the robot explores and plans on is the map of the corrected graph
// (docs/slam.md "SLAM in the brain"). Robot frame, m.
#pragma once

#include <cstddef>
#include <cstdint>

#include "estimation/estimator.hpp"
#include "mapping/occupancy_grid_map.hpp"

namespace swarmmap::agent {

struct KeyframeMapStats {
  long inserted = 0;  ///< keyframe scans inserted, rebuilds included
  long rebuilds = 0;
};

class KeyframeMap {
 public:
  /// Brings `map` up to the estimator's keyframes. allow_rebuild false (a map that holds more
  /// than this robot's keyframes, e.g. the team's merged map) only adds new keyframes.
  void sync(const estimation::Estimator& estimator, mapping::OccupancyGridMap& map,
            bool allow_rebuild = true);
  const KeyframeMapStats& stats() const { return stats_; }

 private:
  std::uint64_t revision_ = 0;
  std::size_t inserted_ = 0;
  bool started_ = false;
  KeyframeMapStats stats_;
};

}  // namespace swarmmap::agent

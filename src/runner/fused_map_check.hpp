// The evaluator's cell-by-cell look at a DSCT master's fused grid (issue 12, MLIF): each known
// cell of the fused grid, placed in the world by the master's true start offset, against the
// truth raster, and against where the robots' bodies truly were. A phantom is an Occupied fused
// cell whose truth is free floor (neither obstacle nor a partly covered face cell) and whose
// centre lay within a robot's body radius plus one cell of that robot's true position at some
// trajectory sample: a teammate mapped as a wall. Ground truth stays here (runner/, eval/).
#pragma once

#include <cstdint>
#include <vector>

#include "eval/map_score.hpp"
#include "eval/recorder.hpp"
#include "mapping/occupancy_grid.hpp"

namespace swarmmap::runner {

struct FusedMapCheck {
  std::int64_t known_cells = 0;
  std::int64_t occupied_cells = 0;
  std::int64_t false_occupied_cells = 0;  ///< Occupied on truth free floor
  std::int64_t phantom_cells = 0;         ///< of them, where a robot's body was
};

/// `origin_world`: the fused grid's frame origin in the world (m, axes as the world's);
/// `body_radius_m[i]`: robot i's body radius (m), indexed by TrajectorySample::robot.
FusedMapCheck check_fused_map(const mapping::OccupancyGrid& fused, Vec2 origin_world,
                              const eval::MapTruth& truth,
                              const std::vector<eval::TrajectorySample>& trajectory,
                              const std::vector<double>& body_radius_m);

}  // namespace swarmmap::runner

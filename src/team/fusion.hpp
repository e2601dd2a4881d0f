// The team's fused map with known start poses (issue 12 section 3, the thesis's case): robots'
// log-odds grids, each placed in the common frame by its known start pose, summed cell by cell
// and clamped (Thrun, Burgard & Fox, Probabilistic Robotics, eq. 9.7: independent evidence adds
// in log-odds; the clamping limits of OccupancyGrid keep the fused map able to change its mind).
// The sum is taken over all grids first and clamped once, so the result does not depend on the
// order of the robots. Unlike mapping::merge_grids (a trinary map for scoring), the result is a
// log-odds OccupancyGrid: what the master holds, shares as deltas and a new master inherits.
#pragma once

#include <vector>

#include "mapping/grid_merge.hpp"
#include "mapping/occupancy_grid.hpp"

namespace swarmmap::team {

/// The fused grid in the common frame, with `config`'s cell size and limits: each fused cell
/// takes, from every grid, the log-odds of the cell holding its centre (nearest neighbour), when
/// that cell lies in the grid's `cells` box; the sum is clamped to config's limits. Error when a
/// grid is null.
mapping::OccupancyGrid fuse_log_odds(const std::vector<mapping::GridInFrame>& grids,
                                     const mapping::OccupancyGridConfig& config);

}  // namespace swarmmap::team

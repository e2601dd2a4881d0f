// Several occupancy grids, each in its own frame, merged into one trinary map in a common frame:
// the log-odds of the cells that cover a point are summed over the grids (Thrun, Burgard & Fox,
// Probabilistic Robotics, eq. 9.7, each robot's readings being independent evidence), clamped to
// the first grid's limits and read with its thresholds (OccupancyGrid::state_of). The merged
// lattice is anchored at the common frame's origin with the first grid's cell size; each merged
// cell takes the log-odds of the cell holding its centre in every grid (nearest-neighbour
// resampling, as eval::score_map compares cells), so grids whose frames are offset by a
// fraction of a cell, or rotated, still merge. Used by the evaluator to score a team's maps
// together (runner/map_coverage.hpp); the poses are then the true frame placements.
#pragma once

#include <vector>

#include "core/pose2.hpp"
#include "mapping/map_geometry.hpp"
#include "mapping/occupancy_grid.hpp"

namespace swarmmap::mapping {

struct GridInFrame {
  const OccupancyGrid* grid = nullptr;
  CellBox cells;    ///< the cells to merge (global indices of `grid`), e.g. every cell it knows
  Pose2 to_common;  ///< the grid's frame in the common frame
};

/// The merged belief over the smallest window (in the common frame, cells of the first grid's
/// size, plus `pad` cells on each side) holding every grid's `cells` box. Empty geometry (0 x 0)
/// when every box is empty. Error when `grids` is empty or holds a null grid.
CellStateGrid merge_grids(const std::vector<GridInFrame>& grids, int pad = 1);

}  // namespace swarmmap::mapping

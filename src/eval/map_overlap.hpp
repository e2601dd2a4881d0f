// Overlap of a team's maps (issue 12 section 6): how much of what the team explored was explored
// by more than one robot. Each robot's own map is placed in the world by its frame's pose and
// compared with the team's truth cell by cell (compare_cell, the rule score_map counts by); a
// reachable truth-free cell is explored by a robot when its map holds it Free. Ground truth stays
// in eval/.
#pragma once

#include <cstdint>
#include <vector>

#include "core/pose2.hpp"
#include "eval/map_score.hpp"
#include "mapping/map_geometry.hpp"

namespace swarmmap::eval {

struct MapOverlap {
  std::int64_t explored_cells = 0;  ///< reachable truth-free cells at least one map holds Free
  std::int64_t overlap_cells = 0;   ///< of them, cells two or more maps hold Free
  double overlap_fraction = 0.0;    ///< overlap_cells / explored_cells (0 when none explored)
};

/// One robot's map (its own cells, its own frame) and that frame's pose in the world.
struct PlacedMap {
  const mapping::CellStateGrid* map = nullptr;
  Pose2 map_to_world;
};

/// The overlap of `maps` on `truth`'s raster (the team's truth: reachable from any start).
/// Error when a map is null. One map (or none) overlaps nothing.
MapOverlap map_overlap(const MapTruth& truth, const std::vector<PlacedMap>& maps);

}  // namespace swarmmap::eval

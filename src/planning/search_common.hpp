// Pieces every grid planner shares, so each applies the contract the same way: checking the
// query (and the thesis start shift), turning parents into a path, and picking the reached cell
// closest to an unreachable goal (the thesis's red partial route).
#pragma once

#include <optional>

#include "planning/grid_map.hpp"
#include "planning/plan_types.hpp"
#include "planning/search_buffers.hpp"

namespace swarmmap::planning {

/// Checks start and goal. Returns the result to report at once (Invalid*, or Exact with the
/// one-cell path when start == goal), or nullopt to search from *start_used.
std::optional<PlanResult> check_query(const GridMap& map, const PlanQuery& query, Cell* start_used);

/// The path from the search start to `target` following buffers.parent (start's parent is
/// itself), as cells, start first.
std::vector<Cell> trace_path(const GridMap& map, const SearchBuffers& buffers,
                             std::uint32_t target);

/// Among the cells closed in this query, the one closest (Euclidean) to `goal`; ties go to the
/// smaller g. Linear in the grid size; called only when the goal was not reached.
std::uint32_t closest_closed_cell(const GridMap& map, const SearchBuffers& buffers, Cell goal);

/// Fills stats.length_* from the path and the map's cell size.
void set_lengths(const GridMap& map, PlanResult* result);

}  // namespace swarmmap::planning

// From a grid path to what a follower drives: optional line-of-sight shortcutting (keep a vertex
// only when the last kept vertex cannot see the next one), where "see" is line_of_sight.hpp on
// the map the path was planned on; build that map from the inflated costmap (cells of cost >=
// kInscribedCost blocked) and the shortcut never cuts through an inflated cell. Then cell
// centres to metres.
#pragma once

#include <vector>

#include "core/vec2.hpp"
#include "planning/grid_map.hpp"
#include "planning/plan_types.hpp"

namespace swarmmap::planning {

/// Greedy shortcutting: same endpoints, every kept segment in line of sight, never longer.
std::vector<Cell> shortcut_path(const GridMap& map, const std::vector<Cell>& path);

/// How grid cells sit in the world: cell (x, y) covers [origin.x + x res, origin.x + (x+1) res) in
/// x; in y the same when rows_top_down is false (row 0 south), else row y covers
/// [origin.y + (H-1-y) res, ...) (row 0 north, file order).
struct GridFrame {
  Vec2 origin;              ///< world position (m) of the lower-left corner of the grid
  double resolution_m = 1;  ///< cell edge (m)
  int height = 0;           ///< rows (needed when rows_top_down)
  bool rows_top_down = false;
};

/// Centre of each path vertex in metres.
std::vector<Vec2> to_waypoints(const std::vector<Cell>& path, const GridFrame& frame);
/// The cell containing a world point (may be outside the grid).
Cell world_to_cell(Vec2 p, const GridFrame& frame);

}  // namespace swarmmap::planning

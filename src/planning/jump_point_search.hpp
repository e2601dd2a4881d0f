// Jump Point Search (Harabor & Grastien, "Online Graph Pruning for Pathfinding on Grid Maps",
// AAAI 2011), in the variant without corner cutting (a diagonal move needs both side cells
// free, the Moving AI rule), so its lengths equal 8-connected A*'s. Pruning rules of that
// variant: diagonal moves have no forced neighbours; a straight move in direction d stops at a
// cell n when a perpendicular neighbour n + p is free and the cell behind it, n - d + p, is
// blocked (n + p cannot be reached from the parent any cheaper than through n). A diagonal jump
// stops where either of its two straight sub-jumps finds a jump point.
#pragma once

#include "planning/graph_search.hpp"
#include "planning/grid_map.hpp"
#include "planning/plan_types.hpp"
#include "planning/search_buffers.hpp"
#include "planning/termination.hpp"

namespace swarmmap::planning {

class JumpPointSearch {
 public:
  explicit JumpPointSearch(const GridMap& map) : map_(&map), fallback_(map) {}
  /// Always 8-connected without corner cutting (query.connectivity and corner_cutting are
  /// ignored). When the goal is not reached the closest-reachable path comes from an A* run on
  /// the same map (JPS closes only jump points); its expansions are added to the stats.
  PlanResult solve(const PlanQuery& query, Termination termination = {});

 private:
  std::uint32_t jump_straight(std::uint32_t c, int d, int side) const;
  std::uint32_t jump_diagonal(std::uint32_t c, int dx, int dy_w) const;

  const GridMap* map_;
  GraphSearch fallback_;
  SearchBuffers buffers_;
  std::uint32_t goal_ = 0;
};

}  // namespace swarmmap::planning

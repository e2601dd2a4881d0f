// Theta* (Nash, Daniel, Koenig & Felner, "Theta*: Any-Angle Path Planning on Grids", AAAI 2007),
// "basic Theta*" with vertices at cell centres: A* on the 8-connected grid (no corner cutting)
// where a successor s' of s takes parent(s) as its own parent whenever parent(s) sees s'
// (line_of_sight.hpp), with cost g(parent(s)) + |parent(s) s'|. Euclidean heuristic. Paths are
// any-angle: the result lists only the turning points, and is never longer than the 8-connected
// optimum in practice (not a theorem; `scen` counts any excess as a mismatch).
#pragma once

#include "planning/grid_map.hpp"
#include "planning/plan_types.hpp"
#include "planning/search_buffers.hpp"
#include "planning/termination.hpp"

namespace swarmmap::planning {

class ThetaStar {
 public:
  explicit ThetaStar(const GridMap& map) : map_(&map) {}
  /// Ignores query.connectivity and corner_cutting (always 8-connected, no corner cutting).
  PlanResult solve(const PlanQuery& query, Termination termination = {});
  /// Allocates the search's buffers for the map now.
  void prepare() { buffers_.reserve(map_->padded_size()); }

 private:
  const GridMap* map_;
  SearchBuffers buffers_;
};

}  // namespace swarmmap::planning

// Dijkstra and A* on a grid: one templated best-first search (Hart, Nilsson & Raphael 1968)
// where Dijkstra is A* with h = 0. The heuristic matches the moves so it stays consistent:
// Manhattan for 4-connected, octile (max - min + sqrt2 * min of |dx|, |dy|) for 8-connected.
// Costs: 1 per axis move, sqrt 2 per diagonal, times the entered cell's cost factor when the map
// carries a costmap. Flat arrays and generation stamps (search_buffers.hpp): no allocation or
// clearing per query once warm.
#pragma once

#include "planning/grid_map.hpp"
#include "planning/indexed_open_list.hpp"
#include "planning/plan_types.hpp"
#include "planning/search_buffers.hpp"
#include "planning/termination.hpp"

namespace swarmmap::planning {

enum class Heuristic { Zero, Matching };

class GraphSearch {
 public:
  /// The map must outlive the search object.
  explicit GraphSearch(const GridMap& map) : map_(&map) {}
  /// Dijkstra with Heuristic::Zero, A* with Heuristic::Matching (Manhattan or octile).
  /// Approximate when the goal is blocked or unreachable (the search then exhausts the start's
  /// component and returns the path to the closed cell closest to the goal).
  PlanResult solve(const PlanQuery& query, Heuristic heuristic, Termination termination = {});

  /// Allocates the search's buffers for the map now, so the first query's time is its own.
  void prepare();

  /// Buffers of the last query (for planners that reuse a finished search).
  const SearchBuffers& buffers() const { return buffers_; }

 private:
  template <bool kEight, bool kHeuristic, bool kWeighted>
  PlanResult run(const PlanQuery& query, Cell start, Termination& termination);
  /// Dijkstra when every step costs 1 (4-connected, no costmap): a bucket queue with one
  /// bucket per distance (Dial 1969) degenerates to a FIFO, so this is breadth-first order,
  /// O(1) per operation instead of a heap's O(log n), with the same closed set and result.
  PlanResult run_unit_cost_dijkstra(const PlanQuery& query, Cell start, Termination& termination);
  void size_fifo();
  /// A* without a costmap: the same search as run<kEight, true, false> (same heap operations in
  /// the same order, so the same paths and expansion counts), on a 16-byte record per cell that
  /// keeps g only as its exact move counts (CellState's double g is 8 bytes more per cell, and
  /// the tie-break compares values recomputed from the counts anyway).
  template <bool kEight>
  PlanResult run_astar(const PlanQuery& query, Cell start, Termination& termination);

  const GridMap* map_;
  SearchBuffers buffers_;
  // Compact state of the unit-cost search (4 bytes per cell each, so more of it stays in cache).
  std::vector<std::uint32_t> fifo_, fifo_stamp_, fifo_parent_;
  std::uint32_t fifo_generation_ = 0;
  struct CountState {
    std::uint32_t stamp;     ///< seen = stamp_ of the query, closed = stamp_ + 1
    std::uint32_t straight;  ///< axis moves on the best path so far
    std::uint32_t diagonal;  ///< diagonal moves on it
    std::uint32_t arrival;   ///< the move from the parent (graph_search.cpp's order), 8: start
  };
  std::vector<CountState> counts_;
  std::uint32_t counts_stamp_ = 0;
  IndexedOpenList astar_open_;
  std::vector<std::uint32_t> astar_pos_;  ///< heap position per padded cell (astar_open_)
};

}  // namespace swarmmap::planning

// Single-source path cost to every reachable cell of a GridMap: the costs a Dijkstra flood with
// planning::GraphSearch (h = 0, run to exhaustion) leaves in its buffers, bit for bit, at a
// fraction of the time. Moves and costs are GraphSearch's: 1 per axis move, sqrt 2 per diagonal
// (8-connected, corners cut or not), times the entered cell's cost factor when the map carries
// a costmap; on an unweighted map g is computed afresh from the exact move counts, as there.
//
// Method: Dijkstra with a bucket queue whose buckets are one cell of cost wide, [k, k + 1).
// Every step costs at least 1 (cost factors are >= 1, GridMap), so a cell's best predecessor
// lies in an earlier bucket: when bucket k comes up, the cost of each of its cells is already
// final, and its cells may be expanded in any order (Dial 1969 with the bucket width at most
// the smallest step, the exact case of Meyer & Sanders' delta-stepping, 2003). Relaxations use
// the same floating-point operations as GraphSearch, and the costs are the unique fixpoint of
// g(n) = min over neighbours c of g(c) (+) step(c, n), so they are identical; buckets are
// circular (largest step + 2 of them, rounded up to a power of two), plain vectors of cell indices:
// O(1) per push and pop, no heap. A cell pushed again with a lower cost leaves a stale entry,
// skipped when closed. Unweighted octile costs are s + sqrt2 d with integer counts; sqrt2 d stays
// more than 1e-7 from an integer for d < 10^6, so rounding never moves a cost across a bucket edge.
//
// Parents: the first predecessor that gave a cell its final cost, in this search's order. Among
// predecessors of equal cost this may differ from GraphSearch's (whose order depends on its
// heap): paths are optimal and deterministic, not necessarily GraphSearch's.
//
// Buffers (per-cell cost, parent and generation stamp; the buckets) are kept across calls: no
// allocation once warm on a map of the same size (a bucket grows only past its largest size
// so far).
#pragma once

#include <bit>
#include <cstdint>
#include <limits>
#include <numbers>
#include <vector>

#include "planning/grid_map.hpp"
#include "planning/plan_types.hpp"

namespace swarmmap::planning {

struct CostFieldOptions {
  Connectivity connectivity = Connectivity::Eight;
  bool corner_cutting = false;  ///< as PlanQuery::corner_cutting
  /// Stop once every cell of cost <= bound (cells of cost) is final. Cells above the bound may
  /// be left unreached; those reached are exact too.
  double bound = std::numeric_limits<double>::infinity();
};

class CostField {
 public:
  /// The map must outlive the field; it may be reassigned in place between computes.
  explicit CostField(const GridMap& map) : map_(&map) {}

  /// Costs from `start`. False (and nothing reached) when the start is outside or blocked.
  bool compute(Cell start, const CostFieldOptions& options = {});

  /// Padded indices (GridMap::index). True when the last compute finalised this cell.
  bool reached(std::uint32_t i) const { return node_[i].stamp == generation_ + 1; }
  /// Path cost to cell i (cells of cost, costmap-weighted), or -1 when not reached.
  double cost(std::uint32_t i) const { return reached(i) ? g_of(node_[i]) : -1.0; }
  double cost(Cell c) const { return map_->in_bounds(c) ? cost(map_->index(c)) : -1.0; }
  /// Predecessor on an optimal path (the start is its own parent); valid when reached.
  std::uint32_t parent(std::uint32_t i) const { return node_[i].parent; }
  /// Cells from the start to `target` (padded index); empty when it was not reached.
  std::vector<Cell> path_to(std::uint32_t target) const;

  std::uint64_t reached_count() const { return reached_count_; }
  /// True when the last compute ran out of cells (every reachable cell is reached), false when
  /// it stopped at the bound or failed.
  bool exhausted() const { return exhausted_; }

 private:
  template <bool kEight, bool kWeighted>
  void run(std::uint32_t s, bool cut, double bound);

  const GridMap* map_;
  // One 16-byte record per cell, so a relaxation touches one cache line. payload: the cost's
  // bits on a weighted map; on an unweighted one the move counts (straight << 32 | diagonal),
  // the cost being straight + sqrt2 * diagonal computed afresh (as GraphSearch does).
  struct Node {
    std::uint64_t payload;
    std::uint32_t parent;
    std::uint32_t stamp;
  };
  static double counts_cost(std::uint64_t p) {
    return double(p >> 32) + std::numbers::sqrt2 * double(p & 0xFFFFFFFFu);
  }
  double g_of(const Node& n) const {
    return weighted_ ? std::bit_cast<double>(n.payload) : counts_cost(n.payload);
  }
  std::vector<Node> node_;
  bool weighted_ = false;  ///< of the last compute
  std::vector<std::vector<std::uint32_t>> buckets_;
  std::uint32_t generation_ = 0;  ///< even; seen = generation_, reached = generation_ + 1
  std::uint64_t reached_count_ = 0;
  bool exhausted_ = false;
};

}  // namespace swarmmap::planning

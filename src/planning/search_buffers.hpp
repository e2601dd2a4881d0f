// Flat per-cell state shared by the graph searches: g-value, parent and a generation stamp per
// cell in one 24-byte record (one cache line touch per relaxation), so a new query costs nothing
// to reset (a cell whose stamp is older than the query's is unseen). Unweighted searches also
// keep g exactly as (straight, diagonal) move counts, g = straight + sqrt2 * diagonal computed
// afresh each time: equal path costs then give bit-equal doubles, so ties on f are real ties and
// the open list's tie-break (open_heap.hpp) works.
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "planning/open_heap.hpp"

namespace swarmmap::planning {

struct CellState {
  double g;
  std::uint32_t parent;
  std::uint32_t stamp;
  std::uint32_t straight;  ///< axis moves on the best path so far (unweighted searches)
  std::uint32_t diagonal;  ///< diagonal moves on it
};

class SearchBuffers {
 public:
  /// Prepares for a new query on a padded grid of `size` cells.
  /// Grown only: a cell stamped by an older query reads as unseen, so a smaller grid uses the
  /// front of the buffer, and one that changes size allocates only when larger than any before.
  void begin(std::size_t size) {
    if (stamp_ >= 0xFFFFFFF0u) {
      state.assign(std::max(size, state.size()), CellState{0.0, 0, 0, 0, 0});
      stamp_ = 0;
    } else if (state.size() < size) {
      state.resize(size, CellState{0.0, 0, 0, 0, 0});
    }
    stamp_ += 2;
    open.clear();
  }
  /// Allocates for a grid of `size` cells now (a query then allocates nothing).
  void reserve(std::size_t size) {
    if (state.size() < size) state.resize(size, CellState{0.0, 0, 0, 0, 0});
  }
  bool seen(std::uint32_t i) const { return state[i].stamp >= stamp_; }
  bool closed(std::uint32_t i) const { return state[i].stamp == stamp_ + 1; }
  void mark_seen(std::uint32_t i) { state[i].stamp = stamp_; }
  void mark_closed(std::uint32_t i) { state[i].stamp = stamp_ + 1; }
  std::uint32_t current_stamp() const { return stamp_; }

  std::vector<CellState> state;
  OpenList open;

 private:
  std::uint32_t stamp_ = 0;
};

}  // namespace swarmmap::planning

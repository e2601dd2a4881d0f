// Flat per-cell state shared by the graph searches: g-value, parent and a generation stamp per
// cell in one 24-byte record (one cache line touch per relaxation), so a new query costs nothing
// to reset (a cell whose stamp is older than the query's is unseen). Unweighted searches also
// keep g exactly as (straight, diagonal) move counts, g = straight + sqrt2 * diagonal computed
// afresh each time: equal path costs then give bit-equal doubles, so ties on f are real ties and
// the tie-break below works. Open list: a binary min-heap of (f, g, cell) ordered by f, then
// larger g (deeper nodes first on ties, which saves many expansions on octile grids), in front
// of which sits a LIFO stack for entries whose f equals the f just popped: with a consistent
// heuristic no open entry has a smaller f, so they may be expanded next in any order without
// touching the heap (O(1) instead of O(log n); on octile grids most successors tie on f). The
// stack is last-in first-out, so the deepest tied node comes first, as the tie-break wants.
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

namespace swarmmap::planning {

struct OpenEntry {
  double f;
  float g;             ///< only breaks ties
  std::uint32_t cell;  ///< padded cell index (JPS: index into its node pool)
};

struct CellState {
  double g;
  std::uint32_t parent;
  std::uint32_t stamp;
  std::uint32_t straight;  ///< axis moves on the best path so far (unweighted searches)
  std::uint32_t diagonal;  ///< diagonal moves on it
};

class OpenList {
 public:
  void clear() { heap_.clear(), tied_.clear(); }
  bool empty() const { return heap_.empty() && tied_.empty(); }
  std::size_t size() const { return heap_.size() + tied_.size(); }
  /// An entry whose f equals the f of the entry last popped (the current minimum).
  void push_tied(OpenEntry e) { tied_.push_back(e); }
  /// push_tied when e.f == current_f (exact: the callers' f values are exact sums), else push.
  void push(OpenEntry e, double current_f) {
    if (e.f == current_f)
      tied_.push_back(e);
    else
      push(e);
  }
  void push(OpenEntry e) {
    heap_.push_back(e);
    std::size_t i = heap_.size() - 1;
    while (i > 0) {
      const std::size_t p = (i - 1) / 2;
      if (!before(e, heap_[p])) break;
      heap_[i] = heap_[p];
      i = p;
    }
    heap_[i] = e;
  }
  OpenEntry pop() {
    if (!tied_.empty()) {
      const OpenEntry e = tied_.back();
      tied_.pop_back();
      return e;
    }
    const OpenEntry top = heap_.front();
    const OpenEntry last = heap_.back();
    heap_.pop_back();
    const std::size_t n = heap_.size();
    if (n > 0) {
      std::size_t i = 0;
      for (;;) {
        std::size_t c = 2 * i + 1;
        if (c >= n) break;
        if (c + 1 < n && before(heap_[c + 1], heap_[c])) ++c;
        if (!before(heap_[c], last)) break;
        heap_[i] = heap_[c];
        i = c;
      }
      heap_[i] = last;
    }
    return top;
  }

 private:
  static bool before(const OpenEntry& a, const OpenEntry& b) {
    return a.f < b.f || (a.f == b.f && a.g > b.g);
  }
  std::vector<OpenEntry> heap_;
  std::vector<OpenEntry> tied_;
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

// The open list of the grid searches: a binary min-heap of (f, g, cell) ordered by f, then larger
// g (deeper nodes first on ties, which saves many expansions on octile grids), in front of which
// sits a LIFO stack for entries whose f equals the f just popped: with a consistent heuristic no
// open entry has a smaller f, so they may be expanded next in any order without touching the heap
// (O(1) instead of O(log n); on octile grids most successors tie on f). The stack is last-in
// first-out, so the deepest tied node comes first, as the tie-break wants. f values are exact
// sums of integer move counts, so "equal" is exact.
//
// One heap for both open lists: `Positions` is told where every entry lands (set(cell, slot),
// kNotInHeap when it leaves the heap). OpenList ignores it (lazy deletion: a cell may be in the
// heap several times); IndexedOpenList (indexed_open_list.hpp) records it per cell for
// decrease-key. The no-op policy compiles to the plain heap.
#pragma once

#include <cstdint>
#include <vector>

namespace swarmmap::planning {

struct OpenEntry {
  double f;
  float g;             ///< only breaks ties
  std::uint32_t cell;  ///< padded cell index (JPS: index into its node pool)
};

/// Position policy of OpenList: positions are not kept.
struct NoHeapPositions {
  void set(std::uint32_t /*cell*/, std::uint32_t /*slot*/) {}
};

template <class Positions>
class TiedOpenHeap {
 public:
  static constexpr std::uint32_t kNotInHeap = 0xFFFFFFFFu;

  void clear() { heap_.clear(), tied_.clear(); }
  bool empty() const { return heap_.empty() && tied_.empty(); }
  std::size_t size() const { return heap_.size() + tied_.size(); }
  /// An entry whose f equals the f of the entry last popped (the current minimum).
  void push_tied(OpenEntry e) {
    positions_.set(e.cell, kNotInHeap);
    tied_.push_back(e);
  }
  /// push_tied when e.f == current_f (exact: the callers' f values are exact sums), else push.
  void push(OpenEntry e, double current_f) {
    if (e.f == current_f)
      push_tied(e);
    else
      push(e);
  }
  /// Into the heap.
  void push(OpenEntry e) {
    heap_.push_back(e);
    up(heap_.size() - 1, e);
  }
  /// The stack's last entry, else the heap's minimum.
  OpenEntry pop() {
    if (!tied_.empty()) {
      const OpenEntry e = tied_.back();
      tied_.pop_back();
      return e;
    }
    const OpenEntry top = heap_.front();
    positions_.set(top.cell, kNotInHeap);
    const OpenEntry last = heap_.back();
    heap_.pop_back();
    if (!heap_.empty()) down(0, last);
    return top;
  }

 protected:
  static bool before(const OpenEntry& a, const OpenEntry& b) {
    return a.f < b.f || (a.f == b.f && a.g > b.g);
  }
  // Places e at hole i or above it.
  void up(std::size_t i, const OpenEntry& e) {
    while (i > 0) {
      const std::size_t p = (i - 1) / 2;
      if (!before(e, heap_[p])) break;
      heap_[i] = heap_[p];
      positions_.set(heap_[i].cell, static_cast<std::uint32_t>(i));
      i = p;
    }
    heap_[i] = e;
    positions_.set(e.cell, static_cast<std::uint32_t>(i));
  }
  // Places e at hole i or below it.
  void down(std::size_t i, const OpenEntry& e) {
    const std::size_t n = heap_.size();
    for (;;) {
      std::size_t c = 2 * i + 1;
      if (c >= n) break;
      if (c + 1 < n && before(heap_[c + 1], heap_[c])) ++c;
      if (!before(heap_[c], e)) break;
      heap_[i] = heap_[c];
      positions_.set(heap_[i].cell, static_cast<std::uint32_t>(i));
      i = c;
    }
    heap_[i] = e;
    positions_.set(e.cell, static_cast<std::uint32_t>(i));
  }
  // Takes out the entry at slot i (its position is the caller's to reset).
  void remove_at(std::size_t i) {
    const OpenEntry last = heap_.back();
    heap_.pop_back();
    if (i == heap_.size()) return;
    if (i > 0 && before(last, heap_[(i - 1) / 2]))
      up(i, last);
    else
      down(i, last);
  }

  Positions positions_;
  std::vector<OpenEntry> heap_;
  std::vector<OpenEntry> tied_;
};

/// Lazy deletion: a cell reached again more cheaply is pushed again, and its stale entry is
/// skipped by the caller when popped (closed). Dijkstra, weighted A*, Theta* and JPS.
using OpenList = TiedOpenHeap<NoHeapPositions>;

}  // namespace swarmmap::planning

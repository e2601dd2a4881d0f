// The open list of the unweighted A* (GraphSearch::run_astar): the same order as OpenList (f,
// then larger g; a LIFO stack in front for entries whose f equals the f just popped), but the
// binary heap holds each cell at most once and knows where (`pos`, one slot per padded cell),
// so an open cell reached again more cheaply is moved in place (decrease-key, a sift up) instead
// of pushed a second time. With OpenList's lazy deletion the old entry stays in the heap and is
// popped later, through a whole sift down from the root, only to be found closed: on the open
// 512 x 512 benchmark map 70 % of the heap's pops were such stale entries (746 of 1,059 per
// query). When the cheaper path's f equals the current minimum the cell leaves the heap (an
// element near the bottom is moved into its place: a few levels at most, against a pop's
// log2(n) from the root) and goes to the stack.
#pragma once

#include <cstdint>
#include <vector>

#include "planning/search_buffers.hpp"

namespace swarmmap::planning {

class IndexedOpenList {
 public:
  static constexpr std::uint32_t kNotInHeap = 0xFFFFFFFFu;
  /// `pos` has one slot per cell; cells never pushed in this query may hold anything, since
  /// in_heap() is asked only of cells the caller knows are open.
  void begin(std::uint32_t* pos) { pos_ = pos, heap_.clear(), tied_.clear(); }
  bool empty() const { return heap_.empty() && tied_.empty(); }
  bool in_heap(std::uint32_t cell) const { return pos_[cell] != kNotInHeap; }
  /// A cell not in the heap: onto the stack when e.f == current_f, else into the heap.
  void push(OpenEntry e, double current_f) {
    if (e.f == current_f) {
      pos_[e.cell] = kNotInHeap;
      tied_.push_back(e);
    } else {
      heap_.push_back(e);
      up(heap_.size() - 1, e);
    }
  }
  /// A cell in the heap whose (f, g) improved to e (e.f >= current_f by consistency).
  void improve(OpenEntry e, double current_f) {
    const std::size_t i = pos_[e.cell];
    if (e.f == current_f) {
      remove_at(i);
      pos_[e.cell] = kNotInHeap;
      tied_.push_back(e);
    } else {
      up(i, e);  // a smaller (f, larger g) only moves up
    }
  }
  OpenEntry pop() {
    if (!tied_.empty()) {
      const OpenEntry e = tied_.back();
      tied_.pop_back();
      return e;
    }
    const OpenEntry top = heap_.front();
    pos_[top.cell] = kNotInHeap;
    const OpenEntry last = heap_.back();
    heap_.pop_back();
    if (!heap_.empty()) down(0, last);
    return top;
  }

 private:
  static bool before(const OpenEntry& a, const OpenEntry& b) {
    return a.f < b.f || (a.f == b.f && a.g > b.g);
  }
  // Places e at hole i or above it.
  void up(std::size_t i, const OpenEntry& e) {
    while (i > 0) {
      const std::size_t p = (i - 1) / 2;
      if (!before(e, heap_[p])) break;
      heap_[i] = heap_[p];
      pos_[heap_[i].cell] = static_cast<std::uint32_t>(i);
      i = p;
    }
    heap_[i] = e;
    pos_[e.cell] = static_cast<std::uint32_t>(i);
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
      pos_[heap_[i].cell] = static_cast<std::uint32_t>(i);
      i = c;
    }
    heap_[i] = e;
    pos_[e.cell] = static_cast<std::uint32_t>(i);
  }
  void remove_at(std::size_t i) {
    const OpenEntry last = heap_.back();
    heap_.pop_back();
    if (i == heap_.size()) return;
    if (i > 0 && before(last, heap_[(i - 1) / 2]))
      up(i, last);
    else
      down(i, last);
  }

  std::uint32_t* pos_ = nullptr;
  std::vector<OpenEntry> heap_;
  std::vector<OpenEntry> tied_;
};

}  // namespace swarmmap::planning

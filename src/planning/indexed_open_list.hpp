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

#include "planning/open_heap.hpp"

namespace swarmmap::planning {

/// Position policy of IndexedOpenList: the heap slot of each cell, one uint32 per padded cell.
struct CellHeapPositions {
  std::uint32_t* pos = nullptr;
  void set(std::uint32_t cell, std::uint32_t slot) { pos[cell] = slot; }
};

class IndexedOpenList : public TiedOpenHeap<CellHeapPositions> {
 public:
  /// `pos` has one slot per cell; cells never pushed in this query may hold anything, since
  /// in_heap() is asked only of cells the caller knows are open.
  void begin(std::uint32_t* pos) { positions_.pos = pos, clear(); }
  bool in_heap(std::uint32_t cell) const { return positions_.pos[cell] != kNotInHeap; }
  /// Records that `cell` is open but held outside the list (the caller's next entry).
  void mark_outside(std::uint32_t cell) { positions_.set(cell, kNotInHeap); }
  /// Takes a cell in the heap out of it (it is then outside, as mark_outside).
  void take_out(std::uint32_t cell) {
    remove_at(positions_.pos[cell]);
    positions_.set(cell, kNotInHeap);
  }
  /// A cell in the heap whose (f, g) improved to e (e.f >= current_f by consistency): onto the
  /// stack when e.f == current_f, else moved up in place.
  void improve(OpenEntry e, double current_f) {
    const std::size_t i = positions_.pos[e.cell];
    if (e.f == current_f) {
      remove_at(i);
      push_tied(e);
    } else {
      up(i, e);  // a smaller (f, larger g) only moves up
    }
  }
};

}  // namespace swarmmap::planning

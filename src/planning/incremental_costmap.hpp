// An inflated costmap (costmap.hpp) kept from one planning query to the next and updated where
// the occupancy changed, instead of being inflated afresh: what a robot that replans on a growing
// map needs (Nav2's inflation layer also updates only the bounds that changed).
//
// Cells sit on a fixed lattice of integer indices (a map's global cells); each update hands over
// the occupancy of a window of that lattice, and the costmap over the window is then equal, cell
// by cell, to inflate() of that window's occupancy alone (every lattice cell outside the window
// counts as free, as it does for inflate). Only cells within the inflation reach of a changed
// cell are recomputed: a cell's cost depends only on the obstacles within r = ceil(inflation
// radius / cell) + 1 cells of it (farther ones give cost 0), so the exact distance transform of
// a changed block grown by r, cut back to the block, gives the same costs as the whole window's.
//
// Storage: a frame of lattice cells that grows in chunks to hold every window (never shrinks),
// with the occupancy and costs of each cell; changes are collected per chunk (kChunk cells
// square) and recomputed chunk row by chunk row. No allocation once warm (a frame that grows,
// or a changed block larger than any before, allocates).
#pragma once

#include <cstdint>

#include "core/grid.hpp"
#include "planning/costmap.hpp"

namespace swarmmap::planning {

class IncrementalCostmap {
 public:
  static constexpr int kChunk = 16;       ///< cells per side of a change-tracking chunk
  static constexpr int kGrowMargin = 64;  ///< a frame that must grow grows this much beyond

  struct Stats {
    std::int64_t updates = 0;
    std::int64_t changed_cells = 0;      ///< occupancy cells that differed from the last update
    std::int64_t recomputed_cells = 0;   ///< costs recomputed (every update together)
    std::int64_t transformed_cells = 0;  ///< cells the distance transforms ran over
    std::int64_t frame_growths = 0;
  };

  /// Error (swarmmap::Error) on invalid parameters, as inflate().
  explicit IncrementalCostmap(const InflationParams& params);

  /// The occupancy (nonzero = obstacle) of the window whose cell (0, 0) is lattice cell (x0, y0).
  void update(int x0, int y0, const Grid<std::uint8_t>& occupancy);
  /// The costmap over the last update's window (reshaped to it): inflate() of its occupancy.
  void window_costs(Grid<std::uint8_t>& out) const;

  const InflationParams& params() const { return params_; }
  /// Cells within which a change reaches: farther cells keep their cost.
  int reach_cells() const { return reach_; }
  const Stats& stats() const { return stats_; }

 private:
  void grow_to_hold(int x0, int y0, int x1, int y1);
  void mark_changed(int fx, int fy);  // frame cell changed: its reach must be redone
  void mark_dirty_box(int x0, int y0, int x1, int y1);  // frame cells [x0, x1) x [y0, y1)
  void recompute_dirty();
  void recompute(int x0, int y0, int x1, int y1);  // frame cells [x0, x1) x [y0, y1)

  InflationParams params_;
  int reach_ = 0;
  // The frame: lattice cells [fx0_, fx0_ + occ_.width()) x [fy0_, fy0_ + occ_.height()).
  int fx0_ = 0, fy0_ = 0;
  Grid<std::uint8_t> occ_, cost_;
  Grid<std::uint8_t> dirty_;  ///< per chunk of the frame: costs there must be recomputed
  bool any_dirty_ = false;
  // Obstacles of the frame lie in this box of frame cells (empty when x0 >= x1).
  int ox0_ = 0, oy0_ = 0, ox1_ = 0, oy1_ = 0;
  // The last window, in frame cells.
  int wx0_ = 0, wy0_ = 0, ww_ = 0, wh_ = 0;
  // Scratch of one recomputation.
  Grid<std::uint8_t> block_occ_, block_cost_;
  InflationScratch scratch_;
  Stats stats_;
};

}  // namespace swarmmap::planning

// The master's fused log-odds kept between fusions (issue 12, scale): the per-cell sums of
// team::fuse_log_odds, updated where a grid changed instead of resampled from every grid. A
// fusion of N robots' grids over the whole map costs N map areas of resampling; with the sums
// kept, it costs the areas each grid changed since the last fusion (its changed chunks,
// OccupancyGrid::changed_chunks_since) plus one pass over the cells to compare. The values are
// those of fuse_log_odds over the same grids: each grid's resampled contribution is kept per
// cell, a changed region's is resampled the same way (mapping::sum_log_odds, the same lattice
// centres) and its difference added to the integer sums, clamped only when read.
#pragma once

#include <cstdint>
#include <vector>

#include "core/grid.hpp"
#include "core/pose2.hpp"
#include "mapping/grid_merge.hpp"
#include "mapping/occupancy_grid.hpp"

namespace swarmmap::team {

/// The common-frame box (fused cells of cell_m) that every grid's `cells` box covers, the box
/// team::fuse_log_odds fuses over. Empty when every box is empty.
mapping::CellBox fusion_box(const std::vector<mapping::GridInFrame>& grids, double cell_m);

class FusionSums {
 public:
  /// Brings the sums up to `grids` (ids[i] names grids[i] from one call to the next; each
  /// grid's `cells` is its window). It starts afresh when the grids, their ids, frames or order
  /// differ from the last call, a grid's version went back, the fusion box shrank, or after
  /// reset(); otherwise (the box may grow) it resamples only the chunks each grid changed since
  /// the last call.
  /// Returns the common-frame cells whose value may have changed: the whole box after a fresh
  /// start (full() is then true), else the union of the regions resampled (maybe empty).
  mapping::CellBox update(const std::vector<mapping::GridInFrame>& grids,
                          const std::vector<int>& ids, const mapping::OccupancyGridConfig& config);
  /// The next update starts afresh (the caller's other inputs changed).
  void reset() { valid_ = false; }
  /// Whether the last update started afresh.
  bool full() const { return full_; }
  /// The fusion box of the last update.
  const mapping::CellBox& box() const { return box_; }
  /// The fused log-odds at common-frame cell (x, y): the sum clamped to the config's limits, 0
  /// outside box(). The value fuse_log_odds gives for the same grids.
  int log_odds(int x, int y) const;
  /// Cells of box() whose sum is not 0 (the fused grid would know them).
  std::int64_t nonzero_cells() const { return nonzero_; }

 private:
  struct Input {
    int id = 0;
    const mapping::OccupancyGrid* grid = nullptr;
    Pose2 frame;
    std::uint64_t version = 0;
    Grid<std::int16_t> part;  ///< this grid's resampled log-odds over box_
  };
  /// The grid's log-odds resampled over the common-frame cells of `region` (inside box_).
  Grid<std::int32_t> sample(const mapping::GridInFrame& g, const mapping::CellBox& region) const;
  void start(const std::vector<mapping::GridInFrame>& grids, const std::vector<int>& ids);
  /// The sums and parts moved into `box`, which holds box_ (new cells 0).
  void regrow(const mapping::CellBox& box);

  std::vector<Input> inputs_;
  mapping::CellBox box_;
  Grid<std::int32_t> sum_;
  double cell_m_ = 0.0;
  int lo_ = 0, hi_ = 0;
  std::int64_t nonzero_ = 0;
  bool valid_ = false;
  bool full_ = false;
};

}  // namespace swarmmap::team

// Several occupancy grids, each in its own frame, merged into one trinary map in a common frame:
// the log-odds of the cells that cover a point are summed over the grids (Thrun, Burgard & Fox,
// Probabilistic Robotics, eq. 9.7, each robot's readings being independent evidence), clamped to
// the first grid's limits and read with its thresholds (OccupancyGrid::state_of). The merged
// lattice is anchored at the common frame's origin with the first grid's cell size; each merged
// cell takes the log-odds of the cell holding its centre in every grid (nearest-neighbour
// resampling, as eval::score_map compares cells), so grids whose frames are offset by a
// fraction of a cell, or rotated, still merge. Used by the evaluator to score a team's maps
// together (runner/map_coverage.hpp); the poses are then the true frame placements.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "core/grid.hpp"
#include "core/pose2.hpp"
#include "mapping/map_geometry.hpp"
#include "mapping/occupancy_grid.hpp"

namespace swarmmap::mapping {

struct GridInFrame {
  const OccupancyGrid* grid = nullptr;
  CellBox cells;    ///< the cells to merge (global indices of `grid`), e.g. every cell it knows
  Pose2 to_common;  ///< the grid's frame in the common frame
};

/// The merged belief over the smallest window (in the common frame, cells of the first grid's
/// size, plus `pad` cells on each side) holding every grid's `cells` box. Empty geometry (0 x 0)
/// when every box is empty. Error when `grids` is empty or holds a null grid.
CellStateGrid merge_grids(const std::vector<GridInFrame>& grids, int pad = 1);

/// The log-odds (stored units, summed, not clamped) of `grids` at the centres of a common-frame
/// lattice of width x height cells of cell_m: out(x, y) sums, over the grids, the cell holding
/// centre(x, y) (m, common frame) where the grid's `cells` box holds it (nearest neighbour, as
/// merge_grids and team::fuse_log_odds resample). Each grid visits only the lattice cells its
/// box can reach, with its rotation's cosine and sine taken once, so the cost is the grids'
/// areas, not grids x lattice x (sin, cos); the values are those of sampling every lattice cell
/// in every grid with Pose2::inverse_transform.
template <class Centre>
Grid<std::int32_t> sum_log_odds(const std::vector<GridInFrame>& grids, int width, int height,
                                double cell_m, Centre centre) {
  Grid<std::int32_t> out(width, height, 0);
  if (width <= 0 || height <= 0) return out;
  const Vec2 o = centre(0, 0);  // lattice cell (0, 0)'s centre
  for (const GridInFrame& g : grids) {
    if (g.cells.empty()) continue;
    const double gc = g.grid->cell_m(), inv = 1.0 / gc;
    double lo_x = std::numeric_limits<double>::infinity(), lo_y = lo_x, hi_x = -lo_x, hi_y = -lo_x;
    for (const double cx : {g.cells.x0 * gc, g.cells.x1 * gc})
      for (const double cy : {g.cells.y0 * gc, g.cells.y1 * gc}) {
        const Vec2 p = g.to_common.transform({cx, cy});
        lo_x = std::min(lo_x, p.x), lo_y = std::min(lo_y, p.y);
        hi_x = std::max(hi_x, p.x), hi_y = std::max(hi_y, p.y);
      }
    // Two cells to spare: the exact test below decides; this only bounds the loops.
    const int xa = std::max(0, static_cast<int>(std::floor((lo_x - o.x) / cell_m)) - 2);
    const int ya = std::max(0, static_cast<int>(std::floor((lo_y - o.y) / cell_m)) - 2);
    const int xb = std::min(width, static_cast<int>(std::ceil((hi_x - o.x) / cell_m)) + 3);
    const int yb = std::min(height, static_cast<int>(std::ceil((hi_y - o.y) / cell_m)) + 3);
    if (xa >= xb || ya >= yb) continue;
    const Grid<std::int16_t> l = g.grid->log_odds_window(g.cells);
    // As Vec2::rotated(-yaw) computes them, so the sampled cells are the same.
    const double a = -g.to_common.yaw, cs = std::cos(a), sn = std::sin(a);
    const Vec2 t = g.to_common.position;
    for (int y = ya; y < yb; ++y)
      for (int x = xa; x < xb; ++x) {
        const Vec2 d = centre(x, y) - t;
        const double px = cs * d.x - sn * d.y, py = sn * d.x + cs * d.y;
        const int gx = static_cast<int>(std::floor(px * inv)),
                  gy = static_cast<int>(std::floor(py * inv));
        if (g.cells.contains(gx, gy)) out(x, y) += l(gx - g.cells.x0, gy - g.cells.y0);
      }
  }
  return out;
}

}  // namespace swarmmap::mapping

#include "mapping/grid_merge.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "core/error.hpp"

namespace swarmmap::mapping {

CellStateGrid merge_grids(const std::vector<GridInFrame>& grids, int pad) {
  if (grids.empty()) throw Error("grid merge: no grid");
  for (const GridInFrame& g : grids)
    if (!g.grid) throw Error("grid merge: a null grid");
  const OccupancyGrid& first = *grids.front().grid;
  const double c = first.cell_m();
  // The common-frame box of every grid's cells: the four corners of each box, transformed.
  double lo_x = std::numeric_limits<double>::infinity(), lo_y = lo_x, hi_x = -lo_x, hi_y = -lo_x;
  for (const GridInFrame& g : grids) {
    if (g.cells.empty()) continue;
    const double gc = g.grid->cell_m();
    for (const double cx : {g.cells.x0 * gc, g.cells.x1 * gc})
      for (const double cy : {g.cells.y0 * gc, g.cells.y1 * gc}) {
        const Vec2 p = g.to_common.transform({cx, cy});
        lo_x = std::min(lo_x, p.x), lo_y = std::min(lo_y, p.y);
        hi_x = std::max(hi_x, p.x), hi_y = std::max(hi_y, p.y);
      }
  }
  CellStateGrid out;
  if (!(lo_x <= hi_x)) {
    out.geometry.cell_m = c;
    return out;
  }
  const int x0 = static_cast<int>(std::floor(lo_x / c)) - pad;
  const int y0 = static_cast<int>(std::floor(lo_y / c)) - pad;
  const int x1 = static_cast<int>(std::ceil(hi_x / c)) + pad;
  const int y1 = static_cast<int>(std::ceil(hi_y / c)) + pad;
  out.geometry = {{x0 * c, y0 * c}, c, x1 - x0, y1 - y0};
  out.cells = Grid<CellState>(out.geometry.width, out.geometry.height, CellState::Unknown);
  const int lo = first.min_log_odds(), hi = first.max_log_odds();
  const MapGeometry& geo = out.geometry;
  const Grid<std::int32_t> sum = sum_log_odds(grids, geo.width, geo.height, c,
                                              [&geo](int x, int y) { return geo.center(x, y); });
  for (int y = 0; y < geo.height; ++y)
    for (int x = 0; x < geo.width; ++x)
      out.cells(x, y) = first.state_of(static_cast<std::int16_t>(std::clamp(sum(x, y), lo, hi)));
  return out;
}

}  // namespace swarmmap::mapping

#include "team/fusion.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"

namespace swarmmap::team {

mapping::OccupancyGrid fuse_log_odds(const std::vector<mapping::GridInFrame>& grids,
                                     const mapping::OccupancyGridConfig& config) {
  mapping::OccupancyGrid fused(config);
  const double c = fused.cell_m();
  // The common-frame box (fused cells) that every grid's cells box covers.
  mapping::CellBox box;
  for (const mapping::GridInFrame& g : grids) {
    if (g.grid == nullptr) throw Error("team fusion: a grid to fuse is null");
    if (g.cells.empty()) continue;
    const double gc = g.grid->cell_m();
    double lo_x = std::numeric_limits<double>::infinity(), lo_y = lo_x, hi_x = -lo_x, hi_y = -lo_x;
    for (int cx : {g.cells.x0, g.cells.x1})
      for (int cy : {g.cells.y0, g.cells.y1}) {
        const Vec2 p = g.to_common.transform({cx * gc, cy * gc});
        lo_x = std::min(lo_x, p.x);
        lo_y = std::min(lo_y, p.y);
        hi_x = std::max(hi_x, p.x);
        hi_y = std::max(hi_y, p.y);
      }
    box =
        box.united({static_cast<int>(std::floor(lo_x / c)), static_cast<int>(std::floor(lo_y / c)),
                    static_cast<int>(std::ceil(hi_x / c)), static_cast<int>(std::ceil(hi_y / c))});
  }
  if (box.empty()) return fused;
  Grid<std::int16_t> sum(box.x1 - box.x0, box.y1 - box.y0, 0);
  const int lo = fused.min_log_odds(), hi = fused.max_log_odds();
  for (int y = box.y0; y < box.y1; ++y)
    for (int x = box.x0; x < box.x1; ++x) {
      const Vec2 centre{(x + 0.5) * c, (y + 0.5) * c};
      int s = 0;
      for (const mapping::GridInFrame& g : grids) {
        if (g.cells.empty()) continue;
        const Vec2 p = g.to_common.inverse_transform(centre);
        const int gx = g.grid->cell_index(p.x), gy = g.grid->cell_index(p.y);
        if (g.cells.contains(gx, gy)) s += g.grid->log_odds(gx, gy);
      }
      sum(x - box.x0, y - box.y0) = static_cast<std::int16_t>(std::clamp(s, lo, hi));
    }
  fused.add_log_odds(box.x0, box.y0, sum);  // a fresh grid: adding is setting
  return fused;
}

}  // namespace swarmmap::team

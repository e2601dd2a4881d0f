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
  const Grid<std::int32_t> s =
      mapping::sum_log_odds(grids, box.x1 - box.x0, box.y1 - box.y0, c, [&](int x, int y) {
        return Vec2{(box.x0 + x + 0.5) * c, (box.y0 + y + 0.5) * c};
      });
  Grid<std::int16_t> sum(box.x1 - box.x0, box.y1 - box.y0, 0);
  const int lo = fused.min_log_odds(), hi = fused.max_log_odds();
  for (std::size_t i = 0; i < sum.cells().size(); ++i)
    sum.cells()[i] = static_cast<std::int16_t>(std::clamp(s.cells()[i], lo, hi));
  fused.add_log_odds(box.x0, box.y0, sum);  // a fresh grid: adding is setting
  return fused;
}

}  // namespace swarmmap::team

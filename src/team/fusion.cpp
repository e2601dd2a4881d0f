#include "team/fusion.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "team/fusion_sums.hpp"

namespace swarmmap::team {

mapping::OccupancyGrid fuse_log_odds(const std::vector<mapping::GridInFrame>& grids,
                                     const mapping::OccupancyGridConfig& config) {
  mapping::OccupancyGrid fused(config);
  const double c = fused.cell_m();
  // The common-frame box (fused cells) that every grid's cells box covers.
  const mapping::CellBox box = fusion_box(grids, c);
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

#include "runner/fused_map_check.hpp"

#include <algorithm>
#include <cmath>

namespace swarmmap::runner {

FusedMapCheck check_fused_map(const mapping::OccupancyGrid& fused, Vec2 origin_world,
                              const eval::MapTruth& truth,
                              const std::vector<eval::TrajectorySample>& trajectory,
                              const std::vector<double>& body_radius_m) {
  FusedMapCheck out;
  const Grid<std::uint8_t>& occ = truth.occupied.occupied;
  const double res = truth.occupied.resolution_m;
  const Vec2 o = truth.occupied.origin;
  const int w = occ.width(), h = occ.height();
  // Every truth cell a body covered at some sample (centre within radius plus one fused cell).
  Grid<std::uint8_t> swept(w, h, 0);
  const double c = fused.cell_m();
  for (const eval::TrajectorySample& s : trajectory) {
    const double r = (s.robot >= 0 && s.robot < static_cast<int>(body_radius_m.size())
                          ? body_radius_m[static_cast<std::size_t>(s.robot)]
                          : 0.0) +
                     c;
    const Vec2 p = s.truth.position;
    const int x0 = std::max(0, static_cast<int>(std::floor((p.x - r - o.x) / res)));
    const int x1 = std::min(w - 1, static_cast<int>(std::floor((p.x + r - o.x) / res)));
    const int y0 = std::max(0, static_cast<int>(std::floor((p.y - r - o.y) / res)));
    const int y1 = std::min(h - 1, static_cast<int>(std::floor((p.y + r - o.y) / res)));
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x)
        if ((Vec2{o.x + (x + 0.5) * res, o.y + (y + 0.5) * res} - p).norm() <= r) swept(x, y) = 1;
  }
  const mapping::CellBox& b = fused.window();
  for (int y = b.y0; y < b.y1; ++y)
    for (int x = b.x0; x < b.x1; ++x) {
      const mapping::CellState st = fused.state(x, y);
      if (st == mapping::CellState::Unknown) continue;
      ++out.known_cells;
      if (st != mapping::CellState::Occupied) continue;
      ++out.occupied_cells;
      const Vec2 p = origin_world + Vec2{(x + 0.5) * c, (y + 0.5) * c};
      const int tx = static_cast<int>(std::floor((p.x - o.x) / res));
      const int ty = static_cast<int>(std::floor((p.y - o.y) / res));
      if (!occ.in_bounds(tx, ty) || occ(tx, ty) != 0) continue;
      if (truth.mixed.in_bounds(tx, ty) && truth.mixed(tx, ty) != 0) continue;
      ++out.false_occupied_cells;
      if (swept(tx, ty)) ++out.phantom_cells;
    }
  return out;
}

}  // namespace swarmmap::runner

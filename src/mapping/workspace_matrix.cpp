#include "mapping/workspace_matrix.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"

namespace swarmmap::mapping {

WorkspaceMatrix build_workspace(const std::vector<Vec2>& points, const WorkspaceSpec& spec) {
  if (!(spec.cell_m > 0)) throw Error("workspace: cell size must be > 0 m");
  if ((spec.width_cells && *spec.width_cells <= 0) ||
      (spec.height_cells && *spec.height_cells <= 0))
    throw Error("workspace: width and height must be > 0 cells");
  WorkspaceMatrix m;
  m.cell_m = spec.cell_m;
  Vec2 lo{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  Vec2 hi{-lo.x, -lo.y};
  for (const Vec2& p : points) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
  }
  if (points.empty()) lo = hi = Vec2{0, 0};
  m.origin = spec.origin ? *spec.origin
                         : Vec2{std::floor(lo.x / spec.cell_m) * spec.cell_m,
                                std::floor(lo.y / spec.cell_m) * spec.cell_m};
  auto cells_to = [&](double extent) {
    return std::max(1, static_cast<int>(std::floor(extent / spec.cell_m)) + 1);
  };
  const int w = spec.width_cells ? *spec.width_cells : cells_to(hi.x - m.origin.x);
  const int h = spec.height_cells ? *spec.height_cells : cells_to(hi.y - m.origin.y);
  m.cells = Grid<std::uint8_t>(w, h, 0);
  for (const Vec2& p : points) {
    const double fx = std::floor((p.x - m.origin.x) / spec.cell_m);
    const double fy = std::floor((p.y - m.origin.y) / spec.cell_m);
    if (fx < 0 || fy < 0 || fx >= w || fy >= h) {
      ++m.dropped_points;
      continue;
    }
    m.cells(static_cast<int>(fx), static_cast<int>(fy)) = 1;
  }
  return m;
}

}  // namespace swarmmap::mapping

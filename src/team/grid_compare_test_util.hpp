// Shared by the team tests: how many cells two occupancy grids disagree on (exact log-odds),
// over the union of their known windows.
#pragma once

#include "mapping/occupancy_grid.hpp"

namespace swarmmap::team {

inline int differing_cells(const mapping::OccupancyGrid& a, const mapping::OccupancyGrid& b) {
  const mapping::CellBox box = a.window().united(b.window());
  int n = 0;
  for (int y = box.y0; y < box.y1; ++y)
    for (int x = box.x0; x < box.x1; ++x) n += a.log_odds(x, y) != b.log_odds(x, y);
  return n;
}

}  // namespace swarmmap::team

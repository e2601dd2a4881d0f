// Line of sight between cell centres on a grid, exact in integers: the segment visits every
// cell whose interior it crosses, and where it passes exactly through a cell corner it also
// visits the two side cells there, so a clear line never squeezes between two diagonal
// obstacles (consistent with 8-connected moves without corner cutting).
#pragma once

#include <cstdlib>

#include "planning/grid_map.hpp"
#include "planning/plan_types.hpp"

namespace swarmmap::planning {

/// Calls visit(x, y) for every cell the segment a -> b touches, in order, a and b included;
/// stops early when visit returns false. Returns false iff stopped early.
template <typename Visit>
bool traverse_segment(Cell a, Cell b, Visit&& visit) {
  const int dx = b.x - a.x, dy = b.y - a.y;
  const int sx = (dx > 0) - (dx < 0), sy = (dy > 0) - (dy < 0);
  const long long ax = std::abs(dx), ay = std::abs(dy);
  int x = a.x, y = a.y;
  if (!visit(x, y)) return false;
  long long ix = 0, iy = 0;  // vertical / horizontal cell boundaries crossed so far
  while (ix < ax || iy < ay) {
    // Next crossings at t = (2 ix + 1) / (2 ax) and (2 iy + 1) / (2 ay): compare cross-multiplied.
    const long long tx = (2 * ix + 1) * ay, ty = (2 * iy + 1) * ax;
    if (ix < ax && (iy >= ay || tx < ty)) {
      x += sx, ++ix;
    } else if (iy < ay && (ix >= ax || ty < tx)) {
      y += sy, ++iy;
    } else {  // through a corner
      if (!visit(x + sx, y) || !visit(x, y + sy)) return false;
      x += sx, y += sy, ++ix, ++iy;
    }
    if (!visit(x, y)) return false;
  }
  return true;
}

/// True when every cell the segment touches is passable.
inline bool line_of_sight(const GridMap& map, Cell a, Cell b) {
  return traverse_segment(a, b, [&](int x, int y) { return map.passable({x, y}); });
}

/// Number of impassable (or outside) cells the segment touches (PSO's collision measure).
inline int blocked_cells_on_segment(const GridMap& map, Cell a, Cell b) {
  int n = 0;
  traverse_segment(a, b, [&](int x, int y) {
    n += map.passable({x, y}) ? 0 : 1;
    return true;
  });
  return n;
}

}  // namespace swarmmap::planning

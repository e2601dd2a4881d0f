// Exact traversal of the grid cells a segment crosses (Amanatides & Woo, "A Fast Voxel Traversal
// Algorithm for Ray Tracing", Eurographics 1987), in integer arithmetic.
//
// Coordinates are in CELL units: cell (i, j) covers [i, i+1) x [j, j+1). The end points are
// rounded to fixed point (kRayFixedBits fractional bits, 1/65536 of a cell: 0.4 um for 2.5 cm
// cells); from then on every decision is an exact integer comparison, so the walk visits exactly
// |i_b - i_a| + |j_b - j_a| + 1 cells, starts in a's cell and ends in b's cell, whatever the
// direction. That is what lets OccupancyGrid walk a ray with no bounds test per cell once the
// scan's bounding box is stored. A&W's choice "next boundary in x or in y" compares
// t_max_x = f_x / |dx| with t_max_y = f_y / |dy| (f = distance to the next boundary); here the
// sign of err = f_y |dx| - f_x |dy| does the same without a division. A segment through a cell
// corner exactly (err = 0) steps in y first: it visits one of the two side cells, as A&W does.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstdlib>

#include "core/vec2.hpp"

namespace swarmmap::mapping {

inline constexpr int kRayFixedBits = 16;

/// The set-up of one traversal. After the start cell (i0, j0), `steps` moves follow; each moves
/// by step_x in x when err > 0, else by step_y in y, and updates err as below.
struct RayWalk {
  int i0 = 0, j0 = 0;  ///< start cell
  int steps = 0;       ///< moves after the start cell (cells visited = steps + 1)
  int step_x = 0;      ///< -1, 0 or +1
  int step_y = 0;      ///< -1, 0 or +1
  std::int64_t err = 0;
  std::int64_t err_x = 0;  ///< subtracted from err on an x move: |dy| << kRayFixedBits
  std::int64_t err_y = 0;  ///< added to err on a y move: |dx| << kRayFixedBits
};

/// Fixed-point value of a coordinate in cell units (rounded to nearest).
inline std::int64_t to_ray_fixed(double cells) {
  return std::llround(cells * static_cast<double>(std::int64_t{1} << kRayFixedBits));
}

/// Prepares the walk from a to b (cell units). Segments longer than 2^20 cells are outside the
/// integer range this is exact for (err stays below 2^53); callers keep rays far shorter.
inline RayWalk prepare_ray_walk(Vec2 a, Vec2 b) {
  constexpr std::int64_t one = std::int64_t{1} << kRayFixedBits;
  const std::int64_t ax = to_ray_fixed(a.x), ay = to_ray_fixed(a.y);
  const std::int64_t bx = to_ray_fixed(b.x), by = to_ray_fixed(b.y);
  RayWalk w;
  // Arithmetic shift = floor division by 2^bits, also for negative coordinates (C++20).
  w.i0 = static_cast<int>(ax >> kRayFixedBits);
  w.j0 = static_cast<int>(ay >> kRayFixedBits);
  const int i1 = static_cast<int>(bx >> kRayFixedBits);
  const int j1 = static_cast<int>(by >> kRayFixedBits);
  w.steps = std::abs(i1 - w.i0) + std::abs(j1 - w.j0);
  const std::int64_t dx = bx - ax, dy = by - ay;
  const std::int64_t adx = dx < 0 ? -dx : dx, ady = dy < 0 ? -dy : dy;
  w.step_x = dx > 0 ? 1 : (dx < 0 ? -1 : 0);
  w.step_y = dy > 0 ? 1 : (dy < 0 ? -1 : 0);
  // Distance to the first boundary crossed on each axis; a full cell on an axis the segment does
  // not move along, so that err never picks it (err = one * |dx| > 0 when dy = 0, and
  // -one * |dy| < 0 when dx = 0).
  const std::int64_t cell_x = static_cast<std::int64_t>(w.i0) << kRayFixedBits;
  const std::int64_t cell_y = static_cast<std::int64_t>(w.j0) << kRayFixedBits;
  const std::int64_t fx = dx > 0 ? cell_x + one - ax : (dx < 0 ? ax - cell_x : one);
  const std::int64_t fy = dy > 0 ? cell_y + one - ay : (dy < 0 ? ay - cell_y : one);
  w.err = fy * adx - fx * ady;
  w.err_x = ady << kRayFixedBits;
  w.err_y = adx << kRayFixedBits;
  return w;
}

/// Calls visit(i, j) for every cell from a's to b's, in order, but stops at the first cell for
/// which visit(i, j) returns true; returns whether one did (a, b in cell units).
template <typename Visit>
bool traverse_cells_until(Vec2 a, Vec2 b, Visit&& visit) {
  RayWalk w = prepare_ray_walk(a, b);
  int i = w.i0, j = w.j0;
  if (visit(i, j)) return true;
  for (int k = 0; k < w.steps; ++k) {
    if (w.err > 0) {
      i += w.step_x;
      w.err -= w.err_x;
    } else {
      j += w.step_y;
      w.err += w.err_y;
    }
    if (visit(i, j)) return true;
  }
  return false;
}

/// Calls visit(i, j) for every cell from a's to b's, in order (a, b in cell units).
template <typename Visit>
void traverse_cells(Vec2 a, Vec2 b, Visit&& visit) {
  traverse_cells_until(a, b, [&visit](int i, int j) {
    visit(i, j);
    return false;
  });
}

}  // namespace swarmmap::mapping

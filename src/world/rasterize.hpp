// Ground truth as a grid: which cells of a given size any obstacle overlaps, and how much of the
// arena is free. For evaluation (map cell accuracy), grid planners and the --info summary.
#pragma once

#include "world/world.hpp"

namespace swarmmap::world {

/// The occupancy grid of the world at resolution_m (> 0): a cell is occupied when its square
/// overlaps any obstacle footprint (arena walls included) with positive area. The grid covers
/// World::bounds() from its lower-left corner. When the world has a source_grid of the same
/// resolution that grid is returned unchanged (its exact cells).
SourceGrid rasterize(const World& world, double resolution_m);
/// The same on the lattice through `anchor` (world frame, m): cell edges at anchor + k
/// resolution_m, the grid covering World::bounds() from the last edge at or below its corner.
/// For scoring a map whose cells are anchored elsewhere than the world's corner (a robot's grid
/// is anchored at its start): its cells and the truth's then cover the same squares. A world
/// with a source_grid of the same resolution still returns that grid unchanged.
SourceGrid rasterize(const World& world, double resolution_m, Vec2 anchor);

/// Free area (m^2): the arena interior (or, without an arena, the source grid's extent, or the
/// world bounds) minus the area covered by obstacles. For a source-grid world the exact count of
/// free cells; otherwise the centres of a fine sampling grid (the interior's longer side / 2000)
/// are tested, so the error is below 0.1 % of the perimeter of obstacles times that step.
double free_area(const World& world);

}  // namespace swarmmap::world

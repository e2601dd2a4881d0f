// Greedy merging of occupied grid cells into axis-aligned rectangles, so that a 512 x 512 map
// becomes a few thousand static bodies rather than one per cell. Every occupied cell is in
// exactly one rectangle, and no rectangle covers a free cell.
#pragma once

#include <cstdint>
#include <vector>

#include "core/grid.hpp"
#include "world/world.hpp"

namespace swarmmap::world {

/// A rectangle of cells [x, x + w) x [y, y + h), in cell indices.
struct CellRect {
  int x = 0, y = 0, w = 0, h = 0;
  bool operator==(const CellRect&) const = default;
};

/// Scans rows from y = 0 upward; at each uncovered occupied cell takes the longest run of
/// uncovered occupied cells to the right, then grows it row by row while the whole run stays
/// occupied and uncovered. Cells with a non-zero value count as occupied. O(cells x run length).
std::vector<CellRect> merge_rectangles(const Grid<std::uint8_t>& occupied);

/// The rectangles of a source grid as world boxes (named "cells_x_y_wxh", height height_m).
std::vector<OrientedBox> grid_boxes(const SourceGrid& grid, double height_m);

}  // namespace swarmmap::world

// What a map cell is believed to be, and where a rectangular window of cells lies in its frame.
// Shared by every map kind (mapping/), the explorers that read maps (explore/) and the scoring
// against the truth (eval/): a map hands out a Grid<CellState> over a MapGeometry, and nobody
// downstream needs to know how the map came by it (log-odds, points, fusion).
#pragma once

#include <cmath>
#include <cstdint>

#include "core/grid.hpp"
#include "core/vec2.hpp"

namespace swarmmap::mapping {

/// Trinary cell belief (ROS map_server's three values).
enum class CellState : std::uint8_t { Unknown = 0, Free = 1, Occupied = 2 };

/// A window of square cells: cell (x, y) covers [origin + (x, y) * cell, origin + (x+1, y+1) *
/// cell) in the map's frame (m). x grows east (column), y grows north (row from the SOUTH).
struct MapGeometry {
  Vec2 origin_m;        ///< frame position of the lower-left corner of cell (0, 0) (m)
  double cell_m = 0.0;  ///< edge of one cell (m)
  int width = 0;        ///< cells
  int height = 0;       ///< cells

  bool in_bounds(int x, int y) const { return x >= 0 && y >= 0 && x < width && y < height; }
  /// The cell holding frame point p (may lie outside the window).
  int cell_x(double px) const { return static_cast<int>(std::floor((px - origin_m.x) / cell_m)); }
  int cell_y(double py) const { return static_cast<int>(std::floor((py - origin_m.y) / cell_m)); }
  /// Frame position of the centre of cell (x, y) (m).
  Vec2 center(int x, int y) const {
    return {origin_m.x + (x + 0.5) * cell_m, origin_m.y + (y + 0.5) * cell_m};
  }
  bool operator==(const MapGeometry&) const = default;
};

/// A snapshot of a map's beliefs over its geometry.
struct CellStateGrid {
  MapGeometry geometry;
  Grid<CellState> cells;  ///< geometry.width x geometry.height
  CellState at(int x, int y) const {
    return geometry.in_bounds(x, y) ? cells(x, y) : CellState::Unknown;
  }
};

}  // namespace swarmmap::mapping

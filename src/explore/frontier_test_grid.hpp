// Hand-drawn CellStateGrids for the frontier explorer's tests: one string per row, the NORTH row
// first (as the grid is drawn on paper); '.' free, '#' occupied, '?' unknown.
#pragma once

#include <string>
#include <vector>

#include "mapping/map_geometry.hpp"

namespace swarmmap::explore::testing {

inline mapping::CellStateGrid draw_grid(const std::vector<std::string>& rows, double cell_m = 0.1,
                                        Vec2 origin_m = {0.0, 0.0}) {
  const int h = static_cast<int>(rows.size());
  const int w = static_cast<int>(rows.front().size());
  mapping::CellStateGrid g;
  g.geometry = {origin_m, cell_m, w, h};
  g.cells = Grid<mapping::CellState>(w, h, mapping::CellState::Unknown);
  for (int r = 0; r < h; ++r)
    for (int x = 0; x < w; ++x) {
      const char c = rows[static_cast<std::size_t>(r)][static_cast<std::size_t>(x)];
      g.cells(x, h - 1 - r) = c == '.'   ? mapping::CellState::Free
                              : c == '#' ? mapping::CellState::Occupied
                                         : mapping::CellState::Unknown;
    }
  return g;
}

/// The centre of cell (x, y) of g (m).
inline Vec2 centre(const mapping::CellStateGrid& g, int x, int y) {
  return g.geometry.center(x, y);
}

}  // namespace swarmmap::explore::testing

// The 6 x 5 "pocket" world of 0.1 m cells that the map-scoring tests (eval) and the map-error
// plot tests (report) both count by hand. Rows from the south; the start is in cell (1, 1);
// cells (4, 2) and (4, 3) are free but walled off. Reachable: (1..3, 1), (1..2, 2), (1..2, 3) =
// 7 cells. Surface (occupied with a reachable 8-neighbour): row 0 x 0..4, (0, 1), (4, 1),
// (0, 2), (3, 2), (0, 3), (3, 3), row 4 x 0..3 = 15 cells.
#pragma once

#include <cstdint>

#include "core/grid.hpp"
#include "world/ros_map.hpp"

namespace swarmmap::eval {

inline world::World pocket_world() {
  const char* rows[5] = {"111111", "100011", "100101", "100101", "111111"};  // south first
  world::SourceGrid g;
  g.occupied = Grid<std::uint8_t>(6, 5, 0);
  for (int y = 0; y < 5; ++y)
    for (int x = 0; x < 6; ++x) g.occupied(x, y) = rows[y][x] == '1';
  g.resolution_m = 0.1;
  g.origin = {0, 0};
  return world::world_from_grid(g, 0.0, 0.5);
}

}  // namespace swarmmap::eval

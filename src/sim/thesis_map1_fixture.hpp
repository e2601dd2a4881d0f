// Map 1 of the thesis built in code (arena 5 x 5 m, ten walls, three boxes; values from
// ../shared/thesis/maps.yaml), for the simulator's tests and benchmarks, so that they do not
// depend on the world loader. Walls: 0.08 m thick, 0.10 m high; boxes 0.3 m, 0.3 m high.
#pragma once

#include <fmt/format.h>

#include "world/world.hpp"

namespace swarmmap::sim {

inline world::World thesis_map1_world() {
  world::World w;
  w.name = "thesis-map1 (built in code)";
  w.arena = world::Arena{{0, 0}, 5.0, 5.0, 0.1, 0.1};
  const double walls[10][4] = {{0.58, -1.09, 0, 1},
                               {-2.13, -0.49999, 1.5708, 4},
                               {-1.09, 1.46, 0, 2},
                               {-0.03, -2.32, 0, 1},
                               {-0.130006, 0.49001, 1.5708, 2},
                               {0.33, -0.48, 0, 1},
                               {0.300002, 1.50001, 1.5708, 2},
                               {0.76, 0.46, 0, 1},
                               {-0.91, 2.46, 0, 3.2},
                               {0.65999, 1.5, 1.5708, 2}};
  for (int i = 0; i < 10; ++i) {
    world::OrientedBox b;
    b.name = fmt::format("wall({})", i);
    b.center = {walls[i][0], walls[i][1]};
    b.yaw = walls[i][2];
    b.length = walls[i][3];
    b.thickness = 0.08;
    b.surface.height_m = 0.10;
    w.walls.push_back(b);
  }
  const double boxes[3][3] = {{-0.632595, -1.325, 0.523599},
                              {1.38219, -0.0347126, 0.523599},
                              {1.76719, -1.75155, -4.69282e-06}};
  for (int i = 0; i < 3; ++i) {
    world::OrientedBox b;
    b.name = fmt::format("box({})", i);
    b.center = {boxes[i][0], boxes[i][1]};
    b.yaw = boxes[i][2];
    b.length = 0.3;
    b.thickness = 0.3;
    b.surface.height_m = 0.3;
    w.boxes.push_back(b);
  }
  return w;
}

}  // namespace swarmmap::sim

#include "report/ros_map_export.hpp"

#include "core/error.hpp"

namespace swarmmap::report {

Grid<world::MapCell> to_map_cells(const mapping::CellStateGrid& map) {
  const int w = map.geometry.width, h = map.geometry.height;
  Grid<world::MapCell> out(w, h, world::MapCell::Unknown);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      switch (map.cells(x, y)) {
        case mapping::CellState::Free:
          out(x, y) = world::MapCell::Free;
          break;
        case mapping::CellState::Occupied:
          out(x, y) = world::MapCell::Occupied;
          break;
        case mapping::CellState::Unknown:
          break;
      }
    }
  return out;
}

void write_cell_state_map(const std::string& yaml_path, const mapping::CellStateGrid& map,
                          Vec2 offset) {
  if (map.geometry.width <= 0 || map.geometry.height <= 0)
    throw Error(yaml_path, 0, "cannot write an empty map");
  world::write_ros_map(yaml_path, to_map_cells(map), map.geometry.cell_m,
                       map.geometry.origin_m + offset);
}

}  // namespace swarmmap::report

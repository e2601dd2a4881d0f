// A map's trinary belief (mapping::CellStateGrid, any map kind) as a ROS map_server map: the
// conversion to world::MapCell (Free -> 0 -> PGM 254, Occupied -> 100 -> PGM 0, Unknown -> -1 ->
// PGM 205) and world::write_ros_map (mode trinary, occupied_thresh 0.65, free_thresh 0.196, as
// map_saver writes). world::load_ros_map reads the result back cell for cell. The map's own
// thresholds (mapping::OccupancyGridConfig) decide the three states before this point.
#pragma once

#include <string>

#include "core/grid.hpp"
#include "core/vec2.hpp"
#include "mapping/map_geometry.hpp"
#include "world/ros_map_writer.hpp"

namespace swarmmap::report {

/// Cell for cell, same indices (x east, y row from the south).
Grid<world::MapCell> to_map_cells(const mapping::CellStateGrid& map);

/// Writes NAME.yaml + NAME.pgm. `offset` is added to the map's origin: the start offset that moves
/// a map from the robot's frame into the world's (yaw 0), or (0, 0) to keep the robot's frame.
void write_cell_state_map(const std::string& yaml_path, const mapping::CellStateGrid& map,
                          Vec2 offset = {});

}  // namespace swarmmap::report

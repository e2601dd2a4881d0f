// Writes an occupancy grid as a ROS map_server map: NAME.pgm (binary P5, row 0 = the NORTH row,
// as image files run) and NAME.yaml (image, resolution, origin [x, y, 0], negate 0,
// occupied_thresh 0.65, free_thresh 0.196, mode trinary). Trinary values as map_server reads
// them: occupied 0 (black), free 254, unknown 205. Both files are written atomically, so an
// interrupted run never leaves a half map. read_ros_map reads them back.
#pragma once

#include <cstdint>
#include <string>

#include "core/grid.hpp"
#include "core/vec2.hpp"

namespace swarmmap::world {

enum class MapCell : std::int8_t { Unknown = -1, Free = 0, Occupied = 100 };

/// `cells` (x = column from the west, y = row from the SOUTH), `resolution_m` per cell, `origin`
/// = world position of the lower-left corner of cell (0, 0). yaml_path ends in .yaml; the PGM
/// goes beside it with the same stem.
void write_ros_map(const std::string& yaml_path, const Grid<MapCell>& cells, double resolution_m,
                   Vec2 origin);

}  // namespace swarmmap::world

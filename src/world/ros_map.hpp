// ROS map_server maps: a YAML file (image, resolution, origin [x, y, yaw], negate,
// occupied_thresh, free_thresh, mode) naming a PGM or PNG image. Occupied cells become static
// boxes (merged into rectangles) and are kept exactly in World::source_grid.
// Semantics as map_server documents them: p = (max - v) / max (or v / max when negate), a cell is
// occupied when p > occupied_thresh; "raw" mode reads v itself as occupancy percent.
// Unknown cells (between the thresholds) are not obstacles.
#pragma once

#include <string>
#include <vector>

#include "core/config.hpp"
#include "world/world.hpp"

namespace swarmmap::world {

struct RosMapOptions {
  double obstacle_height_m = 0.5;  ///< height given to the boxes made from occupied cells
};

/// Reads the map described by an already parsed ROS map YAML (root must have `image`).
/// Warnings (an origin yaw, a mode that changes nothing) are appended to `warnings`.
World read_ros_map(ConfigNode root, const RosMapOptions& opt, std::vector<std::string>& warnings);
World load_ros_map(const std::string& yaml_path, const RosMapOptions& opt,
                   std::vector<std::string>& warnings);

/// The world of an occupancy bitmap: boxes merged from its occupied cells, grid kept.
/// When yaw != 0 the boxes are rotated about origin and no source_grid is kept.
World world_from_grid(SourceGrid grid, double yaw, double obstacle_height_m);

}  // namespace swarmmap::world

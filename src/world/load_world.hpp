// One entry point for every world source, by extension:
//   .yaml/.yml  a swarmmap world (world_yaml.hpp), or a ROS map_server map when the file has an
//               `image` key (ros_map.hpp)
//   .wbt        a Webots world (wbt_world.hpp)
//   .png/.pgm   a Stage-style bitmap (bitmap_world.hpp); needs its size in metres
//   .map        a Moving AI map (movingai_map.hpp) with cells of cell_size_m; its blocked cells
//               also become merged boxes (rectangle_merge.hpp)
#pragma once

#include <string>
#include <vector>

#include "world/world.hpp"

namespace swarmmap::world {

struct LoadOptions {
  double bitmap_width_m = 0.0;  ///< .png/.pgm bitmaps: size of the picture (m)
  double bitmap_height_m = 0.0;
  bool bitmap_boundary = false;    ///< .png/.pgm: a wall around the picture (BitmapOptions)
  double cell_size_m = 1.0;        ///< Moving AI .map: size of one cell (m)
  double obstacle_height_m = 0.5;  ///< height of boxes made from bitmap and grid cells (m)
};

struct LoadedWorld {
  World world;
  std::vector<std::string> warnings;  ///< "file:line: what" for everything skipped
};

/// Error(file, line, what) for a missing file, an unknown extension or any bad content.
LoadedWorld load_world(const std::string& path, const LoadOptions& opt = {});

/// Parses "WxH" (metres, e.g. "16x16" or "12.5x8") for --size; Error naming the flag otherwise.
void parse_size(const std::string& text, double& width_m, double& height_m);

}  // namespace swarmmap::world

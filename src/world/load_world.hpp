// One entry point for every world source, by extension:
//   .yaml/.yml  a swarmmap world (world_yaml.hpp), or a ROS map_server map when the file has an
//               `image` key (ros_map.hpp)
//   .wbt        a Webots world (wbt_world.hpp)
//   .png/.pgm   a Stage-style bitmap (bitmap_world.hpp); needs its size in metres or its
//               resolution in m/pixel
//   .world      a Stage worldfile (stage_world.hpp): its floorplan bitmap and robot poses
//   .map        a Moving AI map (movingai_map.hpp) with cells of cell_size_m; its blocked cells
//               also become merged boxes (rectangle_merge.hpp)
#pragma once

#include <string>
#include <vector>

#include "core/config_table.hpp"
#include "world/world.hpp"

namespace swarmmap::world {

struct LoadOptions {
  double bitmap_width_m = 0.0;  ///< .png/.pgm bitmaps: size of the picture (m)
  double bitmap_height_m = 0.0;
  double bitmap_resolution_m = 0.0;  ///< .png/.pgm: m per pixel instead of a size (0 = unset)
  bool bitmap_boundary = false;      ///< .png/.pgm: a wall around the picture (BitmapOptions)
  double cell_size_m = 1.0;          ///< Moving AI .map: size of one cell (m)
  double obstacle_height_m = 0.5;    ///< height of boxes made from bitmap and grid cells (m)
};

struct LoadedWorld {
  World world;
  std::vector<std::string> warnings;  ///< "file:line: what" for everything skipped
};

/// Error(file, line, what) for a missing file, an unknown extension or any bad content.
LoadedWorld load_world(const std::string& path, const LoadOptions& opt = {});

/// Parses "WxH" (metres, e.g. "16x16" or "12.5x8") for --size; Error naming the flag otherwise.
void parse_size(const std::string& text, double& width_m, double& height_m);

/// The command-line options of `world` and `probe`: --size WxH and --resolution M (bitmaps),
/// --cell M (Moving AI maps); empty / <= 0 = not given. An option for another kind of world is
/// an Error naming the flag (refused, not ignored); a bitmap needs --size or --resolution.
LoadOptions load_options_from_flags(const std::string& path, const std::string& size,
                                    double resolution_m, double cell_m);

/// The kinds of world that take load options.
enum class GridWorldKind { None, Bitmap, MovingAi };
/// By extension (case-insensitive): .png/.pgm bitmap, .map Moving AI, anything else None.
GridWorldKind grid_world_kind(const std::string& path);

/// The options a bitmap takes from a scenario's `world:` mapping (docs/scenarios.md): size_m
/// [W, H] or resolution_m (m/pixel), and boundary. size_m and resolution_m are written only when
/// set, so that a resolved file gives the one the scenario gave.
const ConfigTable<LoadOptions>& bitmap_load_table();
/// The options a Moving AI map takes: cell_m.
const ConfigTable<LoadOptions>& movingai_load_table();

/// A world as a scenario names it: `world: PATH`, or `world: {file: PATH, KEY: VALUE...}` with
/// the keys of the tables above (each only for its kind of world: an Error at its line
/// otherwise). A relative file is resolved against base_dir. A bitmap needs size_m or
/// resolution_m (not both).
struct WorldSource {
  std::string path;
  LoadOptions options;
};
WorldSource read_world_source(ConfigNode n, const std::string& base_dir);
/// `world:` as scenario.resolved.yaml writes it: the plain path for worlds without options,
/// else the mapping with every option of its kind.
YAML::Node world_source_yaml(const WorldSource& source);

}  // namespace swarmmap::world

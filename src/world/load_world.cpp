#include "world/load_world.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>

#include "core/config.hpp"
#include "core/error.hpp"
#include "core/open_failure.hpp"
#include "core/text.hpp"
#include "world/bitmap_world.hpp"
#include "world/movingai_map.hpp"
#include "world/rectangle_merge.hpp"
#include "world/ros_map.hpp"
#include "world/wbt_world.hpp"
#include "world/world_yaml.hpp"

namespace swarmmap::world {

LoadedWorld load_world(const std::string& path, const LoadOptions& opt) {
  namespace fs = std::filesystem;
  if (!fs::exists(path)) throw Error(path, 0, open_failure_reason(path));
  if (fs::is_directory(path)) throw Error(path, 0, "is a directory, not a world file");
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  LoadedWorld out;
  if (ext == ".yaml" || ext == ".yml") {
    ConfigNode root = ConfigNode::load_file(path);
    if (!root.is_map()) throw root.error("expected a world (a mapping of keys to values)");
    if (root.has("image")) {
      RosMapOptions ro;
      ro.obstacle_height_m = opt.obstacle_height_m;
      out.world = read_ros_map(root, ro, out.warnings);
    } else {
      out.world = read_world_yaml(root);
    }
  } else if (ext == ".wbt") {
    out.world = load_wbt_world(path, out.warnings);
  } else if (ext == ".png" || ext == ".pgm") {
    BitmapOptions bo;
    bo.width_m = opt.bitmap_width_m;
    bo.height_m = opt.bitmap_height_m;
    bo.obstacle_height_m = opt.obstacle_height_m;
    bo.boundary = opt.bitmap_boundary;
    out.world = load_bitmap_world(path, bo);
  } else if (ext == ".map") {
    if (!(opt.cell_size_m > 0) || !std::isfinite(opt.cell_size_m))
      throw Error(path, 0, fmt::format("cell size {} m must be positive", opt.cell_size_m));
    out.world = load_movingai_map(path, opt.cell_size_m);
    // The reader keeps only the cells; the simulator needs bodies: merged rectangles.
    out.world.boxes = grid_boxes(*out.world.source_grid, opt.obstacle_height_m);
  } else {
    throw Error(path, 0,
                fmt::format("unknown world type {} (expected .yaml, .wbt, .map, .png, .pgm)",
                            quote_text(ext)));
  }
  return out;
}

void parse_size(const std::string& text, double& w, double& h) {
  const auto x = text.find_first_of("xX");
  auto num = [&](const std::string& s, double& v) {
    std::size_t used = 0;
    try {
      v = std::stod(s, &used);
    } catch (...) {
      used = 0;
    }
    return used == s.size() && !s.empty() && std::isfinite(v) && v > 0;
  };
  if (x == std::string::npos || !num(text.substr(0, x), w) || !num(text.substr(x + 1), h))
    throw Error(
        fmt::format("--size {}: expected WIDTHxHEIGHT in metres, e.g. 16x16", quote_text(text)));
}

}  // namespace swarmmap::world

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
#include "world/stage_world.hpp"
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
    bo.resolution_m = opt.bitmap_resolution_m;
    bo.obstacle_height_m = opt.obstacle_height_m;
    bo.boundary = opt.bitmap_boundary;
    out.world = load_bitmap_world(path, bo, &out.warnings);
  } else if (ext == ".map") {
    if (!(opt.cell_size_m > 0) || !std::isfinite(opt.cell_size_m))
      throw Error(path, 0, fmt::format("cell size {} m must be positive", opt.cell_size_m));
    out.world = load_movingai_map(path, opt.cell_size_m);
    // The reader keeps only the cells; the simulator needs bodies: merged rectangles.
    out.world.boxes = grid_boxes(*out.world.source_grid, opt.obstacle_height_m);
  } else if (ext == ".world") {
    StageOptions so;
    so.obstacle_height_m = opt.obstacle_height_m;
    out.world = load_stage_world(path, so, out.warnings);
  } else {
    throw Error(
        path, 0,
        fmt::format("unknown world type {} (expected .yaml, .wbt, .world, .map, .png, .pgm)",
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

LoadOptions load_options_from_flags(const std::string& path, const std::string& size,
                                    double resolution_m, double cell_m) {
  const GridWorldKind kind = grid_world_kind(path);
  if (cell_m > 0 && kind != GridWorldKind::MovingAi)
    throw Error(fmt::format("--cell-size: applies to Moving AI .map worlds only, not {}",
                            quote_text(path, 200)));
  if (!size.empty() && kind != GridWorldKind::Bitmap)
    throw Error(fmt::format("--size: applies to bitmap worlds (.png, .pgm) only, not {}",
                            quote_text(path, 200)));
  if (resolution_m > 0 && kind != GridWorldKind::Bitmap)
    throw Error(fmt::format("--resolution: applies to bitmap worlds (.png, .pgm) only, not {}",
                            quote_text(path, 200)));
  if (!size.empty() && resolution_m > 0)
    throw Error("--size and --resolution: give one of them, not both");
  LoadOptions opt;
  if (!size.empty()) parse_size(size, opt.bitmap_width_m, opt.bitmap_height_m);
  if (resolution_m > 0) opt.bitmap_resolution_m = resolution_m;
  if (cell_m > 0) opt.cell_size_m = cell_m;
  return opt;
}

GridWorldKind grid_world_kind(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  if (ext == ".png" || ext == ".pgm") return GridWorldKind::Bitmap;
  if (ext == ".map") return GridWorldKind::MovingAi;
  return GridWorldKind::None;
}

const ConfigTable<LoadOptions>& bitmap_load_table() {
  static const ConfigTable<LoadOptions> table = [] {
    ConfigTable<LoadOptions> t;
    t.custom(
        "size_m", "[W, H], each in (0, 1e5]",
        "the picture's width and height (m), as Stage's `size`; an aspect other than the "
        "picture's stretches it (a warning)",
        [](ConfigNode& n, LoadOptions& o) {
          auto s = n.find("size_m");
          if (!s) return;
          s->require_sequence(2, 2);
          const auto v = s->as_vector<double>();
          for (double x : v)
            if (!(x > 0) || !std::isfinite(x) || x > 1e5)
              throw s->error("each side must be > 0 and <= 1e5 m");
          o.bitmap_width_m = v[0];
          o.bitmap_height_m = v[1];
        },
        [](const LoadOptions& o, YAML::Node& n) {
          if (!(o.bitmap_width_m > 0)) return;
          YAML::Node size;
          size.SetStyle(YAML::EmitterStyle::Flow);
          size.push_back(o.bitmap_width_m);
          size.push_back(o.bitmap_height_m);
          n["size_m"] = size;
        });
    t.custom(
        "resolution_m", "(0, 1000]", "m per pixel instead of size_m (map_server's `resolution`)",
        [](ConfigNode& n, LoadOptions& o) {
          if (n.has("resolution_m"))
            o.bitmap_resolution_m = n.get_in_range("resolution_m", 1e-9, 1e3);
        },
        [](const LoadOptions& o, YAML::Node& n) {
          if (o.bitmap_resolution_m > 0) n["resolution_m"] = o.bitmap_resolution_m;
        });
    t.flag(
        "boundary", [](auto& o) -> auto& { return o.bitmap_boundary; },
        "Stage's floorplan `boundary 1`: a wall one pixel thick round the picture");
    return t;
  }();
  return table;
}

const ConfigTable<LoadOptions>& movingai_load_table() {
  static const ConfigTable<LoadOptions> table = [] {
    ConfigTable<LoadOptions> t;
    t.number(
        "cell_m", [](auto& o) -> auto& { return o.cell_size_m; }, 1e-6, 1e4,
        "the size of one map cell (m)");
    return t;
  }();
  return table;
}

namespace {

std::string resolve_against(const std::string& base_dir, const std::string& p) {
  const std::filesystem::path path(p);
  if (path.is_absolute() || base_dir.empty()) return path.lexically_normal().string();
  return (std::filesystem::path(base_dir) / path).lexically_normal().string();
}

}  // namespace

WorldSource read_world_source(ConfigNode n, const std::string& base_dir) {
  WorldSource src;
  if (!n.is_map()) {
    src.path = resolve_against(base_dir, n.as<std::string>());
    if (grid_world_kind(src.path) == GridWorldKind::Bitmap)
      throw n.error(
          "a bitmap world needs its size in metres: write world: {file: PATH, size_m: [W, H]} "
          "(or resolution_m: M per pixel)");
    return src;
  }
  src.path = resolve_against(base_dir, n.get<std::string>("file"));
  const GridWorldKind kind = grid_world_kind(src.path);
  const ConfigTable<LoadOptions>* table = kind == GridWorldKind::Bitmap     ? &bitmap_load_table()
                                          : kind == GridWorldKind::MovingAi ? &movingai_load_table()
                                                                            : nullptr;
  // A key of the other kind is named as such, not as unknown.
  for (const auto* other : {&bitmap_load_table(), &movingai_load_table()}) {
    if (other == table) continue;
    for (const auto& row : other->rows())
      if (auto k = n.find(row.key))
        throw k->error(
            fmt::format("applies to {} worlds only, not {}",
                        other == &bitmap_load_table() ? "bitmap (.png, .pgm)" : "Moving AI .map",
                        quote_text(src.path, 200)));
  }
  if (table) table->read(n, src.options);
  n.finish();
  if (kind == GridWorldKind::Bitmap) {
    const bool size = src.options.bitmap_width_m > 0, res = src.options.bitmap_resolution_m > 0;
    if (size == res)
      throw n.error(size ? "give size_m or resolution_m, not both"
                         : "a bitmap world needs size_m: [W, H] (m) or resolution_m (m/pixel)");
  }
  return src;
}

YAML::Node world_source_yaml(const WorldSource& source) {
  const GridWorldKind kind = grid_world_kind(source.path);
  if (kind == GridWorldKind::None) return YAML::Node(source.path);
  YAML::Node n;
  n["file"] = source.path;
  (kind == GridWorldKind::Bitmap ? bitmap_load_table() : movingai_load_table())
      .write(source.options, n);
  return n;
}

}  // namespace swarmmap::world

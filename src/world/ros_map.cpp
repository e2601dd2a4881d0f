#include "world/ros_map.hpp"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>

#include "core/text.hpp"
#include "world/gray_image.hpp"
#include "world/rectangle_merge.hpp"

namespace swarmmap::world {

World world_from_grid(SourceGrid grid, double yaw, double obstacle_height_m) {
  World w;
  w.boxes = grid_boxes(grid, obstacle_height_m);
  if (yaw != 0.0) {
    const Pose2 frame(grid.origin, yaw);
    for (auto& b : w.boxes) {
      b.center = frame.transform(b.center - grid.origin);
      b.yaw = wrap_angle(b.yaw + yaw);
    }
  } else {
    w.source_grid = std::move(grid);
  }
  return w;
}

World read_ros_map(ConfigNode root, const RosMapOptions& opt, std::vector<std::string>& warnings) {
  root.require_map();
  const std::string yaml_path = root.file();
  auto image_node = root.at("image");
  std::filesystem::path image = image_node.as<std::string>();
  if (image.is_relative()) image = std::filesystem::path(yaml_path).parent_path() / image;
  const double res = root.get_in_range("resolution", 1e-6, 1e3);
  auto origin_node = root.at("origin");
  origin_node.require_sequence(3, 3);
  const auto origin = origin_node.as_vector<double>();
  const bool negate = [&] {
    auto n = root.find("negate");
    if (!n) return false;
    // map_server files write negate as 0 or 1.
    const std::string s = n->as<std::string>();
    if (s == "0" || s == "false") return false;
    if (s == "1" || s == "true") return true;
    throw n->error(fmt::format("negate must be 0 or 1, got {}", quote_text(s)));
  }();
  const double occ_th = root.get_in_range("occupied_thresh", 0.0, 1.0);
  const double free_th = root.get_in_range("free_thresh", 0.0, 1.0);
  if (free_th > occ_th)
    throw root.error(fmt::format("free_thresh {} is above occupied_thresh {}", free_th, occ_th));
  const std::string mode = root.get_choice("mode", "trinary", {"trinary", "scale", "raw"});
  root.finish();

  if (!std::filesystem::exists(image))
    throw image_node.error(
        fmt::format("image file {} does not exist", quote_text(image.string(), 200)));
  const GrayImage img = read_gray_image(image.string());

  SourceGrid grid;
  grid.resolution_m = res;
  grid.origin = {origin[0], origin[1]};
  grid.occupied = Grid<std::uint8_t>(img.width, img.height, 0);
  for (int row = 0; row < img.height; ++row) {
    for (int x = 0; x < img.width; ++x) {
      if (img.transparent(x, row)) continue;  // map_server: transparent = unknown
      bool occ;
      if (mode == "raw") {
        const double v = img.at(x, row);
        occ = v <= 100 && v > occ_th * 100;  // occupancy percent; 255 (or above 100) unknown
      } else {
        const double v = img.value(x, row);
        const double p = negate ? v : 1.0 - v;
        occ = p > occ_th;
      }
      if (occ) grid.occupied(x, img.height - 1 - row) = 1;  // image row 0 is the north row
    }
  }
  const double yaw = origin[2];
  if (yaw != 0.0)
    warnings.push_back(fmt::format(
        "{}:{}: origin yaw {} rad: obstacles rotated about the origin, no exact source grid kept",
        yaml_path, origin_node.line(), yaw));
  World w = world_from_grid(std::move(grid), yaw, opt.obstacle_height_m);
  w.source_path = yaml_path;
  w.name = std::filesystem::path(yaml_path).stem().string();
  return w;
}

World load_ros_map(const std::string& yaml_path, const RosMapOptions& opt,
                   std::vector<std::string>& warnings) {
  return read_ros_map(ConfigNode::load_file(yaml_path), opt, warnings);
}

}  // namespace swarmmap::world

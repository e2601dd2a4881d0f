#include "world/bitmap_world.hpp"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>

#include "core/error.hpp"
#include "world/gray_image.hpp"
#include "world/ros_map.hpp"

namespace swarmmap::world {

World load_bitmap_world(const std::string& path, const BitmapOptions& opt) {
  if (!(opt.width_m > 0 && opt.height_m > 0))
    throw Error(path, 0, "a bitmap world needs its size in metres (e.g. --size 16x16)");
  const GrayImage img = read_gray_image(path);
  const double rx = opt.width_m / img.width, ry = opt.height_m / img.height;
  // SourceGrid cells are square; Stage would stretch, we refuse rather than distort silently.
  if (std::abs(rx - ry) > 0.01 * std::max(rx, ry))
    throw Error(path, 0,
                fmt::format("size {} x {} m gives non-square cells for a {} x {} pixel image "
                            "({:.4g} x {:.4g} m)",
                            opt.width_m, opt.height_m, img.width, img.height, rx, ry));
  SourceGrid grid;
  grid.resolution_m = rx;
  grid.origin = {-img.width * rx / 2, -img.height * rx / 2};
  grid.occupied = Grid<std::uint8_t>(img.width, img.height, 0);
  for (int row = 0; row < img.height; ++row)
    for (int x = 0; x < img.width; ++x)
      if (!img.transparent(x, row) && img.value(x, row) < opt.dark_threshold)
        grid.occupied(x, img.height - 1 - row) = 1;
  World w = world_from_grid(std::move(grid), 0.0, opt.obstacle_height_m);
  if (opt.boundary) {
    Arena a;
    a.center = {0.0, 0.0};
    a.size_x = img.width * rx;
    a.size_y = img.height * rx;
    a.wall_thickness = rx;
    a.wall_height = opt.obstacle_height_m;
    w.arena = a;
  }
  w.source_path = path;
  w.name = std::filesystem::path(path).stem().string();
  return w;
}

}  // namespace swarmmap::world

#include "world/bitmap_world.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "core/error.hpp"
#include "world/gray_image.hpp"
#include "world/ros_map.hpp"

namespace swarmmap::world {

namespace {

// One dark-or-not pixel lookup: image row 0 is the north row.
bool dark(const GrayImage& img, int x, int row, double threshold) {
  return !img.transparent(x, row) && img.value(x, row) < threshold;
}

}  // namespace

World load_bitmap_world(const std::string& path, const BitmapOptions& opt,
                        std::vector<std::string>* warnings) {
  const bool by_size = opt.width_m > 0 && opt.height_m > 0;
  const bool by_resolution = opt.resolution_m > 0;
  if (by_size == by_resolution || !std::isfinite(opt.width_m) || !std::isfinite(opt.height_m) ||
      !std::isfinite(opt.resolution_m))
    throw Error(path, 0,
                by_size ? "a bitmap world takes a size or a resolution, not both"
                        : "a bitmap world needs its size in metres (e.g. --size 16x16) or its "
                          "resolution in m/pixel (--resolution 0.05)");
  const GrayImage img = read_gray_image(path);
  const double rx = by_size ? opt.width_m / img.width : opt.resolution_m;
  const double ry = by_size ? opt.height_m / img.height : opt.resolution_m;
  SourceGrid grid;
  if (std::abs(rx - ry) <= 0.01 * std::max(rx, ry)) {
    grid.resolution_m = rx;
    grid.occupied = Grid<std::uint8_t>(img.width, img.height, 0);
    for (int row = 0; row < img.height; ++row)
      for (int x = 0; x < img.width; ++x)
        if (dark(img, x, row, opt.dark_threshold)) grid.occupied(x, img.height - 1 - row) = 1;
  } else {
    // Stage stretches the picture over its size. SourceGrid cells are square: sample the
    // stretched picture at the centres of cells as fine as its finer pixel side.
    const double c = std::min(rx, ry);
    const int nx = std::max(1, static_cast<int>(std::lround(opt.width_m / c)));
    const int ny = std::max(1, static_cast<int>(std::lround(opt.height_m / c)));
    grid.resolution_m = c;
    grid.occupied = Grid<std::uint8_t>(nx, ny, 0);
    for (int y = 0; y < ny; ++y) {
      const int up = std::min(img.height - 1, static_cast<int>((y + 0.5) * c / ry));
      for (int x = 0; x < nx; ++x) {
        const int col = std::min(img.width - 1, static_cast<int>((x + 0.5) * c / rx));
        if (dark(img, col, img.height - 1 - up, opt.dark_threshold)) grid.occupied(x, y) = 1;
      }
    }
    if (warnings) {
      const bool wide = rx > ry;  // a pixel is wider than tall: stretched along x
      warnings->push_back(fmt::format(
          "{}: size {} x {} m stretches the {} x {} pixel image {} by {:.3g} ({:.4g} x {:.4g} "
          "m per pixel, as Stage does); resampled onto {:.4g} m cells. Sizes that keep its "
          "aspect: {:.4g}x{:.4g} or {:.4g}x{:.4g}",
          path, opt.width_m, opt.height_m, img.width, img.height,
          wide ? "horizontally" : "vertically", std::max(rx, ry) / std::min(rx, ry), rx, ry, c,
          opt.width_m, img.height * rx, img.width * ry, opt.height_m));
    }
  }
  const double gw = grid.occupied.width() * grid.resolution_m;
  const double gh = grid.occupied.height() * grid.resolution_m;
  const double cell = grid.resolution_m;
  grid.origin = opt.center - Vec2{gw / 2, gh / 2};
  const Vec2 origin = grid.origin;
  World w = world_from_grid(std::move(grid), 0.0, opt.obstacle_height_m);
  if (opt.boundary && opt.yaw_rad == 0.0) {
    Arena a;
    a.center = opt.center;
    a.size_x = gw;
    a.size_y = gh;
    a.wall_thickness = cell;
    a.wall_height = opt.obstacle_height_m;
    w.arena = a;
  } else if (opt.boundary) {
    // A turned picture: its boundary as four walls one cell thick outside its edges.
    const Vec2 c = origin + Vec2{gw / 2, gh / 2};
    const double t = cell;
    const char* names[] = {"boundary_south", "boundary_north", "boundary_west", "boundary_east"};
    const Vec2 centres[] = {{c.x, c.y - gh / 2 - t / 2},
                            {c.x, c.y + gh / 2 + t / 2},
                            {c.x - gw / 2 - t / 2, c.y},
                            {c.x + gw / 2 + t / 2, c.y}};
    for (int k = 0; k < 4; ++k) {
      OrientedBox b;
      b.name = names[k];
      b.center = centres[k];
      b.length = k < 2 ? gw + 2 * t : t;
      b.thickness = k < 2 ? t : gh;
      b.surface.height_m = opt.obstacle_height_m;
      w.walls.push_back(b);
    }
  }
  if (opt.yaw_rad != 0.0) {
    // Turned about the picture's centre; the grid is axis-aligned, so it is not kept.
    const Vec2 c = origin + Vec2{gw / 2, gh / 2};
    const Pose2 turn(c, opt.yaw_rad);
    for (auto* list : {&w.boxes, &w.walls})
      for (auto& b : *list) {
        b.center = turn.transform(b.center - c);
        b.yaw = wrap_angle(b.yaw + opt.yaw_rad);
      }
    w.source_grid.reset();
  }
  w.source_path = path;
  w.name = std::filesystem::path(path).stem().string();
  return w;
}

}  // namespace swarmmap::world

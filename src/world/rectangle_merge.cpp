#include "world/rectangle_merge.hpp"

#include <fmt/format.h>

namespace swarmmap::world {

std::vector<CellRect> merge_rectangles(const Grid<std::uint8_t>& occ) {
  const int W = occ.width(), H = occ.height();
  Grid<std::uint8_t> covered(W, H, 0);
  auto open = [&](int x, int y) { return occ(x, y) != 0 && covered(x, y) == 0; };
  std::vector<CellRect> out;
  for (int y = 0; y < H; ++y) {
    for (int x = 0; x < W; ++x) {
      if (!open(x, y)) continue;
      int w = 1;
      while (x + w < W && open(x + w, y)) ++w;
      int h = 1;
      for (; y + h < H; ++h) {
        bool full = true;
        for (int i = x; i < x + w && full; ++i) full = open(i, y + h);
        if (!full) break;
      }
      for (int j = y; j < y + h; ++j)
        for (int i = x; i < x + w; ++i) covered(i, j) = 1;
      out.push_back({x, y, w, h});
      x += w - 1;
    }
  }
  return out;
}

std::vector<OrientedBox> grid_boxes(const SourceGrid& g, double height_m) {
  std::vector<OrientedBox> boxes;
  const double r = g.resolution_m;
  for (const auto& c : merge_rectangles(g.occupied)) {
    OrientedBox b;
    b.name = fmt::format("cells_{}_{}_{}x{}", c.x, c.y, c.w, c.h);
    b.center = g.origin + Vec2{(c.x + c.w / 2.0) * r, (c.y + c.h / 2.0) * r};
    b.yaw = 0.0;
    b.length = c.w * r;
    b.thickness = c.h * r;
    b.surface.height_m = height_m;
    boxes.push_back(std::move(b));
  }
  return boxes;
}

}  // namespace swarmmap::world

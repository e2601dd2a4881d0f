// The Stage floorplan `boundary 1` option of bitmap worlds: a wall one pixel thick around the
// picture (BitmapOptions::boundary, LoadOptions::bitmap_boundary), none by default.
#include <gtest/gtest.h>

#include "world/bitmap_world.hpp"
#include "world/load_world.hpp"
#include "world/rasterize.hpp"
#include "world/scratch_dir.hpp"

namespace swarmmap::world {
namespace {

// 4 x 2 pixels, all white but the pixel at column 1 of the top row (dark).
const char* kPicture = "P2\n4 2\n255\n255 0 255 255\n255 255 255 255\n";

TEST(BitmapBoundary, OffByDefaultOnAddsAnArenaRoundThePicture) {
  ScratchDir dir("bitmap-boundary");
  const std::string path = dir.write("p.pgm", kPicture);
  LoadOptions opt;
  opt.bitmap_width_m = 8.0;  // 2 m pixels
  opt.bitmap_height_m = 4.0;
  const World open = load_world(path, opt).world;
  EXPECT_FALSE(open.arena);
  opt.bitmap_boundary = true;
  const World closed = load_world(path, opt).world;
  ASSERT_TRUE(closed.arena);
  const Bounds in = closed.arena->inner();
  EXPECT_DOUBLE_EQ(in.min.x, -4.0);
  EXPECT_DOUBLE_EQ(in.min.y, -2.0);
  EXPECT_DOUBLE_EQ(in.max.x, 4.0);
  EXPECT_DOUBLE_EQ(in.max.y, 2.0);
  EXPECT_DOUBLE_EQ(closed.arena->wall_thickness, 2.0);
  // The picture's own cells are unchanged: one wall box, the dark pixel at (-2 .. 0, 0 .. 2).
  ASSERT_EQ(closed.boxes.size(), 1u);
  EXPECT_DOUBLE_EQ(closed.boxes[0].center.x, -1.0);
  EXPECT_DOUBLE_EQ(closed.boxes[0].center.y, 1.0);
  // Rasterised at the pixel size, the interior holds 7 free cells and the one wall.
  const SourceGrid g = rasterize(closed, 2.0);
  int occupied = 0, free_cells = 0;
  for (int y = 0; y < g.occupied.height(); ++y)
    for (int x = 0; x < g.occupied.width(); ++x) {
      const Vec2 c = g.origin + Vec2{(x + 0.5) * 2.0, (y + 0.5) * 2.0};
      if (c.x < -4 || c.x > 4 || c.y < -2 || c.y > 2) continue;
      (g.occupied(x, y) ? occupied : free_cells) += 1;
    }
  EXPECT_EQ(occupied, 1);
  EXPECT_EQ(free_cells, 7);
}

}  // namespace
}  // namespace swarmmap::world

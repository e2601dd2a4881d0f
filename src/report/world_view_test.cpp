#include "report/world_view.hpp"

#include <gtest/gtest.h>

#include <cairo.h>

#include "world/load_world.hpp"

namespace swarmmap::report {
namespace {

struct Rgb {
  int r, g, b;
};

// The pixel of the figure's surface under a data point (cairo ARGB32, little-endian BGRA).
Rgb pixel_at(Figure& fig, Vec2 data) {
  cairo_surface_t* s = cairo_get_target(fig.cairo());
  cairo_surface_flush(s);
  const Vec2 p = fig.to_px(data);
  const unsigned char* row =
      cairo_image_surface_get_data(s) + static_cast<int>(p.y) * cairo_image_surface_get_stride(s);
  const unsigned char* px = row + 4 * static_cast<int>(p.x);
  return {px[2], px[1], px[0]};
}

TEST(WorldView, ThesisMap1WallsBoxesAndFreeSpaceLandWhereTheyAre) {
  const world::World w =
      world::load_world(std::string(SWARMMAP_ROOT) + "/worlds/thesis-map1.yaml").world;
  Figure fig(600, 600);
  draw_world(fig, w, {});
  // The middle of wall(1) (x = -2.13, 4 m long, north-south) is the wall colour (64, 64, 71).
  const Rgb wall = pixel_at(fig, {-2.13, -0.5});
  EXPECT_NEAR(wall.r, 64, 3);
  EXPECT_NEAR(wall.b, 71, 3);
  // The centre of BOX_2 is the box colour (140, 102, 56).
  const Rgb box = pixel_at(fig, {1.76719, -1.75155});
  EXPECT_NEAR(box.r, 140, 3);
  EXPECT_NEAR(box.g, 102, 3);
  // The closed slot between walls 6 and 9 (x 0.34..0.62) is in no section: plain white.
  const Rgb slot = pixel_at(fig, {0.48, 1.2});
  EXPECT_EQ(slot.r, 255);
  EXPECT_EQ(slot.g, 255);
  EXPECT_EQ(slot.b, 255);
  // Free space inside section 5 is tinted (not white, not wall).
  const Rgb s5 = pixel_at(fig, {1.9, -1.2});
  EXPECT_GT(s5.r, 200);
  EXPECT_LT(s5.r + s5.g + s5.b, 3 * 255);
}

}  // namespace
}  // namespace swarmmap::report

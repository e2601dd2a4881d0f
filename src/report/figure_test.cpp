#include "report/figure.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

namespace swarmmap::report {
namespace {

TEST(NiceTicks, CoversRangeWithRoundSteps) {
  const auto t = nice_ticks(0.0, 5.0, 6);
  ASSERT_FALSE(t.empty());
  EXPECT_DOUBLE_EQ(t.front(), 0.0);
  EXPECT_DOUBLE_EQ(t.back(), 5.0);
  EXPECT_NEAR(t[1] - t[0], 1.0, 1e-12);
  const auto u = nice_ticks(-2.5, 2.5, 5);
  EXPECT_NEAR(u[1] - u[0], 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(u.front(), -2.0);
}

TEST(Figure, EqualAspectMapsDataToPixelsLinearly) {
  Figure f(800, 600);
  f.set_axes({0, 10, 0, 5, "x (m)", "y (m)", true, false});
  const Vec2 a = f.to_px({0, 0}), b = f.to_px({10, 5});
  // y grows upward in data, downward in pixels; one unit is the same length on both axes.
  EXPECT_LT(b.y, a.y);
  EXPECT_NEAR((b.x - a.x) / 10.0, (a.y - b.y) / 5.0, 1e-9);
}

TEST(Figure, WritesAValidPngWithDrawnPixels) {
  Figure f(320, 240);
  f.set_title("test");
  f.set_axes({0, 4, 0, 3});
  f.rectangle({1, 1}, {2, 2}, colors::red, colors::black);
  f.legend("box", colors::red, LegendKind::Patch);
  const auto path = (std::filesystem::temp_directory_path() / "swarmmap_figure_test.png").string();
  f.write_png(path);
  std::ifstream in(path, std::ios::binary);
  char sig[8] = {};
  in.read(sig, 8);
  EXPECT_EQ(std::string(sig + 1, 3), "PNG");
  // The centre of the red square is red.
  cairo_surface_t* s = cairo_image_surface_create_from_png(path.c_str());
  ASSERT_EQ(cairo_surface_status(s), CAIRO_STATUS_SUCCESS);
  const Vec2 c = f.to_px({1.5, 1.5});
  const unsigned char* data = cairo_image_surface_get_data(s);
  const int stride = cairo_image_surface_get_stride(s);
  const auto* px = reinterpret_cast<const std::uint32_t*>(data + static_cast<int>(c.y) * stride) +
                   static_cast<int>(c.x);
  const int r = (*px >> 16) & 0xff, g = (*px >> 8) & 0xff;
  EXPECT_GT(r, 180);
  EXPECT_LT(g, 80);
  cairo_surface_destroy(s);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace swarmmap::report

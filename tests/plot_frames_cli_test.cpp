// Issue 14 item 20 through the CLI: `plan --inflate --png` draws the inflated zone (and only
// with --inflate), and the legend does not cover the map.
#include <gtest/gtest.h>

#include <cairo.h>

#include <cmath>
#include <filesystem>

#include "cli_harness.hpp"

namespace swarmmap::test {
namespace {

// Pixels of the lavender of report::kInflatedColor (0.78, 0.66, 0.90) in a PNG.
long count_inflated_pixels(const std::string& png) {
  cairo_surface_t* s = cairo_image_surface_create_from_png(png.c_str());
  EXPECT_EQ(cairo_surface_status(s), CAIRO_STATUS_SUCCESS) << png;
  long n = 0;
  const int w = cairo_image_surface_get_width(s), h = cairo_image_surface_get_height(s);
  const int stride = cairo_image_surface_get_stride(s);
  const unsigned char* data = cairo_image_surface_get_data(s);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const auto v = reinterpret_cast<const std::uint32_t*>(data + y * stride)[x];
      const int r = (v >> 16) & 0xff, g = (v >> 8) & 0xff, b = v & 0xff;
      n += std::abs(r - 199) <= 1 && std::abs(g - 168) <= 1 && std::abs(b - 230) <= 1;
    }
  cairo_surface_destroy(s);
  return n;
}

TEST(PlotFramesCli, PlanDrawsTheInflatedZoneOnlyWithInflate) {
  const std::string dir = make_temp_dir("plotframes");
  const std::vector<std::string> base{"plan",        repo_root() + "/worlds/thesis-map1.yaml",
                                      "--from",      "-1.5,-2.0",
                                      "--to",        "-0.57,1.14",
                                      "--algo",      "astar",
                                      "--cell-size", "0.05"};
  auto with = base;
  for (const char* a : {"--inflate", "0.15", "--png"}) with.push_back(a);
  with.push_back(dir + "/inflated.png");
  auto r = run_cli(with);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto without = base;
  without.push_back("--png");
  without.push_back(dir + "/plain.png");
  r = run_cli(without);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const long inflated = count_inflated_pixels(dir + "/inflated.png");
  EXPECT_EQ(count_inflated_pixels(dir + "/plain.png"), 0);
  // A band of two 5 cm cells (within 0.15 m of an obstacle cell) along about 50 m of wall faces,
  // at about 150 px per metre (a 5 m map in a 900 px figure), is tens of thousands of pixels;
  // the legend's swatch alone is 220.
  EXPECT_GT(inflated, 5000);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace swarmmap::test

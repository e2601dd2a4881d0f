#include "report/figure.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <vector>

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

// cairo's decoded pixels of a PNG file (ARGB32 words, row by row).
std::vector<std::uint32_t> decoded(const std::string& path, int& w, int& h) {
  cairo_surface_t* s = cairo_image_surface_create_from_png(path.c_str());
  EXPECT_EQ(cairo_surface_status(s), CAIRO_STATUS_SUCCESS);
  w = cairo_image_surface_get_width(s);
  h = cairo_image_surface_get_height(s);
  const int stride = cairo_image_surface_get_stride(s);
  std::vector<std::uint32_t> px;
  for (int y = 0; y < h; ++y) {
    const auto* row =
        reinterpret_cast<const std::uint32_t*>(cairo_image_surface_get_data(s) + y * stride);
    px.insert(px.end(), row, row + w);
  }
  cairo_surface_destroy(s);
  return px;
}

TEST(Figure, OwnPngEncoderGivesCairosPixels) {
  // A plot with antialiased lines, translucent fills and text: the fast encoder's file decodes
  // to exactly the pixels of cairo's own PNG writer.
  Figure f(300, 200);
  f.set_title("pixels");
  f.set_axes({0, 4, 0, 3});
  f.rectangle({1, 1}, {2, 2}, colors::red.with_alpha(0.4), colors::black);
  f.polyline({{0.1, 0.1}, {3.9, 2.7}, {0.5, 2.9}}, colors::blue, 2.5);
  f.markers({{1, 2}, {3, 1}}, colors::green, 3);
  const auto dir = std::filesystem::temp_directory_path();
  const auto ours = (dir / "swarmmap_figure_ours.png").string();
  const auto theirs = (dir / "swarmmap_figure_cairo.png").string();
  f.write_png(ours);
  ASSERT_EQ(cairo_surface_write_to_png(cairo_get_target(f.cairo()), theirs.c_str()),
            CAIRO_STATUS_SUCCESS);
  int w1 = 0, h1 = 0, w2 = 0, h2 = 0;
  const auto a = decoded(ours, w1, h1), b = decoded(theirs, w2, h2);
  EXPECT_EQ(w1, 300);
  EXPECT_EQ(h1, 200);
  EXPECT_EQ(w1, w2);
  EXPECT_EQ(h1, h2);
  ASSERT_EQ(a.size(), b.size());
  std::size_t differing = 0;
  for (std::size_t i = 0; i < a.size(); ++i) differing += a[i] != b[i];
  EXPECT_EQ(differing, 0u);
  // Not all white: the drawing is there.
  EXPECT_GT(std::count_if(a.begin(), a.end(), [](std::uint32_t p) { return p != 0xffffffffu; }),
            1000);
  std::filesystem::remove(ours);
  std::filesystem::remove(theirs);
}

TEST(Figure, ManyMarkersCoverWhereFewDo) {
  // 20,000 markers (batched, duplicates at 1/8 px drawn once) darken the same pixels as the
  // same markers drawn one path at a time would: every marker centre is black.
  Figure f(400, 400);
  f.set_axes({0, 10, 0, 10, "x", "y", true, false});
  std::vector<Vec2> pts;
  for (int i = 0; i < 20000; ++i) pts.push_back({0.5 + (i % 200) * 0.045, 0.5 + (i / 200) * 0.09});
  f.markers(pts, colors::black, 1.2);
  const auto* data = cairo_image_surface_get_data(cairo_get_target(f.cairo()));
  const int stride = cairo_image_surface_get_stride(cairo_get_target(f.cairo()));
  int dark = 0;
  for (int i = 0; i < 20000; i += 97) {
    const Vec2 p = f.to_px(pts[i]);
    const auto* px = reinterpret_cast<const std::uint32_t*>(data + static_cast<int>(p.y) * stride) +
                     static_cast<int>(p.x);
    dark += ((*px >> 16) & 0xff) < 60;
  }
  EXPECT_EQ(dark, (20000 + 96) / 97);
}

TEST(Figure, StampedMarkersMatchCairosDiscsToAFewLevels) {
  // 4,900 markers 0.7 data units (14 px) apart at arbitrary sub-pixel offsets: above the
  // one-path limit they are stamped from a mask; the same markers drawn in two paths of at most
  // 4,096 are cairo's own discs. Every pixel of the two images agrees to within 16 of 255
  // (a disc lands within 1/32 px), and the discs' total ink agrees to 1 %.
  std::vector<Vec2> pts;
  for (int i = 0; i < 4900; ++i)
    pts.push_back({0.5 + (i % 70) * 0.7 + 0.013 * (i % 7), 0.5 + (i / 70) * 0.7 + 0.029 * (i % 5)});
  Figure stamped(1000, 1000), drawn(1000, 1000);
  for (Figure* f : {&stamped, &drawn}) f->set_axes({0, 50, 0, 50, "x", "y", true, false});
  stamped.markers(pts, colors::black, 1.2);
  drawn.markers({pts.begin(), pts.begin() + 2450}, colors::black, 1.2);
  drawn.markers({pts.begin() + 2450, pts.end()}, colors::black, 1.2);
  auto surface = [](Figure& f) {
    cairo_surface_t* s = cairo_get_target(f.cairo());
    cairo_surface_flush(s);
    return s;
  };
  cairo_surface_t* a = surface(stamped);
  cairo_surface_t* b = surface(drawn);
  const int stride = cairo_image_surface_get_stride(a);
  int worst = 0;
  double ink_a = 0, ink_b = 0;
  for (int y = 0; y < 1000; ++y)
    for (int x = 0; x < 1000; ++x) {
      const auto va =
          reinterpret_cast<const std::uint32_t*>(cairo_image_surface_get_data(a) + y * stride)[x];
      const auto vb =
          reinterpret_cast<const std::uint32_t*>(cairo_image_surface_get_data(b) + y * stride)[x];
      const int ga = static_cast<int>((va >> 8) & 0xff), gb = static_cast<int>((vb >> 8) & 0xff);
      worst = std::max(worst, std::abs(ga - gb));
      ink_a += 255 - ga;
      ink_b += 255 - gb;
    }
  EXPECT_LE(worst, 16);
  EXPECT_GT(ink_b, 4900 * 255 * 3.0);  // each disc of radius 1.2 px inks about 4.5 px
  EXPECT_NEAR(ink_a / ink_b, 1.0, 0.01);
}

}  // namespace
}  // namespace swarmmap::report

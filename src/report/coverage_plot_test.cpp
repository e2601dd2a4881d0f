#include "report/coverage_plot.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "core/error.hpp"
#include "report/test_pixels.hpp"

namespace swarmmap::report {
namespace {

using testing::colour_distance;
using testing::PngPixels;
using testing::Rgb;

std::string temp_png(const char* name) {
  return (std::filesystem::temp_directory_path() / name).string();
}

TEST(CoverageCurve, PlainSeriesTakesTheTrackersT50AndT90) {
  // 1 % per second from t = 0: 50 % first at t = 50 s, 90 % first at t = 90 s.
  std::vector<std::pair<double, double>> ramp;
  for (int t = 0; t <= 100; ++t) ramp.emplace_back(t, t / 100.0);
  const CoverageCurve c = coverage_curve("robot0", ramp);
  ASSERT_TRUE(c.t50_s && c.t90_s);
  EXPECT_DOUBLE_EQ(*c.t50_s, 50.0);
  EXPECT_DOUBLE_EQ(*c.t90_s, 90.0);
  EXPECT_EQ(c.t_s.size(), 101u);
  EXPECT_THROW(coverage_curve("bad", {{0.0, 0.1}, {1.0, 1.2}}), Error);
  EXPECT_THROW(coverage_curve("bad", {{2.0, 0.1}, {1.0, 0.2}}), Error);
}

TEST(CoverageCurve, FromTrackerKeepsItsRecords) {
  eval::CoverageTracker tr("team");
  eval::MapScore s;
  for (int k = 0; k <= 4; ++k) {
    s.explored_fraction = 0.25 * k;
    tr.record(10.0 * k, s);
  }
  const CoverageCurve c = coverage_curve(tr);
  EXPECT_EQ(c.name, "team");
  ASSERT_EQ(c.t_s.size(), 5u);
  EXPECT_DOUBLE_EQ(*c.t50_s, 20.0);  // 0.5 at t = 20 s
  EXPECT_DOUBLE_EQ(*c.t90_s, 40.0);  // 0.75 at 30 s is below 0.9; 1.0 at 40 s
}

TEST(CoveragePlot, MarksT90AtItsTimeAndDrawsTheLevels) {
  std::vector<std::pair<double, double>> ramp, slow;
  for (int t = 0; t <= 100; ++t) {
    ramp.emplace_back(t, t / 100.0);
    slow.emplace_back(t, t / 200.0);  // 50 % at t = 100 s, never 90 %
  }
  const auto path = temp_png("swarmmap_coverage_plot_test.png");
  const PixelMapping m = plot_coverage(
      {coverage_curve("robot0", ramp), coverage_curve("robot1", slow)}, "Coverage: test", path);
  PngPixels png(path);
  ASSERT_TRUE(png.ok());
  const Color c0 = colors::categorical(0);
  // robot0's t90 dot: the curve colour at (90 s, 90 %).
  EXPECT_LT(colour_distance(png.at(m.to_px({90, 90})), c0.r, c0.g, c0.b), 40);
  // Its drop line at t = 90 s, at 20 % (robot0 is at 20 % at 20 s, robot1 at 40 s): blue (the
  // curve colour, 70 % over white, antialiased) within a pixel of it, and not 6 px either side.
  const Vec2 drop = m.to_px({90, 20});
  auto bluish = [&](Vec2 p) {
    bool any = false;
    for (int dx = -1; dx <= 1; ++dx) {
      const testing::Rgb q = png.at(p + Vec2{double(dx), 0});
      any = any || (q.b - q.r > 50 && q.b > 150);
    }
    return any;
  };
  EXPECT_TRUE(bluish(drop));
  EXPECT_FALSE(bluish(drop + Vec2{6, 0}));
  EXPECT_FALSE(bluish(drop - Vec2{6, 0}));
  // robot0's t50 drop line at 50 s (25 % there is on no curve: robot1 is at 25 % at 50 s,
  // but it is orange); none at 70 s.
  EXPECT_TRUE(bluish(m.to_px({50, 10})));
  EXPECT_FALSE(bluish(m.to_px({70, 10})));
  // The 90 % level is drawn (dashed gray) between 10 s and 40 s, where no curve is at 90 %:
  // neutral gray pixels along its row.
  int gray_px = 0;
  const Vec2 a = m.to_px({10, 90}), b = m.to_px({40, 90});
  for (int x = static_cast<int>(a.x); x < static_cast<int>(b.x); ++x) {
    bool g = false;
    for (int dy = -1; dy <= 1; ++dy) {
      const testing::Rgb q = png.at(Vec2{double(x), a.y + dy});
      g = g || (q.r < 215 && std::abs(q.r - q.g) < 12 && std::abs(q.g - q.b) < 12);
    }
    gray_px += g;
  }
  EXPECT_GT(gray_px, 0.4 * (b.x - a.x));  // dashes 6 on, 4 off
  std::filesystem::remove(path);
}

TEST(CoveragePlot, RefusesNothingToDraw) {
  EXPECT_THROW(plot_coverage({}, "empty", temp_png("swarmmap_cov_empty.png")), Error);
}

}  // namespace
}  // namespace swarmmap::report

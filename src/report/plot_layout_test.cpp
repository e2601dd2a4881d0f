// Issue 14 item 20: legends never cover the axes, run plots are in the world frame (as `world`
// and `plan` draw), and `plan --inflate`'s inflated zone is drawn, cell for cell.
#include <gtest/gtest.h>

#include <filesystem>

#include "planning/plan_types.hpp"
#include "report/figure.hpp"
#include "report/route_view.hpp"
#include "report/run_plots.hpp"
#include "report/test_pixels.hpp"
#include "report/world_view.hpp"
#include "world/load_world.hpp"

namespace swarmmap::report {
namespace {

using testing::colour_distance;
using testing::PngPixels;

std::string temp_png(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("swarmmap-plot-layout-" + name + ".png"))
      .string();
}

// The legend box lies right of the axes, inside the written image, and the PNG has the figure's
// final size.
void expect_legend_outside(const Figure& fig, const std::string& png) {
  ASSERT_TRUE(fig.legend_box());
  const PixelRect l = *fig.legend_box(), a = fig.plot_area();
  EXPECT_FALSE(l.intersects(a)) << "legend " << l.x << "," << l.y << " " << l.w << "x" << l.h
                                << " axes " << a.x << "," << a.y << " " << a.w << "x" << a.h;
  EXPECT_GE(l.x, a.x + a.w);
  EXPECT_LE(l.x + l.w, fig.width());
  EXPECT_LE(l.y + l.h, fig.height());
  PngPixels px(png);
  ASSERT_TRUE(px.ok());
  EXPECT_EQ(px.width(), fig.width());
  EXPECT_EQ(px.height(), fig.height());
}

TEST(PlotLayout, AWorldViewsLegendIsOutsideTheAxes) {
  // Thesis map 1 fills a square figure: its legend (seven starts, walls, boxes, goals) used to
  // sit over the arena's north-east corner.
  const world::World w =
      world::load_world(std::string(SWARMMAP_ROOT) + "/worlds/thesis-map1.yaml").world;
  Figure fig(900, 900);
  draw_world(fig, w, {});
  const std::string png = temp_png("world");
  fig.write_png(png);
  expect_legend_outside(fig, png);
  EXPECT_GT(fig.width(), 900);  // the square map left no margin: the image grew to the right
  std::filesystem::remove(png);
}

TEST(PlotLayout, ARunTrajectoryIsInTheWorldFrameWithItsLegendOutside) {
  // A 2 m arena centred at (10, 20): world coordinates 9..11 and 19..21.
  world::World w;
  w.name = "offset";
  w.arena = world::Arena{{10.0, 20.0}, 2.0, 2.0, 0.05, 0.1};
  std::vector<eval::TrajectorySample> samples;
  for (int i = 0; i <= 10; ++i)
    samples.push_back({i * 1.0, 0, Pose2{{9.5 + 0.1 * i, 20.5}, 0.0},
                       Pose2{{9.5 + 0.1 * i, 20.5}, 0.0}, std::nullopt});
  Figure fig(900, 900);
  draw_trajectory(fig, w, samples, 0, "r0");
  // The axes read world coordinates: the arena's walls' outer edges plus 5 cm.
  const world::Bounds b = w.bounds();
  EXPECT_NEAR(fig.axes().x_min, b.min.x - 0.05, 1e-12);
  EXPECT_NEAR(fig.axes().x_max, b.max.x + 0.05, 1e-12);
  EXPECT_NEAR(fig.axes().y_min, b.min.y - 0.05, 1e-12);
  EXPECT_GT(fig.axes().x_min, 8.8);
  EXPECT_LT(fig.axes().x_max, 11.2);
  EXPECT_EQ(fig.axes().x_label, "x (m)");
  EXPECT_EQ(fig.axes().y_label, "y (m)");
  const std::string png = temp_png("trajectory");
  fig.write_png(png);
  expect_legend_outside(fig, png);
  // The estimate (blue, 1.2 px) lands at its world coordinates: at (10.05, 20.5) and 3 px
  // above and below it, the blue line and white.
  PngPixels px(png);
  const Vec2 on = fig.to_px({10.05, 20.5});
  EXPECT_LT(colour_distance(px.at(on), 0.12, 0.47, 0.71), 60);
  EXPECT_EQ(colour_distance(px.at(on + Vec2{0, 4}), 1, 1, 1), 0);
  // The arena's west wall, faint grey, at x = 9 - 0.025 in the world frame.
  const auto wall = px.at(fig.to_px({9.0 - 0.025, 20.0}));
  EXPECT_GT(colour_distance(wall, 1, 1, 1), 40);
  std::filesystem::remove(png);
}

TEST(PlotLayout, PlansInflatedZoneIsDrawnCellForCell) {
  // 24 x 16 cells of 0.1 m from (-1.2, 3.0), an obstacle block 4 x 3 at (8..11, 6..8), and the
  // inflated zone: the ring of cells within 2 cells of it (as a GridMap with a costmap would
  // block them; here given directly).
  Grid<std::uint8_t> occ(24, 16, 0), infl(24, 16, 0);
  int n_inflated = 0;
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 24; ++x) {
      const bool obstacle = x >= 8 && x <= 11 && y >= 6 && y <= 8;
      const bool near = x >= 6 && x <= 13 && y >= 4 && y <= 10;
      occ(x, y) = obstacle ? 1 : 0;
      infl(x, y) = near && !obstacle ? 1 : 0;
      n_inflated += infl(x, y);
    }
  ASSERT_EQ(n_inflated, 8 * 7 - 4 * 3);
  RouteView v;
  v.occupancy = &occ;
  v.inflated = &infl;
  v.inflate_m = 0.2;
  v.frame = {{-1.2, 3.0}, 0.1, 16, false};
  v.path = {{1, 1}, {22, 1}, {22, 14}};  // clear of the zone, so it hides no cell centre
  v.start = {1, 1};
  v.goal = {22, 14};
  Figure fig(900, 900);
  draw_route(fig, v);
  const std::string png = temp_png("route");
  fig.write_png(png);
  expect_legend_outside(fig, png);
  PngPixels px(png);
  const Color c = kInflatedColor;
  int drawn = 0, obstacle_black = 0;
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 24; ++x) {
      // The cell's centre in the world frame (row 0 at the south).
      const Vec2 centre{-1.2 + (x + 0.5) * 0.1, 3.0 + (y + 0.5) * 0.1};
      const auto p = px.at(fig.to_px(centre));
      const bool is_inflated = colour_distance(p, c.r, c.g, c.b) <= 1;
      if (is_inflated) {
        ++drawn;
        EXPECT_TRUE(infl(x, y)) << x << "," << y;
      }
      if (occ(x, y)) obstacle_black += colour_distance(p, 0, 0, 0) <= 1;
    }
  EXPECT_EQ(drawn, n_inflated);
  EXPECT_EQ(obstacle_black, 12);
  std::filesystem::remove(png);
}

}  // namespace
}  // namespace swarmmap::report

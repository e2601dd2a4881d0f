#include "world/rectangle_merge.hpp"

#include <gtest/gtest.h>

#include "core/rng.hpp"
#include "world/bitmap_world.hpp"
#include "world/load_world.hpp"
#include "world/scratch_dir.hpp"

namespace swarmmap::world {
namespace {

// Every occupied cell is covered exactly once and no free cell is covered.
void expect_exact_cover(const Grid<std::uint8_t>& occ, const std::vector<CellRect>& rects) {
  Grid<int> count(occ.width(), occ.height(), 0);
  for (const auto& r : rects) {
    ASSERT_GT(r.w, 0);
    ASSERT_GT(r.h, 0);
    ASSERT_LE(r.x + r.w, occ.width());
    ASSERT_LE(r.y + r.h, occ.height());
    for (int y = r.y; y < r.y + r.h; ++y)
      for (int x = r.x; x < r.x + r.w; ++x) ++count(x, y);
  }
  for (int y = 0; y < occ.height(); ++y)
    for (int x = 0; x < occ.width(); ++x)
      ASSERT_EQ(count(x, y), occ(x, y) ? 1 : 0) << "cell " << x << "," << y;
}

TEST(RectangleMerge, LShapeGivesTwoRectangles) {
  // Rows from y = 0 (south): a 3-wide bar on row 0 and a column at x = 0 above it.
  Grid<std::uint8_t> g(4, 3, 0);
  for (int x = 0; x < 3; ++x) g(x, 0) = 1;
  g(0, 1) = g(0, 2) = 1;
  const auto r = merge_rectangles(g);
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[0], (CellRect{0, 0, 3, 1}));
  EXPECT_EQ(r[1], (CellRect{0, 1, 1, 2}));
  expect_exact_cover(g, r);
}

TEST(RectangleMerge, FullAndEmptyGrids) {
  EXPECT_EQ(merge_rectangles(Grid<std::uint8_t>(7, 5, 1)), (std::vector<CellRect>{{0, 0, 7, 5}}));
  EXPECT_TRUE(merge_rectangles(Grid<std::uint8_t>(7, 5, 0)).empty());
  EXPECT_TRUE(merge_rectangles(Grid<std::uint8_t>()).empty());
}

TEST(RectangleMerge, RandomGridsAreCoveredExactly) {
  Rng rng(42);
  for (double p : {0.1, 0.5, 0.9}) {
    Grid<std::uint8_t> g(97, 61, 0);
    for (auto& c : g.cells()) c = rng.bernoulli(p);
    expect_exact_cover(g, merge_rectangles(g));
  }
}

TEST(RectangleMerge, MazeOf512CellsGivesFewRectangles) {
  // A 512 x 512 maze-like grid: walls of one cell on every other row and column with doors.
  Grid<std::uint8_t> g(512, 512, 0);
  Rng rng(7);
  for (int y = 0; y < 512; ++y)
    for (int x = 0; x < 512; ++x)
      if ((x % 8 == 0 || y % 8 == 0) && !rng.bernoulli(0.15)) g(x, y) = 1;
  std::size_t occupied = 0;
  for (auto c : g.cells()) occupied += c;
  const auto r = merge_rectangles(g);
  expect_exact_cover(g, r);
  EXPECT_GT(occupied, 50000u);
  EXPECT_LT(r.size() * 4, occupied) << r.size() << " rectangles";
}

TEST(RectangleMerge, StageCaveGivesUnderFiveHundredBoxes) {
  if (!shared_present()) GTEST_SKIP() << "../shared missing";
  BitmapOptions opt;
  opt.width_m = opt.height_m = 16.0;
  const World w = load_bitmap_world(repo_path("../shared/datasets/stage/cave.png"), opt);
  ASSERT_TRUE(w.source_grid);
  const auto& g = w.source_grid->occupied;
  EXPECT_EQ(g.width(), 500);
  EXPECT_DOUBLE_EQ(w.source_grid->resolution_m, 0.032);
  std::size_t occupied = 0;
  for (auto c : g.cells()) occupied += c;
  const auto rects = merge_rectangles(g);
  expect_exact_cover(g, rects);
  EXPECT_EQ(w.boxes.size(), rects.size());
  EXPECT_GT(occupied, 10 * rects.size());  // 5270 cells in 486 rectangles
  EXPECT_LT(rects.size(), 500u);
}

TEST(RectangleMerge, MovingAiMapsGiveFewThousandBoxesAtMost) {
  if (!shared_present()) GTEST_SKIP() << "../shared missing";
  for (const char* name : {"maze512-1-0.map", "arena.map", "random512-10-0.map"}) {
    SCOPED_TRACE(name);
    LoadOptions opt;
    opt.cell_size_m = 0.1;
    const World w =
        load_world(repo_path(std::string("../shared/datasets/movingai/") + name), opt).world;
    ASSERT_TRUE(w.source_grid);
    const auto& g = w.source_grid->occupied;
    std::size_t occupied = 0;
    for (auto c : g.cells()) occupied += c;
    const auto rects = merge_rectangles(g);
    expect_exact_cover(g, rects);
    EXPECT_EQ(w.boxes.size(), rects.size());
    if (std::string(name) == "maze512-1-0.map") {
      // 512 x 512 with one-cell corridors: 131,073 wall cells in about 37,800 straight wall
      // pieces; the greedy cover is that (trying up-then-right as well gives the same count).
      EXPECT_EQ(occupied, 131073u);
      EXPECT_LT(rects.size(), 38000u);
      EXPECT_GT(rects.size(), 30000u);
    }
    if (std::string(name) == "random512-10-0.map") {
      // 10 % isolated random cells: merging cannot do much; it still never exceeds the cells.
      EXPECT_LT(rects.size(), occupied);
    }
  }
}

TEST(RectangleMerge, GridBoxesSitOnTheirCells) {
  SourceGrid sg;
  sg.resolution_m = 0.5;
  sg.origin = {-1, 2};
  sg.occupied = Grid<std::uint8_t>(4, 4, 0);
  sg.occupied(1, 2) = sg.occupied(2, 2) = 1;
  const auto b = grid_boxes(sg, 0.3);
  ASSERT_EQ(b.size(), 1u);
  EXPECT_DOUBLE_EQ(b[0].center.x, -1 + 2 * 0.5);  // cells x 1..2 span [-0.5, 0.5]
  EXPECT_DOUBLE_EQ(b[0].center.y, 2 + 2.5 * 0.5);
  EXPECT_DOUBLE_EQ(b[0].length, 1.0);
  EXPECT_DOUBLE_EQ(b[0].thickness, 0.5);
  EXPECT_DOUBLE_EQ(b[0].surface.height_m, 0.3);
}

}  // namespace
}  // namespace swarmmap::world

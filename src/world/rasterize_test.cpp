#include "world/rasterize.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "core/error.hpp"
#include "world/footprint.hpp"
#include "world/load_world.hpp"
#include "world/scratch_dir.hpp"

namespace swarmmap::world {
namespace {

// A world whose bounds are exactly [0, 1] x [0, 1] (a section sets them), plus one obstacle.
World unit_world() {
  World w;
  w.sections.push_back({"all", {{0, 0}, {1, 0}, {1, 1}, {0, 1}}});
  return w;
}

std::vector<std::pair<int, int>> occupied_cells(const SourceGrid& g) {
  std::vector<std::pair<int, int>> out;
  for (int y = 0; y < g.occupied.height(); ++y)
    for (int x = 0; x < g.occupied.width(); ++x)
      if (g.occupied(x, y)) out.emplace_back(x, y);
  return out;
}

TEST(Rasterize, AxisAlignedBoxGivesExactlyItsCells) {
  World w = unit_world();
  OrientedBox b;
  b.center = {0.5, 0.5};
  b.length = 0.4;     // x in [0.3, 0.7]: cells 3..6
  b.thickness = 0.2;  // y in [0.4, 0.6]: cells 4..5
  w.boxes.push_back(b);
  const SourceGrid g = rasterize(w, 0.1);
  EXPECT_EQ(g.occupied.width(), 10);
  EXPECT_EQ(g.occupied.height(), 10);
  EXPECT_EQ(g.origin, (Vec2{0, 0}));
  std::vector<std::pair<int, int>> want;
  for (int y = 4; y <= 5; ++y)
    for (int x = 3; x <= 6; ++x) want.emplace_back(x, y);
  EXPECT_EQ(occupied_cells(g), want);
}

TEST(Rasterize, RotatedBoxAndDisc) {
  World w = unit_world();
  OrientedBox b;  // a 0.2 m square turned 45 degrees about (0.25, 0.25): a diamond of radius 0.1414
  b.center = {0.25, 0.25};
  b.yaw = kPi / 4;
  b.length = b.thickness = 0.2;
  w.boxes.push_back(b);
  Disc d;  // radius 0.15 about (0.75, 0.75): the 4 x 4 cells x, y in 6..9 minus none (corners at
           // 0.1414)
  d.center = {0.75, 0.75};
  d.radius = 0.15;
  w.discs.push_back(d);
  const SourceGrid g = rasterize(w, 0.1);
  // Diamond |x - 0.25| + |y - 0.25| < 0.1414: overlaps cells 1..3 on its axes, the 2 x 2 core.
  std::vector<std::pair<int, int>> want = {{1, 1}, {2, 1}, {3, 1}, {1, 2}, {2, 2},
                                           {3, 2}, {1, 3}, {2, 3}, {3, 3}};
  // Corner cells (1,1), (3,1), (1,3), (3,3): nearest corner at L1 distance 0.1 < 0.1414,
  // overlapped. Disc: cells 5..9? cell 5 spans [0.5, 0.6], nearest point 0.6 -> 0.15 away: touching
  // only.
  for (int y = 6; y <= 8; ++y)
    for (int x = 6; x <= 8; ++x) want.emplace_back(x, y);
  std::sort(want.begin(), want.end(), [](auto a, auto b) {
    return a.second != b.second ? a.second < b.second : a.first < b.first;
  });
  EXPECT_EQ(occupied_cells(g), want);
}

TEST(Rasterize, SourceGridIsUsedAsIs) {
  World w;
  SourceGrid sg;
  sg.resolution_m = 0.25;
  sg.origin = {1, 1};
  sg.occupied = Grid<std::uint8_t>(3, 2, 0);
  sg.occupied(2, 1) = 1;
  w.source_grid = sg;
  const SourceGrid g = rasterize(w, 0.25);
  EXPECT_EQ(g.occupied, sg.occupied);
  EXPECT_EQ(g.origin, sg.origin);
  EXPECT_THROW(rasterize(w, 0.0), Error);
}

TEST(Rasterize, ThesisMap1ArenaRingIsOccupied) {
  if (!shared_present()) GTEST_SKIP();
  const World w = load_world(repo_path("worlds/thesis-map1.yaml")).world;
  const SourceGrid g = rasterize(w, 0.1);
  // Bounds [-2.6, 2.6]: 52 cells; the outer ring (the arena walls, 0.1 m thick) is all occupied.
  ASSERT_EQ(g.occupied.width(), 52);
  for (int i = 0; i < 52; ++i) {
    EXPECT_EQ(g.occupied(i, 0), 1);
    EXPECT_EQ(g.occupied(0, i), 1);
    EXPECT_EQ(g.occupied(i, 51), 1);
  }
  // The start of section 1 (-2.31867, -2.11749) is a free cell; wall(1) at x = -2.13 is not.
  EXPECT_EQ(g.occupied(2, 4), 0);
  EXPECT_EQ(g.occupied(static_cast<int>((-2.13 + 2.6) / 0.1), 20), 1);
}

TEST(FreeArea, ArenaMinusRotatedBoxAndDisc) {
  World w;
  w.arena = Arena{{0.5, -0.5}, 2.0, 2.0, 0.1, 0.1};
  OrientedBox b;
  b.center = {0.2, -0.4};
  b.yaw = 0.5236;
  b.length = b.thickness = 0.5;
  w.boxes.push_back(b);
  Disc d;
  d.center = {1.0, 0.0};
  d.radius = 0.3;
  w.discs.push_back(d);
  EXPECT_NEAR(free_area(w), 4.0 - 0.25 - kPi * 0.09, 2e-3);
}

TEST(FreeArea, GridWorldCountsFreeCells) {
  World w;
  SourceGrid sg;
  sg.resolution_m = 0.5;
  sg.occupied = Grid<std::uint8_t>(4, 4, 0);
  sg.occupied(0, 0) = sg.occupied(3, 3) = 1;
  w.source_grid = sg;
  EXPECT_DOUBLE_EQ(free_area(w), 14 * 0.25);
}

TEST(Clearance, DistanceToNearestObstacle) {
  World w;
  w.arena = Arena{{0, 0}, 4.0, 4.0, 0.1, 0.1};
  OrientedBox b;
  b.center = {1, 0};
  b.length = 0.2;
  b.thickness = 0.2;
  w.boxes.push_back(b);
  EXPECT_NEAR(clearance(w, {0, 0}), 0.9, 1e-12);
  EXPECT_NEAR(clearance(w, {-1.5, 0}), 0.5, 1e-12);  // the west arena wall's inner face at -2
  EXPECT_DOUBLE_EQ(clearance(w, {1.05, 0.05}), 0.0);
}

}  // namespace
}  // namespace swarmmap::world

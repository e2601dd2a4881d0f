#include "team/fusion.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <numbers>

#include "core/error.hpp"

namespace swarmmap::team {
namespace {

using mapping::CellBox;
using mapping::GridInFrame;
using mapping::OccupancyGrid;

// A grid whose listed cells hold exactly the given log-odds.
OccupancyGrid grid_with(const std::vector<std::tuple<int, int, std::int16_t>>& cells) {
  OccupancyGrid g;
  for (const auto& [x, y, v] : cells) {
    Grid<std::int16_t> one(1, 1, v);
    g.add_log_odds(x, y, one);
  }
  return g;
}

CellBox known_box(const OccupancyGrid& g) {
  return g.window();
}

TEST(Fusion, KnownStartPosesAddCellByCellAndClamp) {
  // Robot A started at (1.0, 0.5): 40 and 20 cells of 2.5 cm from the world origin; B at 0.
  const OccupancyGrid a = grid_with({{0, 0, 170}, {1, 0, 348}, {2, 0, -199}, {3, 0, 85}});
  const OccupancyGrid b = grid_with({{40, 20, -41}, {41, 20, 348}, {42, 20, -199}, {0, 0, 85}});
  const OccupancyGrid f =
      fuse_log_odds({{&a, known_box(a), Pose2{{1.0, 0.5}, 0.0}}, {&b, known_box(b), Pose2{}}}, {});
  EXPECT_EQ(f.log_odds(40, 20), 129);   // 170 - 41
  EXPECT_EQ(f.log_odds(41, 20), 348);   // 348 + 348, clamped to p = 0.97
  EXPECT_EQ(f.log_odds(42, 20), -199);  // -199 - 199, clamped to p = 0.12
  EXPECT_EQ(f.log_odds(43, 20), 85);    // A alone
  EXPECT_EQ(f.log_odds(0, 0), 85);      // B alone
  EXPECT_EQ(f.log_odds(44, 20), 0);     // nobody
  EXPECT_EQ(f.known_cells(), 5);
}

TEST(Fusion, SumThenClampDoesNotDependOnTheRobotsOrder) {
  // -199 - 199 + 348: clamping after each robot would give 149 or -50 depending on the order;
  // the sum clamped once is -50 in every order.
  const OccupancyGrid a = grid_with({{5, 5, -199}});
  const OccupancyGrid b = grid_with({{5, 5, -199}});
  const OccupancyGrid c = grid_with({{5, 5, 348}});
  std::vector<const OccupancyGrid*> order{&a, &b, &c};
  std::sort(order.begin(), order.end());
  do {
    std::vector<GridInFrame> in;
    for (const OccupancyGrid* g : order) in.push_back({g, known_box(*g), Pose2{}});
    EXPECT_EQ(fuse_log_odds(in, {}).log_odds(5, 5), -50);
  } while (std::next_permutation(order.begin(), order.end()));
}

TEST(Fusion, RotatedStartPoseMapsCellsThroughThePose) {
  // B's frame turned a quarter left at the origin: its cell (2, 0), centre (0.0625, 0.0125),
  // lies at world (-0.0125, 0.0625), the world cell (-1, 2).
  const OccupancyGrid b = grid_with({{2, 0, 200}});
  const OccupancyGrid f =
      fuse_log_odds({{&b, known_box(b), Pose2{{0, 0}, std::numbers::pi / 2}}}, {});
  EXPECT_EQ(f.log_odds(-1, 2), 200);
  EXPECT_EQ(f.known_cells(), 1);
}

TEST(Fusion, OnlyTheGivenBoxesAreFused) {
  const OccupancyGrid a = grid_with({{0, 0, 100}, {10, 0, 100}});
  const OccupancyGrid f = fuse_log_odds({{&a, CellBox{0, 0, 5, 5}, Pose2{}}}, {});
  EXPECT_EQ(f.log_odds(0, 0), 100);
  EXPECT_EQ(f.log_odds(10, 0), 0);
  EXPECT_EQ(fuse_log_odds({}, {}).known_cells(), 0);
  EXPECT_THROW(fuse_log_odds({{nullptr, CellBox{0, 0, 1, 1}, Pose2{}}}, {}), Error);
}

}  // namespace
}  // namespace swarmmap::team

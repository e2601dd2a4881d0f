#include "mapping/grid_merge.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"

namespace swarmmap::mapping {
namespace {

// A grid (2.5 cm cells, OctoMap numbers: hit +85, miss -41) with raw log-odds set along row 1.
OccupancyGrid row_grid(int x0, const std::vector<std::int16_t>& row1) {
  OccupancyGrid g;
  Grid<std::int16_t> cells(static_cast<int>(row1.size()), 1, 0);
  for (std::size_t i = 0; i < row1.size(); ++i) cells(static_cast<int>(i), 0) = row1[i];
  g.add_log_odds(x0, 1, cells);
  return g;
}

TEST(GridMerge, SumsLogOddsOfTheCellsCoveringEachMergedCell) {
  // A in the common frame: cells (1,1) hit, (2,1) unseen, (3,1) miss.
  const OccupancyGrid a = row_grid(1, {85, 0, -41});
  // B two cells east of A's origin: its cells (-1,1), (0,1), (1,1) are common cells 1, 2, 3.
  const OccupancyGrid b = row_grid(-1, {-41, 85, -41});
  const CellStateGrid m =
      merge_grids({{&a, {1, 1, 4, 2}, Pose2(0, 0, 0)}, {&b, {-1, 1, 2, 2}, Pose2(0.05, 0, 0)}});
  // The union of both boxes ([0.025, 0.1] x [0.025, 0.05]) padded by one cell: cells 0..4, 0..2.
  EXPECT_EQ(m.geometry.width, 5);
  EXPECT_EQ(m.geometry.height, 3);
  EXPECT_DOUBLE_EQ(m.geometry.origin_m.x, 0.0);
  EXPECT_DOUBLE_EQ(m.geometry.cell_m, 0.025);
  // Cell 1: 85 - 41 = 44 (p 0.61): contested, Unknown. Cell 2: only B's hit, Occupied.
  // Cell 3: -41 - 41 = -82 (p 0.31), Free. Everything else unseen.
  EXPECT_EQ(m.at(1, 1), CellState::Unknown);
  EXPECT_EQ(m.at(2, 1), CellState::Occupied);
  EXPECT_EQ(m.at(3, 1), CellState::Free);
  EXPECT_EQ(m.at(0, 1), CellState::Unknown);
  EXPECT_EQ(m.at(4, 1), CellState::Unknown);
  EXPECT_EQ(m.at(2, 0), CellState::Unknown);
}

TEST(GridMerge, AFractionalOffsetResamplesByTheCellCentre) {
  const OccupancyGrid a = row_grid(1, {-41});  // A: cell (1,1) free
  const OccupancyGrid b = row_grid(0, {85});   // B: its cell (0,1) hit
  // B 2.4 cells east: common cell 2's centre x = 0.0625 lies at x = 0.0025 in B: B's cell 0.
  const CellStateGrid m =
      merge_grids({{&a, {1, 1, 2, 2}, Pose2(0, 0, 0)}, {&b, {0, 1, 1, 2}, Pose2(0.06, 0, 0)}}, 0);
  ASSERT_EQ(m.geometry.origin_m.x, 0.025);
  EXPECT_EQ(m.at(0, 0), CellState::Free);      // common cell 1 = A's
  EXPECT_EQ(m.at(1, 0), CellState::Occupied);  // common cell 2 = B's cell 0
}

TEST(GridMerge, ClampsTheSumToTheGridsLimitsAndRejectsNoGrid) {
  // 100 grids at the upper clamp (+348 each): 34,800 would wrap an int16 to a negative (Free)
  // value; the sum is kept wide and clamped to +348, Occupied.
  const OccupancyGrid a = row_grid(0, {348});
  const std::vector<GridInFrame> many(100, GridInFrame{&a, {0, 1, 1, 2}, {}});
  EXPECT_EQ(merge_grids(many, 0).at(0, 0), CellState::Occupied);
  EXPECT_THROW(merge_grids({}), Error);
  EXPECT_THROW(merge_grids({{nullptr, {}, {}}}), Error);
  // Nothing known: an empty window.
  const OccupancyGrid empty;
  EXPECT_EQ(merge_grids({{&empty, {}, {}}}).geometry.width, 0);
}

}  // namespace
}  // namespace swarmmap::mapping

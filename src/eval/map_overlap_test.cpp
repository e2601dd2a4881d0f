#include "eval/map_overlap.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "eval/pocket_world_fixture.hpp"

namespace swarmmap::eval {
namespace {

using mapping::CellState;
using mapping::CellStateGrid;

CellStateGrid empty_map() {
  CellStateGrid m;
  m.geometry = {{0.0, 0.0}, 0.1, 6, 5};
  m.cells = Grid<CellState>(6, 5, CellState::Unknown);
  return m;
}

// Pocket world (eval/pocket_world_fixture.hpp): reachable (1..3, 1), (1..2, 2), (1..2, 3).
// Map A sits at the world origin and holds (1, 1), (2, 1), (3, 1), (1, 2) Free. Map B's frame is
// one cell east (world (0.1, 0)): its cells (0, 1), (0, 2), (1, 2) are truth (1, 1), (1, 2),
// (2, 2); its Free cell (3, 1) is the wall (4, 1) (false free: not explored) and (3, 2) the
// walled-off pocket (4, 2) (free but unreachable: not counted). By hand: explored by any
// {(1,1), (2,1), (3,1), (1,2), (2,2)} = 5, by both {(1,1), (1,2)} = 2.
TEST(MapOverlap, HandBuiltMapsOverlapByTheHandCountedCells) {
  const MapTruth t = make_map_truth(pocket_world(), 0.1, {0.15, 0.15});
  CellStateGrid a = empty_map(), b = empty_map();
  for (auto [x, y] : {std::pair{1, 1}, {2, 1}, {3, 1}, {1, 2}}) a.cells(x, y) = CellState::Free;
  for (auto [x, y] : {std::pair{0, 1}, {0, 2}, {1, 2}, {3, 1}, {3, 2}})
    b.cells(x, y) = CellState::Free;
  const MapOverlap o = map_overlap(t, {{&a, Pose2()}, {&b, Pose2(0.1, 0.0, 0.0)}});
  EXPECT_EQ(o.explored_cells, 5);
  EXPECT_EQ(o.overlap_cells, 2);
  EXPECT_DOUBLE_EQ(o.overlap_fraction, 0.4);

  // One map overlaps nothing; the same map three times overlaps wholly.
  const MapOverlap one = map_overlap(t, {{&a, Pose2()}});
  EXPECT_EQ(one.explored_cells, 4);
  EXPECT_EQ(one.overlap_cells, 0);
  EXPECT_DOUBLE_EQ(one.overlap_fraction, 0.0);
  const MapOverlap same = map_overlap(t, {{&a, Pose2()}, {&a, Pose2()}, {&a, Pose2()}});
  EXPECT_EQ(same.overlap_cells, 4);
  EXPECT_DOUBLE_EQ(same.overlap_fraction, 1.0);
  // Occupied cells are not explored: B's cells all Occupied leave A alone.
  for (int y = 0; y < 5; ++y)
    for (int x = 0; x < 6; ++x) b.cells(x, y) = CellState::Occupied;
  EXPECT_EQ(map_overlap(t, {{&a, Pose2()}, {&b, Pose2(0.1, 0.0, 0.0)}}).overlap_cells, 0);
  EXPECT_EQ(map_overlap(t, {}).explored_cells, 0);
  EXPECT_THROW(map_overlap(t, {{nullptr, Pose2()}}), Error);
}

}  // namespace
}  // namespace swarmmap::eval

#include "mapping/workspace_matrix.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"

namespace swarmmap::mapping {
namespace {

TEST(WorkspaceMatrix, KnownPointsLandInTheirCells) {
  // Origin at the lower-left corner of a 5 m arena centred on 0 (the thesis's GPS + 2.5 m).
  WorkspaceSpec spec;
  spec.origin = Vec2{-2.5, -2.5};
  spec.width_cells = 50;
  spec.height_cells = 50;
  const std::vector<Vec2> pts{{-2.5, -2.5}, {-2.41, -2.45}, {0.0, 0.0}, {2.49, 2.49}, {2.5, 0.0}};
  const WorkspaceMatrix m = build_workspace(pts, spec);
  ASSERT_EQ(m.cells.width(), 50);
  ASSERT_EQ(m.cells.height(), 50);
  Grid<std::uint8_t> expected(50, 50, 0);
  expected(0, 0) = 1;    // (-2.5, -2.5)
  expected(0, 0) = 1;    // (-2.41, -2.45): 0.09 m, 0.05 m from the corner
  expected(25, 25) = 1;  // the centre
  expected(49, 49) = 1;
  EXPECT_EQ(m.cells, expected);    // cell by cell
  EXPECT_EQ(m.dropped_points, 1);  // x = 2.5 is the first cell outside
}

TEST(WorkspaceMatrix, OriginFromThePointsSnappedToACell) {
  const std::vector<Vec2> pts{{0.25, 0.31}, {-0.13, 0.05}, {0.61, -0.2}};
  const WorkspaceMatrix m = build_workspace(pts, {});
  EXPECT_NEAR(m.origin.x, -0.2, 1e-12);
  EXPECT_NEAR(m.origin.y, -0.2, 1e-12);
  ASSERT_EQ(m.cells.width(), 9);   // -0.2 .. 0.7
  ASSERT_EQ(m.cells.height(), 6);  // -0.2 .. 0.4
  int ones = 0;
  for (auto c : m.cells.cells()) ones += c;
  EXPECT_EQ(ones, 3);
  EXPECT_EQ(m.cells(4, 5), 1);  // (0.25, 0.31): (0.45, 0.51) from the origin
  EXPECT_EQ(m.cells(0, 2), 1);  // (-0.13, 0.05): (0.07, 0.25)
  EXPECT_EQ(m.cells(8, 0), 1);  // (0.61, -0.2): (0.81, 0.0)
  EXPECT_EQ(m.dropped_points, 0);
}

TEST(WorkspaceMatrix, RejectsBadSpecs) {
  WorkspaceSpec spec;
  spec.cell_m = 0;
  EXPECT_THROW(build_workspace({}, spec), Error);
  spec.cell_m = 0.1;
  spec.width_cells = 0;
  EXPECT_THROW(build_workspace({}, spec), Error);
}

}  // namespace
}  // namespace swarmmap::mapping

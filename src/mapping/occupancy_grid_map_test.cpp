// The occupancy grid as a map kind, through the Map interface only.
#include <gtest/gtest.h>

#include "mapping/map_registry.hpp"
#include "mapping/mapping_test_robot.hpp"
#include "mapping/occupancy_grid_map.hpp"

namespace swarmmap::mapping {
namespace {

// ds_0 (mounted 0.08 m ahead, facing +x) reads 50 = 0.5 m: the hit lies at x = 0.58 m, in cell 23
// of 2.5 cm (0.575 .. 0.600). The other lasers read their table's end (2 m): nothing seen.
SensorFrame one_hit_frame() {
  SensorFrame f;
  f.distance_values = {50.0, 200.0, 200.0, 200.0, 200.0, 200.0};
  return f;
}

TEST(OccupancyGridMap, ALaserReadingMarksItsHitOccupiedAndTheRayFree) {
  MapConfig c;
  c.kind = "occupancy_grid";
  c.grid_cell_m = 0.025;
  std::unique_ptr<Map> m = make_map(testing::thesis_robot(), c);
  EXPECT_STREQ(m->kind(), "occupancy_grid");
  const std::uint64_t v0 = m->version();
  m->insert(Pose2(0.0, 0.0, 0.0), one_hit_frame());
  EXPECT_GT(m->version(), v0);
  EXPECT_EQ(m->state_at({0.585, 0.01}), CellState::Occupied);
  EXPECT_EQ(m->state_at({0.30, 0.01}), CellState::Free);     // on the ray, before the hit
  EXPECT_EQ(m->state_at({0.70, 0.01}), CellState::Unknown);  // beyond the hit
  // One hit (OctoMap's 0.7), one miss (0.4), and nothing known (0.5), to the grid's
  // hundredths of log-odds.
  EXPECT_NEAR(m->occupied_probability({0.585, 0.01}), 0.7, 0.005);
  EXPECT_NEAR(m->occupied_probability({0.30, 0.01}), 0.4, 0.005);
  EXPECT_DOUBLE_EQ(m->occupied_probability({0.70, 0.01}), 0.5);
  // Route planning sees the hit cell as an obstacle and the ray as free.
  const MapGeometry w{{0.5, 0.0}, 0.025, 8, 1};  // cells 20 .. 27, row 0
  Grid<std::uint8_t> occ;
  m->occupancy(w, occ);
  ASSERT_EQ(occ.width(), 8);
  for (int x = 0; x < 8; ++x) EXPECT_EQ(occ(x, 0), x == 3 ? 1 : 0) << x;
  // One occupied cell, reported at its centre.
  const std::vector<Vec2> pts = m->obstacle_points();
  ASSERT_EQ(pts.size(), 1u);
  EXPECT_NEAR(pts[0].x, 0.5875, 1e-9);
  EXPECT_NEAR(pts[0].y, 0.0125, 1e-9);
  // A clone is independent.
  std::unique_ptr<Map> copy = m->clone();
  m->assign_obstacle_points({});
  EXPECT_EQ(m->state_at({0.585, 0.01}), CellState::Unknown);
  EXPECT_EQ(copy->state_at({0.585, 0.01}), CellState::Occupied);
}

TEST(OccupancyGridMap, TheRobotsFootprintIsFree) {
  // No sensors at all: only the body's disc (radius 0.1 m) becomes known, as free.
  OccupancyGridMap m(RobotDescription{}, {}, {}, 0.1);
  m.insert(Pose2(1.0, 1.0, 0.0), SensorFrame{});
  EXPECT_EQ(m.state_at({1.0, 1.0}), CellState::Free);
  EXPECT_EQ(m.state_at({1.06, 0.95}), CellState::Free);
  EXPECT_EQ(m.state_at({1.2, 1.0}), CellState::Unknown);
  const MapBox e = m.extent();
  EXPECT_GT(e.min.x, 0.85);
  EXPECT_LT(e.max.x, 1.15);
  // Footprint off: nothing known.
  OccupancyGridMap off(RobotDescription{}, {}, {}, 0.0);
  off.insert(Pose2(1.0, 1.0, 0.0), SensorFrame{});
  EXPECT_TRUE(off.extent().empty());
}

TEST(OccupancyGridMap, CellSizeIsReadStrictly) {
  auto read = [](const std::string& yaml) {
    return read_map_config(ConfigNode::parse(yaml, "s.yaml"));
  };
  EXPECT_DOUBLE_EQ(read("{kind: occupancy_grid}").grid_cell_m, 0.025);
  EXPECT_DOUBLE_EQ(read("{kind: occupancy_grid, grid_cell_m: 0.05}").grid_cell_m, 0.05);
  for (const char* bad :
       {"{kind: occupancy_grid, grid_cell_m: 0}", "{kind: occupancy_grid, grid_cell_m: -0.1}",
        "{kind: occupancy_grid, cell_size: 0.05}"}) {
    try {
      read(bad);
      ADD_FAILURE() << bad;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("s.yaml:1"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace swarmmap::mapping

#include "mapping/point_map.hpp"

#include <gtest/gtest.h>

#include "core/angle.hpp"
#include "mapping/map_config.hpp"
#include "mapping/map_registry.hpp"
#include "mapping/mapping_test_robot.hpp"

namespace swarmmap::mapping {
namespace {

// ds_0 reads 100 cm and ds_2 50 cm at pose (1, 2) heading +y: points at (1, 3.04) and (1.54, 2)
// (ring 8 cm added, thesis correction 4 cm taken off); the others see nothing.
SensorFrame two_readings() {
  SensorFrame f;
  f.distance_values = {100.0, 200.0, 50.0, 200.0, 200.0, 200.0};
  return f;
}

TEST(PointMap, InsertsTheThesisPointsAndCountsVersions) {
  PointMap m(testing::thesis_robot(), {});
  EXPECT_EQ(m.version(), 0u);
  EXPECT_TRUE(m.extent().empty());
  const Pose2 pose(1.0, 2.0, deg2rad(90));
  m.insert(pose, two_readings());
  ASSERT_EQ(m.points().size(), 2u);
  EXPECT_NEAR(m.points()[0].x, 1.0, 1e-12);
  EXPECT_NEAR(m.points()[0].y, 3.04, 1e-12);
  EXPECT_NEAR(m.points()[1].x, 1.54, 1e-12);
  EXPECT_NEAR(m.points()[1].y, 2.0, 1e-12);
  EXPECT_EQ(m.version(), 1u);
  const MapBox b = m.changed_since(0);
  EXPECT_NEAR(b.min.x, 1.0, 1e-12);
  EXPECT_NEAR(b.max.x, 1.54, 1e-12);
  EXPECT_NEAR(b.max.y, 3.04, 1e-12);
  EXPECT_TRUE(m.changed_since(1).empty());
  // Nothing seen anywhere: no point, no new version.
  SensorFrame none;
  none.distance_values.assign(6, 200.0);
  m.insert(pose, none);
  EXPECT_EQ(m.version(), 1u);
  EXPECT_EQ(m.obstacle_points(), m.points());
}

TEST(PointMap, CellsAreOccupiedWherePointsFallAndUnknownElsewhere) {
  const PointMap m(std::vector<Vec2>{{0.05, 0.05}, {0.31, 0.12}});
  EXPECT_EQ(m.state_at({0.09, 0.01}), CellState::Occupied);  // the same 0.1 m cell
  EXPECT_EQ(m.state_at({0.15, 0.05}), CellState::Unknown);
  EXPECT_EQ(m.occupied_probability({0.09, 0.01}), 1.0);
  EXPECT_EQ(m.occupied_probability({0.15, 0.05}), 0.5);
  const MapGeometry g{{0.0, 0.0}, 0.1, 4, 2};
  const CellStateGrid s = m.snapshot(g);
  EXPECT_EQ(s.at(0, 0), CellState::Occupied);
  EXPECT_EQ(s.at(3, 1), CellState::Occupied);
  EXPECT_EQ(s.at(1, 0), CellState::Unknown);
  Grid<std::uint8_t> occ;
  m.occupancy(g, occ);
  ASSERT_EQ(occ.width(), 4);
  ASSERT_EQ(occ.height(), 2);
  int n = 0;
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 4; ++x) n += occ(x, y);
  EXPECT_EQ(n, 2);
  EXPECT_EQ(occ(3, 1), 1);
}

TEST(PointMap, AssignmentReplacesAndMarksOldAndNewAsChanged) {
  PointMap m(std::vector<Vec2>{{0.0, 0.0}});
  const std::uint64_t v = m.version();
  auto copy = m.clone();
  m.assign_obstacle_points({{5.0, 1.0}});
  const MapBox b = m.changed_since(v);
  EXPECT_EQ(b.min, (Vec2{0.0, 0.0}));
  EXPECT_EQ(b.max, (Vec2{5.0, 1.0}));
  EXPECT_EQ(m.extent().min, (Vec2{5.0, 1.0}));
  EXPECT_EQ(copy->obstacle_points(), (std::vector<Vec2>{{0.0, 0.0}}));  // the copy kept its own
}

TEST(MapChangeLog, AConsumerThatFellBehindGetsABoxCoveringEverything) {
  MapChangeLog log;
  for (int i = 0; i < 200; ++i) {
    MapBox b;
    b.add({static_cast<double>(i), 0.0});
    log.record(b);
  }
  EXPECT_EQ(log.version(), 200u);
  const MapBox recent = log.since(190);
  EXPECT_EQ(recent.min.x, 190.0);  // versions 191..200 hold x = 190..199
  EXPECT_EQ(recent.max.x, 199.0);
  const MapBox all = log.since(3);  // beyond the kept history: includes every older change
  EXPECT_LE(all.min.x, 3.0);
  EXPECT_EQ(all.max.x, 199.0);
  EXPECT_TRUE(log.since(200).empty());
}

TEST(MapRegistry, MakesTheConfiguredKindAndRejectsUnknownOnes) {
  MapConfig c;
  auto m = make_map(testing::thesis_robot(), c);
  EXPECT_STREQ(m->kind(), "points");
  c.kind = "voxels";
  EXPECT_ANY_THROW(make_map(testing::thesis_robot(), c));
  auto root = ConfigNode::parse("mapping: {sensors: ds0, every_steps: 10}\n", "m.yaml");
  const MapConfig r = read_map_config(root.at("mapping"));
  EXPECT_EQ(r.points.sensors, (std::vector<int>{0}));
  EXPECT_EQ(r.every_steps, 10);
  EXPECT_NE(map_keys_markdown().find("`mapping.every_steps`"), std::string::npos);
}

}  // namespace
}  // namespace swarmmap::mapping

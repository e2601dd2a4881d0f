#include "eval/map_score.hpp"

#include <gtest/gtest.h>

#include "core/angle.hpp"
#include "core/error.hpp"
#include "eval/pocket_world_fixture.hpp"
#include "world/rasterize.hpp"
#include "world/ros_map.hpp"

namespace swarmmap::eval {
namespace {

using mapping::CellState;
using mapping::CellStateGrid;

TEST(MapScore, TruthIsRasterisedAndFloodFilledFromTheStart) {
  const MapTruth t = make_map_truth(pocket_world(), 0.1, {0.15, 0.15});
  EXPECT_EQ(t.reachable_cells, 7);
  EXPECT_EQ(t.surface_cells, 15);
  EXPECT_EQ(t.reachable(3, 1), 1);
  EXPECT_EQ(t.reachable(4, 2), 0);
  EXPECT_EQ(t.surface(5, 0), 0);
  EXPECT_EQ(t.surface(4, 1), 1);
}

TEST(MapScore, ATeamsTruthIsReachableFromAnyStart) {
  // A second start inside the walled-off pocket (4, 2): its two cells join the seven, and the
  // walls around it become surface: (5, 1), (5, 2), (5, 3), (5, 4) and (4, 4), 15 + 5 = 20.
  const MapTruth t =
      make_map_truth(pocket_world(), 0.1, std::vector<Vec2>{{0.15, 0.15}, {0.45, 0.25}});
  EXPECT_EQ(t.reachable_cells, 9);
  EXPECT_EQ(t.surface_cells, 20);
  EXPECT_EQ(t.reachable(4, 3), 1);
  // Two starts in one cell count it once.
  EXPECT_EQ(make_map_truth(pocket_world(), 0.1, std::vector<Vec2>{{0.15, 0.15}, {0.16, 0.14}})
                .reachable_cells,
            7);
  EXPECT_THROW(make_map_truth(pocket_world(), 0.1, std::vector<Vec2>{}), Error);
}

TEST(MapScore, BadTruthInputIsAnError) {
  EXPECT_THROW(make_map_truth(pocket_world(), 0.0, {0.15, 0.15}), Error);
  EXPECT_THROW(make_map_truth(pocket_world(), 0.1, {0.35, 0.25}), Error);  // in the wall (3, 2)
  EXPECT_THROW(make_map_truth(pocket_world(), 0.1, {5.0, 0.15}), Error);
}

// The map lives in the robot's frame, whose origin is world (0.3, 0.2): map cell (x, y) of a map
// with origin (-0.3, -0.2) is truth cell (x, y). By hand: 15 cells known, 13 agree ((2, 1) is
// falsely occupied, (3, 2) falsely free); 9 occupied of which 8 are walls; 7 of the 15 surface
// cells occupied; 4 of the 7 reachable cells free ((2, 1) is wrong, (1, 3), (2, 3) unknown).
TEST(MapScore, HandBuiltMapHasTheHandCountedScores) {
  const MapTruth t = make_map_truth(pocket_world(), 0.1, {0.15, 0.15});
  CellStateGrid m;
  m.geometry = {{-0.3, -0.2}, 0.1, 6, 5};
  m.cells = Grid<CellState>(6, 5, CellState::Unknown);
  for (int x = 0; x < 6; ++x) m.cells(x, 0) = CellState::Occupied;
  m.cells(0, 1) = m.cells(0, 2) = CellState::Occupied;
  m.cells(2, 1) = CellState::Occupied;
  for (auto [x, y] : {std::pair{1, 1}, {3, 1}, {1, 2}, {2, 2}, {4, 2}, {3, 2}})
    m.cells(x, y) = CellState::Free;
  const MapScore s = score_map(t, m, Pose2(0.3, 0.2, 0.0));
  EXPECT_EQ(s.known_cells, 15);
  EXPECT_EQ(s.agreeing_cells, 13);
  EXPECT_DOUBLE_EQ(s.map_accuracy, 13.0 / 15);
  EXPECT_EQ(s.map_occupied_cells, 9);
  EXPECT_DOUBLE_EQ(s.occupied_precision, 8.0 / 9);
  EXPECT_DOUBLE_EQ(s.occupied_recall, 7.0 / 15);
  EXPECT_EQ(s.explored_cells, 4);
  EXPECT_DOUBLE_EQ(s.explored_fraction, 4.0 / 7);
  EXPECT_EQ(s.false_free_cells, 1);
  EXPECT_EQ(s.false_occupied_cells, 1);
  // Placed one cell further east, the same map no longer lines up: scores change.
  const MapScore off = score_map(t, m, Pose2(0.4, 0.2, 0.0));
  EXPECT_NE(off.agreeing_cells, 13);
}

// A robot's grid is anchored at its start, not at the world's corner. A 1 m arena (outer faces
// at +-0.51 m) with a 1 cm wall at x in [-0.005, 0.005], y in [-0.3, 0.3], mapped perfectly on
// 0.1 m cells anchored at the world origin (the robot's frame origin): the cells that overlap an
// obstacle Occupied, the others Free. On the world's lattice (edges at -0.51 + k 0.1) the wall
// overlaps one truth cell a row, [-0.01, 0.09), but two map cells, [-0.1, 0) and [0, 0.1): the
// truth cell [-0.11, -0.01), floor, compares with map cell [-0.1, 0), half wall, and counts false
// occupied in each of the wall's 6 rows. On the map's own lattice every cell agrees.
TEST(MapScore, TheTruthOnTheMapsLatticeScoresAPerfectMapPerfect) {
  world::World w;
  w.arena = world::Arena{{0, 0}, 1.0, 1.0, 0.01, 0.1};
  world::OrientedBox wall;
  wall.center = {0, 0};
  wall.yaw = kPi / 2;
  wall.length = 0.6;
  wall.thickness = 0.01;
  w.walls.push_back(wall);
  const Vec2 frame_origin{0.0, 0.0};
  const world::SourceGrid own = world::rasterize(w, 0.1, frame_origin);
  EXPECT_NEAR(own.origin.x, -0.6, 1e-12);  // the last lattice edge at or below -0.51
  CellStateGrid m;
  m.geometry = {own.origin - frame_origin, 0.1, own.occupied.width(), own.occupied.height()};
  m.cells = Grid<CellState>(m.geometry.width, m.geometry.height, CellState::Free);
  for (int y = 0; y < m.geometry.height; ++y)
    for (int x = 0; x < m.geometry.width; ++x)
      if (own.occupied(x, y)) m.cells(x, y) = CellState::Occupied;
  const Pose2 map_to_world(frame_origin.x, frame_origin.y, 0.0);
  const Vec2 start{0.25, 0.25};
  const MapScore aligned =
      score_map(make_map_truth(w, 0.1, std::vector<Vec2>{start}, frame_origin), m, map_to_world);
  EXPECT_EQ(aligned.false_free_cells, 0);
  EXPECT_EQ(aligned.false_occupied_cells, 0);
  EXPECT_DOUBLE_EQ(aligned.map_accuracy, 1.0);
  const MapScore corner = score_map(make_map_truth(w, 0.1, start), m, map_to_world);
  EXPECT_EQ(corner.false_occupied_cells, 6);
  EXPECT_LT(corner.map_accuracy, 1.0);
}

// Cells a surface crosses are part floor, part obstacle. A 0.25 m thick wall at x in [-0.05,
// 0.2], y in [-0.3, 0.3] on 0.1 m cells anchored at 0: column [-0.1, 0) is mixed (and beside the
// solid column [0, 0.1)); a map that holds the mixed column Free and the rest right is right
// (a lidar ray may pass through the floor half). A 1 cm wall is mixed cells only: a map that
// erased it counts its 2 x 6 cells false free.
TEST(MapScore, FacesOfThickObstaclesAreRightEitherWayThinWallsAreNot) {
  auto world_with = [](double x0, double x1) {
    world::World w;
    w.arena = world::Arena{{0, 0}, 1.0, 1.0, 0.01, 0.1};
    world::OrientedBox wall;
    wall.center = {0.5 * (x0 + x1), 0};
    wall.yaw = kPi / 2;
    wall.length = 0.6;
    wall.thickness = x1 - x0;
    w.walls.push_back(wall);
    return w;
  };
  // The map holds the wall's columns 5 and 6 ([-0.1, 0.1)) Free where they are mixed (thick
  // wall) or wherever the wall is (thin wall, erase_wall; rows 1-10, inside the arena ring), every
  // other occupied cell Occupied.
  auto score_with_wall_free = [](const world::World& w, bool erase_wall) {
    const MapTruth t = make_map_truth(w, 0.1, std::vector<Vec2>{{0.35, 0.35}}, Vec2{0, 0});
    CellStateGrid m;
    m.geometry = {t.occupied.origin, 0.1, t.occupied.occupied.width(),
                  t.occupied.occupied.height()};
    m.cells = Grid<CellState>(m.geometry.width, m.geometry.height, CellState::Free);
    for (int y = 0; y < m.geometry.height; ++y)
      for (int x = 0; x < m.geometry.width; ++x) {
        const bool erased = t.mixed(x, y) || (erase_wall && (x == 5 || x == 6) && y > 0 && y < 11);
        if (t.occupied.occupied(x, y) && !erased) m.cells(x, y) = CellState::Occupied;
      }
    return std::pair{t, score_map(t, m, Pose2())};
  };
  const auto [thick_t, thick] = score_with_wall_free(world_with(-0.05, 0.2), false);
  EXPECT_EQ(thick_t.mixed(5, 5), 1);  // cell [-0.1, 0) x [-0.1, 0) (origin -0.6)
  EXPECT_EQ(thick_t.mixed(6, 5), 0);  // solid
  EXPECT_EQ(thick.false_free_cells, 0);
  EXPECT_DOUBLE_EQ(thick.map_accuracy, 1.0);
  const auto [thin_t, thin] = score_with_wall_free(world_with(-0.005, 0.005), true);
  EXPECT_EQ(thin_t.mixed(5, 5), 0);
  EXPECT_EQ(thin.false_free_cells, 12);
}

TEST(MapScore, AnEmptyMapKnowsNothing) {
  const MapTruth t = make_map_truth(pocket_world(), 0.1, {0.15, 0.15});
  const MapScore s = score_map(t, CellStateGrid{}, Pose2());
  EXPECT_EQ(s.known_cells, 0);
  EXPECT_EQ(s.map_accuracy, 0.0);
  EXPECT_EQ(s.explored_fraction, 0.0);
}

// A perfect map in a frame turned by +90 degrees and moved: every cell agrees once the transform
// is applied, and the whole reachable space is explored.
TEST(MapScore, APerfectMapInATurnedFrameScoresOne) {
  const MapTruth t = make_map_truth(pocket_world(), 0.1, {0.15, 0.15});
  const Pose2 map_to_world(0.3, 0.2, kPi / 2);
  CellStateGrid m;
  m.geometry = {{-0.5, -0.5}, 0.1, 10, 10};
  m.cells = Grid<CellState>(10, 10, CellState::Unknown);
  for (int y = 0; y < 10; ++y)
    for (int x = 0; x < 10; ++x) {
      const Vec2 w = map_to_world.transform(m.geometry.center(x, y));
      const int tx = static_cast<int>(std::floor(w.x / 0.1)),
                ty = static_cast<int>(std::floor(w.y / 0.1));
      if (!t.occupied.occupied.in_bounds(tx, ty)) continue;
      m.cells(x, y) = t.occupied.occupied(tx, ty) ? CellState::Occupied : CellState::Free;
    }
  const MapScore s = score_map(t, m, map_to_world);
  EXPECT_EQ(s.known_cells, 30);
  EXPECT_DOUBLE_EQ(s.map_accuracy, 1.0);
  EXPECT_DOUBLE_EQ(s.occupied_precision, 1.0);
  EXPECT_DOUBLE_EQ(s.occupied_recall, 1.0);
  EXPECT_DOUBLE_EQ(s.explored_fraction, 1.0);
  EXPECT_EQ(s.false_free_cells, 0);
}

TEST(CoverageTracker, FirstRecordsAtFiftyAndNinetyPercentAndTheCsvRows) {
  CoverageTracker c("robot0");
  MapScore s;
  const double t[4] = {0.0, 1.0, 2.5, 3.0};
  const double f[4] = {0.2, 0.55, 0.89, 0.95};
  for (int k = 0; k < 4; ++k) {
    s.explored_fraction = f[k];
    s.map_accuracy = 0.99;
    s.false_free_cells = k;
    s.known_cells = 100 * k;
    c.record(t[k], s);
  }
  ASSERT_TRUE(c.t50_s() && c.t90_s());
  EXPECT_EQ(*c.t50_s(), 1.0);
  EXPECT_EQ(*c.t90_s(), 3.0);
  EXPECT_EQ(c.rows().size(), 4u);
  EXPECT_EQ(std::string(CoverageTracker::csv_header()),
            "t_s,map,explored_fraction,map_accuracy,false_free_cells,known_cells");
  EXPECT_EQ(c.csv_rows().substr(0, 44), "0.000,robot0,0.200000,0.990000,0,0\n1.000,rob");
  EXPECT_THROW(c.record(2.0, s), Error);
  const nlohmann::json j = to_json(s, c);
  EXPECT_EQ(j["t50_s"], 1.0);
  EXPECT_EQ(j["t90_s"], 3.0);
  EXPECT_EQ(j["false_free_cells"], 3);
  EXPECT_EQ(j.size(), 9u);
  CoverageTracker never("team");
  s.explored_fraction = 0.4;
  never.record(0.0, s);
  EXPECT_FALSE(never.t50_s());
  EXPECT_FALSE(never.t90_s());
  EXPECT_TRUE(to_json(s, never)["t50_s"].is_null());
}

}  // namespace
}  // namespace swarmmap::eval

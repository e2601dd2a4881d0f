#include "mapping/occupancy_grid.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"

namespace swarmmap::mapping {
namespace {

OccupancyGridConfig decimetre() {
  OccupancyGridConfig c;
  c.cell_m = 0.1;
  return c;
}

TEST(OccupancyGrid, LogOddsNumbersAreOctoMapsInHundredths) {
  const OccupancyGrid g;
  EXPECT_EQ(g.cell_m(), 0.025);
  EXPECT_EQ(g.hit_log_odds(), 85);    // log(0.7 / 0.3) = 0.847
  EXPECT_EQ(g.miss_log_odds(), -41);  // log(0.4 / 0.6) = -0.405
  EXPECT_EQ(g.min_log_odds(), -199);  // log(0.12 / 0.88) = -1.99
  EXPECT_EQ(g.max_log_odds(), 348);   // log(0.97 / 0.03) = 3.48
  EXPECT_EQ(g.occupied_log_odds(), 62);
  EXPECT_EQ(g.free_log_odds(), -41);
  EXPECT_NEAR(probability_of(85), 0.7, 0.001);
  EXPECT_NEAR(probability_of(0), 0.5, 1e-12);
}

TEST(OccupancyGrid, BadConfigurationIsAnError) {
  OccupancyGridConfig c;
  c.cell_m = 0;
  EXPECT_THROW(OccupancyGrid{c}, Error);
  c = {};
  c.cell_m = -0.1;
  EXPECT_THROW(OccupancyGrid{c}, Error);
  c = {};
  c.hit_probability = 0.4;
  EXPECT_THROW(OccupancyGrid{c}, Error);
  c = {};
  c.free_threshold = 0.6;
  EXPECT_THROW(OccupancyGrid{c}, Error);
  c = {};
  c.max_probability = 1.0;
  EXPECT_THROW(OccupancyGrid{c}, Error);
}

TEST(OccupancyGrid, NothingStoredReadsUnknown) {
  const OccupancyGrid g(decimetre());
  EXPECT_TRUE(g.window().empty());
  EXPECT_EQ(g.log_odds(3, -7), 0);
  EXPECT_EQ(g.state(3, -7), CellState::Unknown);
  EXPECT_EQ(g.version(), 0u);
}

// A segment from (0.05, 0.05) to (0.45, 0.05) crosses cells 0..4 of row 0; a hit at (0.57, 0.05)
// is cell 5. Each crossed cell gets one miss, the hit cell one hit.
TEST(OccupancyGrid, OneScanHitsAndMisses) {
  OccupancyGrid g(decimetre());
  ScanUpdate s;
  s.hits.push_back({0.57, 0.05});
  s.free.push_back({{0.05, 0.05}, {0.45, 0.05}});
  g.insert(s);
  for (int x = 0; x <= 4; ++x) {
    EXPECT_EQ(g.log_odds(x, 0), -41) << x;
    EXPECT_EQ(g.state(x, 0), CellState::Free) << x;
  }
  EXPECT_EQ(g.log_odds(5, 0), 85);
  EXPECT_EQ(g.state(5, 0), CellState::Occupied);
  EXPECT_EQ(g.state(6, 0), CellState::Unknown);
  EXPECT_EQ(g.state(0, 1), CellState::Unknown);
  EXPECT_EQ(g.known_cells(), 6);
  EXPECT_EQ(g.version(), 1u);
  EXPECT_EQ(g.dirty_box(), (CellBox{0, 0, 6, 1}));
}

// Two segments over the same cells and a segment through a hit cell, in one scan: each cell is
// updated once, and the hit wins. The same again as a second scan adds once more.
TEST(OccupancyGrid, OneUpdatePerCellPerScan) {
  OccupancyGrid g(decimetre());
  ScanUpdate s;
  s.hits.push_back({0.35, 0.05});
  s.hits.push_back({0.36, 0.04});  // same cell (3, 0)
  s.free.push_back({{0.05, 0.05}, {0.55, 0.05}});
  s.free.push_back({{0.01, 0.09}, {0.59, 0.01}});
  g.insert(s);
  EXPECT_EQ(g.log_odds(0, 0), -41);
  EXPECT_EQ(g.log_odds(2, 0), -41);
  EXPECT_EQ(g.log_odds(3, 0), 85);
  EXPECT_EQ(g.log_odds(5, 0), -41);
  g.insert(s);
  EXPECT_EQ(g.log_odds(0, 0), -82);
  EXPECT_EQ(g.log_odds(3, 0), 170);
  EXPECT_EQ(g.version(), 2u);
}

TEST(OccupancyGrid, HitsAndMissesClamp) {
  OccupancyGrid g(decimetre());
  ScanUpdate hit, miss;
  hit.hits.push_back({0.05, 0.05});
  miss.free.push_back({{0.15, 0.05}, {0.15, 0.05}});
  for (int k = 0; k < 10; ++k) {
    g.insert(hit);
    g.insert(miss);
  }
  EXPECT_EQ(g.log_odds(0, 0), 348);
  EXPECT_EQ(g.log_odds(1, 0), -199);
  // A clamped wall changes its mind after ceil((348 - 61) / 41) = 7 misses, not after 10's worth.
  ScanUpdate cross;
  cross.free.push_back({{0.05, 0.05}, {0.05, 0.05}});
  int n = 0;
  while (g.state(0, 0) == CellState::Occupied) {
    g.insert(cross);
    ++n;
  }
  EXPECT_EQ(n, 7);
  EXPECT_EQ(g.log_odds(0, 0), 348 - 7 * 41);
}

TEST(OccupancyGrid, GrowsInChunksAndKeepsEarlierCells) {
  OccupancyGrid g(decimetre());
  ScanUpdate s;
  s.hits.push_back({0.05, 0.05});
  s.free.push_back({{-0.45, 0.05}, {-0.05, 0.05}});
  g.insert(s);
  const CellBox first = g.window();
  EXPECT_EQ(first.x0 % 64, 0);
  EXPECT_EQ(first.x1 % 64, 0);
  EXPECT_TRUE(first.contains(-5, 0) && first.contains(0, 0));
  // Far away (50 m east, 30 m south): the window grows to hold it, nothing earlier moves.
  ScanUpdate far;
  far.hits.push_back({50.05, -30.05});
  far.free.push_back({{49.0, -30.05}, {50.0, -30.05}});
  g.insert(far);
  EXPECT_TRUE(g.window().contains(500, -301));
  EXPECT_TRUE(g.window().contains(first.x0, first.y0));
  EXPECT_EQ(g.log_odds(0, 0), 85);
  for (int x = -5; x <= -1; ++x) EXPECT_EQ(g.log_odds(x, 0), -41);
  EXPECT_EQ(g.log_odds(500, -301), 85);
  EXPECT_EQ(g.log_odds(495, -301), -41);
  EXPECT_EQ(g.known_cells(), 6 + 10 + 1);  // cells 490..499 missed, 500 hit
  const MapGeometry geo = g.geometry();
  EXPECT_NEAR(geo.origin_m.x, g.window().x0 * 0.1, 1e-12);
  EXPECT_EQ(geo.width, g.window().x1 - g.window().x0);
  EXPECT_EQ(geo.cell_x(50.05), 500 - g.window().x0);
  EXPECT_EQ(g.dirty_box(), (CellBox{-5, -301, 501, 1}));
  g.mark_clean();
  EXPECT_TRUE(g.dirty_box().empty());
}

// Two readers at different versions: each gets the chunks changed after the version it saw, and
// chunk versions survive the window growing west.
TEST(OccupancyGrid, ChangedChunksSinceAVersion) {
  OccupancyGrid g(decimetre());  // chunks of 64 cells = 6.4 m
  ScanUpdate a, b, c;
  a.hits.push_back({0.05, 0.05});    // chunk (0, 0)
  b.hits.push_back({7.05, 0.05});    // chunk (1, 0)
  c.hits.push_back({-20.05, 0.05});  // chunk (-4, 0): the window grows west
  g.insert(a);
  const std::uint64_t planner_saw = g.version();
  g.insert(b);
  g.insert(c);
  EXPECT_EQ(g.changed_chunks_since(0).size(), 3u);
  const std::vector<CellBox> since = g.changed_chunks_since(planner_saw);
  ASSERT_EQ(since.size(), 2u);
  EXPECT_EQ(since[0], (CellBox{-256, 0, -192, 64}));
  EXPECT_EQ(since[1], (CellBox{64, 0, 128, 64}));
  EXPECT_TRUE(g.changed_chunks_since(g.version()).empty());
}

TEST(OccupancyGrid, TooLargeAWindowIsAnError) {
  OccupancyGrid g(decimetre());
  ScanUpdate s;
  s.free.push_back({{0, 0}, {1e5, 0}});  // 1,000,000 cells long
  EXPECT_THROW(g.insert(s), Error);
}

// After 65,535 scans the scan numbers come round; a cell stamped by scan 1 must still be updated
// by the scan that reuses number 1.
TEST(OccupancyGrid, ScanNumbersWrapWithoutLosingUpdates) {
  OccupancyGrid g(decimetre());
  ScanUpdate a, b;
  a.free.push_back({{0.05, 0.05}, {0.05, 0.05}});
  b.hits.push_back({1.05, 0.05});
  g.insert(a);
  for (int k = 0; k < 65534; ++k) g.insert(b);
  g.insert(a);  // scan 65,536: number 1 again
  EXPECT_EQ(g.log_odds(0, 0), -82);
}

TEST(OccupancyGrid, SnapshotAndLogOddsWindow) {
  OccupancyGrid g(decimetre());
  ScanUpdate s;
  s.hits.push_back({0.25, 0.15});
  s.free.push_back({{0.05, 0.15}, {0.15, 0.15}});
  g.insert(s);
  const CellStateGrid snap = g.snapshot({-1, 0, 4, 3});
  EXPECT_EQ(snap.geometry.width, 5);
  EXPECT_EQ(snap.geometry.height, 3);
  EXPECT_NEAR(snap.geometry.origin_m.x, -0.1, 1e-12);
  EXPECT_EQ(snap.at(1, 1), CellState::Free);      // global (0, 1)
  EXPECT_EQ(snap.at(2, 1), CellState::Free);      // global (1, 1)
  EXPECT_EQ(snap.at(3, 1), CellState::Occupied);  // global (2, 1)
  EXPECT_EQ(snap.at(0, 1), CellState::Unknown);
  EXPECT_EQ(snap.at(3, 0), CellState::Unknown);
  const Grid<std::int16_t> raw = g.log_odds_window({0, 1, 3, 2});
  EXPECT_EQ(raw(0, 0), -41);
  EXPECT_EQ(raw(2, 0), 85);
  const CellStateGrid whole = g.snapshot();
  EXPECT_EQ(whole.geometry, g.geometry());
}

// Fusion adds log-odds cell by cell and clamps: a wall both robots saw twice is at 2 x 170 = 340;
// seen four times by each it is at the clamp 348, not 680.
TEST(OccupancyGrid, AddingAnotherGridSumsAndClamps) {
  OccupancyGrid a(decimetre()), b(decimetre());
  ScanUpdate wall, floor;
  wall.hits.push_back({0.05, 0.05});
  floor.free.push_back({{3.05, 3.05}, {3.05, 3.05}});
  for (int k = 0; k < 2; ++k) {
    a.insert(wall);
    b.insert(wall);
  }
  b.insert(floor);
  a.add_log_odds(b);
  EXPECT_EQ(a.log_odds(0, 0), 340);
  EXPECT_EQ(a.log_odds(30, 30), -41);
  for (int k = 0; k < 2; ++k) b.insert(wall);
  a.add_log_odds(b);
  EXPECT_EQ(a.log_odds(0, 0), 348);
  EXPECT_EQ(a.log_odds(30, 30), -82);
  // A raw window (a team delta): cell (0, 0) of it is global (30, 30).
  Grid<std::int16_t> delta(2, 1, 0);
  delta(0, 0) = -300;
  delta(1, 0) = 100;
  a.add_log_odds(30, 30, delta);
  EXPECT_EQ(a.log_odds(30, 30), -199);
  EXPECT_EQ(a.log_odds(31, 30), 100);
  OccupancyGridConfig other;
  other.cell_m = 0.05;
  EXPECT_THROW(a.add_log_odds(OccupancyGrid(other)), Error);
}

}  // namespace
}  // namespace swarmmap::mapping

#include "report/ros_map_export.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.hpp"
#include "mapping/occupancy_grid.hpp"
#include "world/ros_map.hpp"

namespace swarmmap::report {
namespace {

using mapping::CellState;

// An occupancy grid with free, occupied and unknown cells, written as a ROS map and read back:
// the PGM holds 254 / 0 / 205 cell for cell (row 0 = north), and world::load_ros_map finds
// exactly the occupied cells at the right origin and resolution.
TEST(RosMapExport, AnOccupancyGridReadsBackCellByCell) {
  mapping::OccupancyGridConfig cfg;
  cfg.cell_m = 0.05;
  mapping::OccupancyGrid grid(cfg);
  mapping::ScanUpdate s;
  s.hits.push_back({0.52, 0.11});
  s.hits.push_back({0.52, 0.16});
  s.free.push_back({{0.02, 0.11}, {0.48, 0.11}});
  s.free.push_back({{0.02, 0.02}, {0.02, 0.28}});
  grid.insert(s);
  const mapping::CellStateGrid snap = grid.snapshot({-2, -1, 14, 8});
  const auto dir = std::filesystem::temp_directory_path() / "swarmmap-grid-export";
  std::filesystem::create_directories(dir);
  const std::string yaml = (dir / "map_r0.yaml").string();
  write_cell_state_map(yaml, snap, {1.0, -2.0});

  std::ifstream f(dir / "map_r0.pgm", std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  const std::string pgm = ss.str();
  const std::string header = "P5\n16 9\n255\n";
  ASSERT_EQ(pgm.substr(0, header.size()), header);
  ASSERT_EQ(pgm.size(), header.size() + 16 * 9);
  int free = 0, occupied = 0;
  for (int y = 0; y < 9; ++y)
    for (int x = 0; x < 16; ++x) {
      const auto v = static_cast<unsigned char>(pgm[header.size() + (8 - y) * 16 + x]);
      const CellState c = snap.cells(x, y);
      EXPECT_EQ(v, c == CellState::Free       ? 254
                   : c == CellState::Occupied ? 0
                                              : 205)
          << x << "," << y;
      free += c == CellState::Free;
      occupied += c == CellState::Occupied;
    }
  EXPECT_EQ(occupied, 2);       // cells (10, 2) and (10, 3)
  EXPECT_EQ(free, 10 + 6 - 1);  // row 2 x 0..9, column 0 y 0..5, (0, 2) shared

  std::vector<std::string> warnings;
  const world::World w = world::load_ros_map(yaml, {}, warnings);
  ASSERT_TRUE(w.source_grid);
  const world::SourceGrid& g = *w.source_grid;
  EXPECT_DOUBLE_EQ(g.resolution_m, 0.05);
  EXPECT_NEAR(g.origin.x, -0.1 + 1.0, 1e-12);
  EXPECT_NEAR(g.origin.y, -0.05 - 2.0, 1e-12);
  ASSERT_EQ(g.occupied.width(), 16);
  ASSERT_EQ(g.occupied.height(), 9);
  for (int y = 0; y < 9; ++y)
    for (int x = 0; x < 16; ++x)
      EXPECT_EQ(g.occupied(x, y) != 0, snap.cells(x, y) == CellState::Occupied) << x << "," << y;
  std::filesystem::remove_all(dir);
}

TEST(RosMapExport, AnEmptyMapIsAnError) {
  EXPECT_THROW(write_cell_state_map("/tmp/never.yaml", mapping::CellStateGrid{}), Error);
}

}  // namespace
}  // namespace swarmmap::report

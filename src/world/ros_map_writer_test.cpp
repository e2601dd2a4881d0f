#include "world/ros_map_writer.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "world/ros_map.hpp"

namespace swarmmap::world {
namespace {

TEST(RosMapWriter, WritesAMapThatMapServerSemanticsReadBackCellByCell) {
  const auto dir = std::filesystem::temp_directory_path() / "swarmmap-rosmap-writer";
  std::filesystem::create_directories(dir);
  // 5 x 3 cells of 0.1 m from (-1, 2): an L of occupied cells, a free cell, the rest unknown.
  Grid<MapCell> g(5, 3, MapCell::Unknown);
  g(0, 0) = g(1, 0) = g(2, 0) = g(0, 1) = g(0, 2) = MapCell::Occupied;
  g(3, 2) = MapCell::Free;
  const std::string yaml = (dir / "map_r0.yaml").string();
  write_ros_map(yaml, g, 0.1, {-1.0, 2.0});

  // The image: P5, 5 x 3, row 0 = north (y = 2).
  std::ifstream f(dir / "map_r0.pgm", std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  const std::string pgm = ss.str();
  const std::string header = "P5\n5 3\n255\n";
  ASSERT_EQ(pgm.substr(0, header.size()), header);
  ASSERT_EQ(pgm.size(), header.size() + 15);
  const auto px = [&](int col, int row) {
    return static_cast<unsigned char>(pgm[header.size() + row * 5 + col]);
  };
  EXPECT_EQ(px(0, 0), 0);    // (0, 2) occupied
  EXPECT_EQ(px(3, 0), 254);  // (3, 2) free
  EXPECT_EQ(px(4, 0), 205);  // unknown
  EXPECT_EQ(px(2, 2), 0);    // (2, 0) occupied, south row last

  // Read back with the ROS reader: exactly the occupied cells, same origin and resolution.
  std::vector<std::string> warnings;
  const World w = load_ros_map(yaml, {}, warnings);
  ASSERT_TRUE(w.source_grid);
  const SourceGrid& s = *w.source_grid;
  EXPECT_DOUBLE_EQ(s.resolution_m, 0.1);
  EXPECT_DOUBLE_EQ(s.origin.x, -1.0);
  EXPECT_DOUBLE_EQ(s.origin.y, 2.0);
  ASSERT_EQ(s.occupied.width(), 5);
  ASSERT_EQ(s.occupied.height(), 3);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 5; ++x)
      EXPECT_EQ(s.occupied(x, y) != 0, g(x, y) == MapCell::Occupied) << x << "," << y;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace swarmmap::world

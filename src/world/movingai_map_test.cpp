// The Moving AI reader: file coordinates, the north-up flip of the World view, the real
// benchmark files (when ../shared is present), and malformed files rejected with their line.
#include "world/movingai_map.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "core/atomic_file.hpp"
#include "core/error.hpp"

namespace swarmmap::world {
namespace {

const char* kSmall =
    "type octile\nheight 3\nwidth 4\nmap\n"
    "..@.\n"
    "T.GS\n"
    "W..O\n";

int error_line(const std::string& text, bool scen = false) {
  try {
    if (scen)
      parse_movingai_scen(text, "x.scen");
    else
      parse_movingai_grid(text, "x.map");
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), scen ? "x.scen" : "x.map");
    return e.line();
  }
  return -1;
}

TEST(MovingAiMap, ParsesCellsInFileCoordinates) {
  const auto g = parse_movingai_grid(kSmall, "small.map");
  ASSERT_EQ(g.width(), 4);
  ASSERT_EQ(g.height(), 3);
  const int expect[3][4] = {{0, 0, 1, 0}, {1, 0, 0, 0}, {1, 0, 0, 1}};
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 4; ++x) EXPECT_EQ(g(x, y), expect[y][x]) << x << "," << y;
}

TEST(MovingAiMap, WorldViewIsNorthUpWithFlipRecorded) {
  const std::string dir = std::filesystem::temp_directory_path() / "swarmmap_movingai_test";
  std::filesystem::create_directories(dir);
  write_file_atomic(dir + "/small.map", kSmall);
  const World w = load_movingai_map(dir + "/small.map", 0.5);
  ASSERT_TRUE(w.source_grid.has_value());
  const auto& sg = *w.source_grid;
  EXPECT_TRUE(sg.file_rows_top_down);
  EXPECT_EQ(sg.resolution_m, 0.5);
  // File row 0 ("..@.") is the north row: source_grid row 2.
  EXPECT_EQ(sg.occupied(2, 2), 1);
  EXPECT_EQ(sg.occupied(0, 0), 1);  // file row 2 starts with 'W'
  EXPECT_EQ(sg.occupied(3, 0), 1);  // ... and ends with 'O'
  EXPECT_EQ(sg.occupied(1, 0), 0);
  // Boxes cover exactly the 4 blocked cells (@, T, W, O; 0.25 m^2 each).
  double area = 0;
  for (const auto& b : w.boxes) area += b.length * b.thickness;
  EXPECT_NEAR(area, 4 * 0.25, 1e-12);
  EXPECT_NEAR(w.bounds().max.x, 2.0, 1e-12);
  EXPECT_NEAR(w.bounds().max.y, 1.5, 1e-12);
  EXPECT_THROW(load_movingai_map(dir + "/small.map", 0.0), Error);
  std::filesystem::remove_all(dir);
}

TEST(MovingAiMap, MalformedMapsNameTheLine) {
  EXPECT_EQ(error_line("typo octile\nheight 1\nwidth 1\nmap\n.\n"), 1);
  EXPECT_EQ(error_line("type octile\nheigth 1\nwidth 1\nmap\n.\n"), 2);
  EXPECT_EQ(error_line("type octile\nheight 1\nwidth x\nmap\n.\n"), 3);
  EXPECT_EQ(error_line("type octile\nheight 1\nwidth 1\nmop\n.\n"), 4);
  EXPECT_EQ(error_line("type octile\nheight 2\nwidth 3\nmap\n...\n..\n"), 6);   // short row
  EXPECT_EQ(error_line("type octile\nheight 2\nwidth 3\nmap\n...\n"), 6);       // missing row
  EXPECT_EQ(error_line("type octile\nheight 1\nwidth 3\nmap\n...\n...\n"), 6);  // extra row
  EXPECT_EQ(error_line("type octile\nheight 0\nwidth 3\nmap\n"), 2);
  // A 43-byte file claiming 100000 x 100000 (10^10 cells) is refused at its first missing row,
  // before a grid is allocated (issue 14 item 30; this was bad_alloc).
  EXPECT_EQ(error_line("type octile\nheight 100000\nwidth 100000\nmap\n"), 5);
  EXPECT_EQ(error_line("type octile\nheight 100000\nwidth 100000\nmap\n" + std::string(9, '.')), 5);
  EXPECT_THROW(read_movingai_grid("/no/such/file.map"), Error);
}

TEST(MovingAiScen, ParsesAndRejectsMalformedRows) {
  const auto p = parse_movingai_scen(
      "version 1\n0\tarena.map\t49\t49\t19\t26\t19\t29\t3.00000000\n"
      "3\tarena.map\t49\t49\t1\t2\t3\t4\t2.41421356\r\n",
      "x.scen");
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p[1].bucket, 3);
  EXPECT_EQ(p[1].start_x, 1);
  EXPECT_EQ(p[1].goal_y, 4);
  EXPECT_DOUBLE_EQ(p[1].optimal_length, 2.41421356);
  EXPECT_EQ(p[1].line, 3);
  EXPECT_EQ(error_line("version 2\n", true), 1);
  EXPECT_EQ(error_line("version 1\n0\tarena.map\t49\t49\t19\t26\t19\t29\n", true), 2);
  EXPECT_EQ(
      error_line("version 1\n0\ta.map\t49\t49\t1\t1\t1\t1\t1\n0\ta.map\t49\t49\tx\t1\t1\t1\t1\n",
                 true),
      3);
  EXPECT_EQ(error_line("version 1\n0\ta.map\t49\t49\t1\t1\t1\t1\tnan\n", true), 2);
  EXPECT_EQ(error_line("version 1\n0\ta.map\t49\t49\t1\t1\t1\t1\t-1\n", true), 2);
}

TEST(MovingAiMap, BenchmarkFilesLoad) {
  const std::string dir = std::string(SWARMMAP_ROOT) + "/../shared/datasets/movingai";
  if (!std::filesystem::exists(dir + "/arena.map"))
    GTEST_SKIP() << "missing " << dir << "/arena.map (../shared/datasets/movingai not present)";
  const auto g = read_movingai_grid(dir + "/arena.map");
  EXPECT_EQ(g.width(), 49);
  EXPECT_EQ(g.height(), 49);
  EXPECT_EQ(g(0, 0), 1);  // the first line is all 'T'
  const auto scen = read_movingai_scen(dir + "/arena.map.scen");
  EXPECT_EQ(scen.size(), 130u);
  EXPECT_EQ(read_movingai_scen(dir + "/maze512-1-0.map.scen").size(), 12120u);
  EXPECT_EQ(read_movingai_scen(dir + "/random512-10-0.map.scen").size(), 1780u);
  for (const auto& p : scen) {
    EXPECT_EQ(g(p.start_x, p.start_y), 0);
    EXPECT_EQ(g(p.goal_x, p.goal_y), 0);
  }
}

}  // namespace
}  // namespace swarmmap::world

// The thesis workspace CSV: first line = north-most row, y = 0 south in memory, round trip.
#include "mapping/workspace_csv.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "core/atomic_file.hpp"
#include "core/error.hpp"

namespace swarmmap::mapping {
namespace {

int error_line(const std::string& text) {
  try {
    parse_workspace_csv(text, "w.csv");
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), "w.csv");
    return e.line();
  }
  return -1;
}

TEST(WorkspaceCsv, FirstLineIsTheNorthRow) {
  const auto g = parse_workspace_csv("1,0,0\n0,0,1\r\n0,1,0\n\n", "w.csv");
  ASSERT_EQ(g.width(), 3);
  ASSERT_EQ(g.height(), 3);
  EXPECT_EQ(g(0, 2), 1);  // first line, west cell: north-west corner
  EXPECT_EQ(g(2, 1), 1);
  EXPECT_EQ(g(1, 0), 1);  // last line: the south row
  EXPECT_EQ(g(0, 0), 0);
  EXPECT_EQ(format_workspace_csv(g), "1,0,0\n0,0,1\n0,1,0\n");
  // numpy's savetxt of a float matrix writes 1.0 / 0.0
  EXPECT_EQ(parse_workspace_csv("1.0, 0.0\n", "w.csv")(0, 0), 1);
}

TEST(WorkspaceCsv, RoundTripThroughAFile) {
  Grid<std::uint8_t> g(5, 4, 0);
  g(4, 3) = g(0, 0) = g(2, 1) = 1;
  const std::string path = std::filesystem::temp_directory_path() / "swarmmap_workspace_test.csv";
  write_workspace_csv(path, g);
  EXPECT_EQ(read_workspace_csv(path), g);
  EXPECT_EQ(read_file(path).substr(0, 10), "0,0,0,0,1\n");
  std::filesystem::remove(path);
}

TEST(WorkspaceCsv, MalformedFilesNameTheLine) {
  EXPECT_EQ(error_line(""), 1);
  EXPECT_EQ(error_line("0,1\n0,2\n"), 2);
  EXPECT_EQ(error_line("0,1\n0,1,0\n"), 2);
  EXPECT_EQ(error_line("0,1\n\n0,,1\n"), 3);
  EXPECT_THROW(read_workspace_csv("/no/such/workspace.csv"), Error);
}

}  // namespace
}  // namespace swarmmap::mapping

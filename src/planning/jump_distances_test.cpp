// JPS+ (jump_distances.hpp), whole or its diagonal half (JumpMode::DiagonalTable), must
// reproduce the online bit-row jumps exactly: every jump from
// every free cell in all 8 directions, toward several goals, on random maps and on the Moving AI
// arena; and whole searches with identical paths and expansion counts.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include "planning/jump_point_search.hpp"
#include "planning/random_map.hpp"

namespace swarmmap::planning {
namespace {

// Every free cell, every direction, each goal: the table's jump equals the scan's.
int compare_all_jumps(const GridMap& map, const std::vector<Cell>& goals) {
  JumpPointSearch online(map, JumpMode::Online), table(map, JumpMode::Precomputed),
      diagonal(map, JumpMode::DiagonalTable);
  int jumps_found = 0;
  for (const Cell goal : goals)
    for (int y = 0; y < map.height(); ++y)
      for (int x = 0; x < map.width(); ++x) {
        if (!map.passable({x, y})) continue;
        for (const auto& s : JumpDistances::kSteps) {
          const auto a = online.jump({x, y}, s[0], s[1], goal);
          const auto b = table.jump({x, y}, s[0], s[1], goal);
          const auto c = diagonal.jump({x, y}, s[0], s[1], goal);
          EXPECT_EQ(a.has_value(), b.has_value()) << x << "," << y << " " << s[0] << s[1];
          EXPECT_EQ(a, c) << x << "," << y << " " << s[0] << s[1];
          if (a && b) {
            EXPECT_EQ(*a, *b) << x << "," << y << " " << s[0] << s[1];
            ++jumps_found;
          }
        }
      }
  EXPECT_EQ(table.mode(), JumpMode::Precomputed);
  EXPECT_EQ(online.mode(), JumpMode::Online);
  EXPECT_EQ(diagonal.mode(), JumpMode::DiagonalTable);
  return jumps_found;
}

TEST(JumpDistances, OpenGridDistancesAreWallDistances) {
  // No obstacles: no forced neighbours, so every jump runs to the border: E from (2, 3) on a
  // 10 x 6 grid has 7 free cells ahead, NE from there min(7, 2) = 2.
  const GridMap map(Grid<std::uint8_t>(10, 6, 0));
  const JumpDistances d(map);
  const auto& c = d.at(map.index({2, 3}));
  EXPECT_EQ(c[JumpDistances::direction(1, 0)], -7);
  EXPECT_EQ(c[JumpDistances::direction(-1, 0)], -2);
  EXPECT_EQ(c[JumpDistances::direction(0, 1)], -2);
  EXPECT_EQ(c[JumpDistances::direction(0, -1)], -3);
  EXPECT_EQ(c[JumpDistances::direction(1, 1)], -2);
  EXPECT_EQ(c[JumpDistances::direction(-1, -1)], -2);
}

TEST(JumpDistances, ForcedNeighbourStopsTheStraightJump) {
  // Obstacle at (5, 4): moving east along y = 3, cell (6, 3) has a free side cell (6, 4) whose
  // cell behind, (5, 4), is blocked: a jump point 4 steps east of (2, 3).
  Grid<std::uint8_t> g(10, 6, 0);
  g(5, 4) = 1;
  const GridMap map(g);
  const JumpDistances d(map);
  EXPECT_EQ(d.at(map.index({2, 3}))[JumpDistances::direction(1, 0)], 4);
  // North along x = 4 from (4, 1): (4, 5) has the free side cell (5, 5) with (5, 4) blocked
  // behind it, a jump point 4 steps on. So the NE diagonal from (3, 0) stops at once, at (4, 1).
  EXPECT_EQ(d.at(map.index({4, 1}))[JumpDistances::direction(0, 1)], 4);
  EXPECT_EQ(d.at(map.index({3, 0}))[JumpDistances::direction(1, 1)], 1);
  JumpPointSearch table(map, JumpMode::Precomputed);
  EXPECT_EQ(table.jump({3, 0}, 1, 1, {0, 0}), (Cell{4, 1}));
  // A goal on the ray before the jump point ends the jump there.
  EXPECT_EQ(table.jump({2, 3}, 1, 0, {4, 3}), (Cell{4, 3}));
  // A blocked move: south-west from (0, 0) leaves the map.
  EXPECT_EQ(table.jump({0, 0}, -1, -1, {5, 5}), std::nullopt);
}

TEST(JumpDistances, EveryJumpMatchesTheOnlineScanOnRandomMaps) {
  int found = 0;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    const int w = 30 + int(seed) * 7, h = 20 + int(seed) * 5;  // widths across 64-bit words
    const GridMap map(random_map(w, h, 0.05 * double(seed % 6), seed));
    found += compare_all_jumps(map, {{0, 0}, {w / 2, h / 3}, {w - 1, h - 1}, {w / 3, h - 2}});
  }
  EXPECT_GT(found, 10000);
}

TEST(JumpDistances, SameSearchesAsOnlineJps) {
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    const GridMap map(random_map(64, 48, 0.05 + 0.01 * double(seed), seed));
    JumpPointSearch online(map, JumpMode::Online), table(map, JumpMode::Precomputed),
        diagonal(map, JumpMode::DiagonalTable);
    for (int k = 0; k < 6; ++k) {
      PlanQuery q;
      q.start = {int(seed * 7 + k * 3) % 64, int(seed * 3 + k) % 48};
      q.goal = {int(seed * 11 + k * 17) % 64, int(seed * 5 + k * 13) % 48};
      const PlanResult a = online.solve(q), b = table.solve(q), c = diagonal.solve(q);
      ASSERT_EQ(a.status, b.status);
      ASSERT_EQ(a.status, c.status);
      EXPECT_EQ(a.path, b.path) << seed << " " << k;
      EXPECT_EQ(a.path, c.path) << seed << " " << k;
      EXPECT_EQ(a.stats.expansions, b.stats.expansions) << seed << " " << k;
      EXPECT_EQ(a.stats.expansions, c.stats.expansions) << seed << " " << k;
    }
  }
}

TEST(JumpDistances, AutoModeBuildsTheWholeTableExceptOnLargeMapsWithoutDiagonals) {
  // 254 x 254 pads to 256 x 256 = kAutoTableCells cells: the table. 255 x 255 one more row and
  // column: the table too, since every free cell has a diagonal move. A serpentine of one-cell
  // corridors of the same size has none: bit-row scans for straight jumps, the diagonal table
  // for diagonal ones. Each answers as the online scans do.
  const GridMap small(Grid<std::uint8_t>(254, 254, 0)), large(Grid<std::uint8_t>(255, 255, 0));
  ASSERT_EQ(small.padded_size(), kAutoTableCells);
  JumpPointSearch a(small), b(large);
  PlanQuery q;
  q.start = {3, 5};
  q.goal = {200, 17};
  const PlanResult ra = a.solve(q), rb = b.solve(q);
  EXPECT_EQ(a.mode(), JumpMode::Precomputed);
  EXPECT_EQ(b.mode(), JumpMode::Precomputed);
  ASSERT_EQ(ra.status, PlanStatus::Exact);
  EXPECT_EQ(ra.path, rb.path);
  EXPECT_NEAR(ra.stats.length_cells, 185 + 12 * std::numbers::sqrt2, 1e-9);  // octile

  // Free rows at even y; each odd row blocked but for one opening, at alternating ends.
  Grid<std::uint8_t> snake(255, 255, 0);
  for (int y = 1; y < 255; y += 2)
    for (int x = 0; x < 255; ++x) snake(x, y) = x == ((y / 2) % 2 == 0 ? 254 : 0) ? 0 : 1;
  const GridMap maze(snake);
  JumpPointSearch c(maze), online(maze, JumpMode::Online);
  q.start = {0, 0};
  q.goal = {10, 6};
  const PlanResult rc = c.solve(q), ro = online.solve(q);
  EXPECT_EQ(c.mode(), JumpMode::DiagonalTable);
  ASSERT_EQ(rc.status, PlanStatus::Exact);
  EXPECT_EQ(rc.path, ro.path);
  EXPECT_EQ(rc.stats.expansions, ro.stats.expansions);
  // Three full rows and a half, then the openings' steps: 3 x 254 + 244 along, 6 up.
  EXPECT_NEAR(rc.stats.length_cells, 3 * 254 + 244 + 6, 1e-9);
}

// Moving AI .map body: '.', 'G' and 'S' passable, anything else blocked (planning must not
// depend on world/, which owns the real reader).
Grid<std::uint8_t> read_map(const std::string& path) {
  std::ifstream in(path);
  std::string word, line;
  int w = 0, h = 0;
  while (in >> word && word != "map") {
    if (word == "height") in >> h;
    if (word == "width") in >> w;
  }
  Grid<std::uint8_t> g(w, h, 1);
  std::getline(in, line);
  for (int y = 0; y < h && std::getline(in, line); ++y)
    for (int x = 0; x < w && x < int(line.size()); ++x)
      g(x, y) = (line[x] == '.' || line[x] == 'G' || line[x] == 'S') ? 0 : 1;
  return g;
}

TEST(JumpDistances, EveryJumpMatchesOnArena) {
  const std::string path = std::string(SWARMMAP_ROOT) + "/../shared/datasets/movingai/arena.map";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "missing " << path;
  const GridMap map(read_map(path));
  ASSERT_EQ(map.width(), 49);
  EXPECT_GT(compare_all_jumps(map, {{1, 1}, {24, 24}, {40, 13}}), 5000);
}

}  // namespace
}  // namespace swarmmap::planning

// The MLIF layers on small fused grids whose every cell the test sets: exact counts of the cells
// each layer changes and of what it leaves.
#include "team/mlif.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "core/error.hpp"
#include "team/fusion.hpp"

namespace swarmmap::team {
namespace {

using mapping::CellBox;
using mapping::CellState;
using mapping::OccupancyGrid;

std::int64_t count(const OccupancyGrid& g, CellState s) {
  std::int64_t n = 0;
  const CellBox& w = g.window();
  for (int y = w.y0; y < w.y1; ++y)
    for (int x = w.x0; x < w.x1; ++x) n += g.state(x, y) == s;
  return n;
}

// A grid whose cells (x0.., y0..) are set from rows of text: '#' occupied (clamped high), '.'
// free (clamped low), ' ' unknown. Row 0 is the southernmost.
OccupancyGrid from_rows(int x0, int y0, const std::vector<std::string>& rows) {
  OccupancyGrid g;
  int w = 0;
  for (const auto& r : rows) w = std::max(w, static_cast<int>(r.size()));
  Grid<std::int16_t> cells(w, static_cast<int>(rows.size()), 0);
  for (std::size_t y = 0; y < rows.size(); ++y)
    for (std::size_t x = 0; x < rows[y].size(); ++x)
      cells(static_cast<int>(x), static_cast<int>(y)) = rows[y][x] == '#'   ? g.max_log_odds()
                                                        : rows[y][x] == '.' ? g.min_log_odds()
                                                                            : 0;
  g.add_log_odds(x0, y0, cells);
  return g;
}

TEST(Mlif, RemovesOccupiedComponentsBelowTheSizeAndKeepsTheRest) {
  OccupancyGrid g = from_rows(0, 0,
                              {"..........",
                               ".#......#.",  // a 1-cell speck; a diagonal pair with row 2
                               "........ #",  //   (8-connected: one component of 2)
                               "..##......",  // a 2-cell speck
                               "..........",
                               "#####.....",  // a 5-cell wall; with the 2 cells north of its end
                               "....##....",
                               "......#...",  // diagonal to the wall: joins it (8 cells)
                               ".........."});
  EXPECT_EQ(count(g, CellState::Occupied), 1 + 2 + 2 + 8);
  MlifConfig c;
  c.min_speck_cells = 3;
  EXPECT_EQ(remove_specks(g, c), 5);
  EXPECT_EQ(count(g, CellState::Occupied), 8);
  EXPECT_EQ(g.state(1, 1), CellState::Unknown);  // a removed speck reads unknown, not free
  EXPECT_EQ(g.state(6, 7), CellState::Occupied);
  c.min_speck_cells = 9;  // the wall itself is below 9
  EXPECT_EQ(remove_specks(g, c), 8);
  EXPECT_EQ(count(g, CellState::Occupied), 0);
  c.min_speck_cells = 0;
  EXPECT_THROW(remove_specks(g, c), Error);
}

TEST(Mlif, CellsOnlyADepartedRobotSawFadeOverTheAgeOutTime) {
  // Robot 0 knows cells x 0..5, robot 1 cells x 4..9 (row y 0..1, all free): fused x 0..9.
  const OccupancyGrid g0 = from_rows(0, 0, {"......", "......"});
  const OccupancyGrid g1 = from_rows(4, 0, {"......", "......"});
  const std::vector<mapping::GridInFrame> in = {{&g0, g0.window(), {}}, {&g1, g1.window(), {}}};
  OccupancyGrid fused = fuse_log_odds(in, {});
  const CellBox box{0, 0, 10, 2};
  const Grid<std::uint32_t> mask = source_mask(in, box, fused.cell_m());
  EXPECT_EQ(mask(0, 0), 1u);
  EXPECT_EQ(mask(4, 1), 3u);
  EXPECT_EQ(mask(9, 0), 2u);
  const std::int16_t only_one = fused.log_odds(8, 0);  // g1's min alone
  EXPECT_EQ(only_one, g1.min_log_odds());
  MlifConfig c;
  c.age_out_s = 20.0;
  const std::vector<double> since = {0.0, 10.0};  // robot 1 left 10 s ago
  // Robot 1's own cells: x 6..9, two rows = 8 cells, halved; the shared x 4..5 stay.
  EXPECT_EQ(age_out_departed(fused, mask, box, 0b10, since, c), 8);
  EXPECT_EQ(fused.log_odds(8, 0), static_cast<std::int16_t>(std::lround(only_one * 0.5)));
  EXPECT_EQ(fused.log_odds(5, 1), fuse_log_odds(in, {}).log_odds(5, 1));
  const std::vector<double> later = {0.0, 25.0};
  EXPECT_EQ(age_out_departed(fused, mask, box, 0b10, later, c), 8);
  const CellBox& w = fused.window();
  EXPECT_EQ(count(fused, CellState::Unknown), std::int64_t{w.x1 - w.x0} * (w.y1 - w.y0) - 12);
  EXPECT_EQ(count(fused, CellState::Free), 12);  // robot 0's x 0..5 in two rows
  // Nothing departed: nothing changes.
  EXPECT_EQ(age_out_departed(fused, mask, box, 0, later, c), 0);
  EXPECT_THROW(age_out_departed(fused, mask, box, 0b100, later, c), Error);
}

TEST(Mlif, ATeammateSeenWhereItStoodIsClearedOnceItMovesOnAndAWallIsKept) {
  MlifConfig c;
  c.body_radius_m = 0.05;  // plus one cell of 0.025 m: centres within 0.075 m
  TeammateBodyFilter f(c);
  // A wall along row y = 0 (cells x 0..19), free space above; a teammate stands with its
  // centre at (0.2625, 0.2625) = the centre of cell (10, 10).
  std::vector<std::string> rows(20, std::string(20, '.'));
  rows[0] = std::string(20, '#');
  OccupancyGrid before = from_rows(0, 0, rows);
  const std::vector<Vec2> none;
  f.observe(before, none);  // the wall seen with no teammate near: a wall
  // Another robot's readings mark the teammate's body: the 3 x 3 cells around (10, 10).
  for (int y = 9; y <= 11; ++y) rows[static_cast<std::size_t>(y)].replace(9, 3, "###");
  const OccupancyGrid with_body = from_rows(0, 0, rows);
  const std::vector<Vec2> at_body = {{0.2625, 0.2625}};
  f.observe(with_body, at_body);
  EXPECT_EQ(f.phantoms(), 0);                        // still standing there: not yet a phantom
  const std::vector<Vec2> moved = {{0.2625, 0.40}};  // 0.1375 m north: no longer covering row 9
  f.observe(with_body, moved);
  // The nearest body cell, (10, 11) with centre (0.2625, 0.2875), is 0.1125 m from the new
  // position, beyond 0.075 m: none is covered, and all 9 are phantoms.
  EXPECT_EQ(f.phantoms(), 9);
  OccupancyGrid out = with_body;
  EXPECT_EQ(f.apply(out), 9);
  EXPECT_EQ(count(out, CellState::Occupied), 20);  // the wall
  EXPECT_EQ(out.state(10, 10), CellState::Unknown);
  // A later reading hits (9, 9) again with no teammate near: a wall after all.
  OccupancyGrid hit_again = with_body;
  Grid<std::int16_t> one(1, 1, -1);  // its log-odds drop by one: no new hit
  hit_again.add_log_odds(9, 9, one);
  f.observe(hit_again, none);
  EXPECT_EQ(f.phantoms(), 9);  // lower odds are no new hit
  OccupancyGrid rising = from_rows(0, 0, rows);
  Grid<std::int16_t> less(3, 3, static_cast<std::int16_t>(-rising.hit_log_odds()));
  rising.add_log_odds(9, 9, less);  // the body, one hit below the clamp
  f.observe(rising, at_body);       // teammate back: touched at the lower value
  f.observe(rising, none);          // it leaves: phantoms again
  EXPECT_EQ(f.phantoms(), 9);
  Grid<std::int16_t> hit(1, 1, rising.hit_log_odds());
  rising.add_log_odds(9, 9, hit);  // a new hit at (9, 9), nobody there
  f.observe(rising, none);
  EXPECT_EQ(f.phantoms(), 8);
  OccupancyGrid out2 = rising;
  EXPECT_EQ(f.apply(out2), 8);
  EXPECT_EQ(count(out2, CellState::Occupied), 21);
  c.body_radius_m = 0.0;
  EXPECT_THROW(TeammateBodyFilter{c}, Error);
}

}  // namespace
}  // namespace swarmmap::team

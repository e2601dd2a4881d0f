// JPS must give exactly 8-connected A*'s lengths with fewer expansions; Theta* any-angle paths
// are straight where the grid is open and never longer than A*'s (checked on random maps).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "planning/jump_point_search.hpp"
#include "planning/line_of_sight.hpp"
#include "planning/planner.hpp"
#include "planning/random_map.hpp"

namespace swarmmap::planning {
namespace {

PlanResult plan(const GridMap& map, Algorithm a, Cell s, Cell t) {
  PlanProblem pr;
  pr.query.start = s;
  pr.query.goal = t;
  pr.algorithm = a;
  return solve(map, pr);
}

TEST(JumpPointSearch, SameLengthsAsAStarOnRandomMaps) {
  int exact = 0;
  std::uint64_t jps_expansions = 0, astar_expansions = 0;
  for (std::uint64_t seed = 1; seed <= 60; ++seed) {
    const GridMap map(random_map(48, 40, 0.1 + 0.005 * seed, seed));
    Planner planner(map);
    for (int k = 0; k < 5; ++k) {
      const Cell s{int(seed * 7 + k * 3) % 48, int(seed * 3 + k) % 40};
      const Cell t{int(seed * 11 + k * 17) % 48, int(seed * 5 + k * 13) % 40};
      PlanProblem pr;
      pr.query.start = s;
      pr.query.goal = t;
      pr.algorithm = Algorithm::AStar;
      const auto a = planner.solve(pr);
      pr.algorithm = Algorithm::Jps;
      const auto j = planner.solve(pr);
      ASSERT_EQ(a.status, j.status) << seed << " " << k;
      EXPECT_NEAR(a.stats.length_cells, j.stats.length_cells, 1e-9) << seed << " " << k;
      if (a.status != PlanStatus::Exact) continue;
      ++exact;
      jps_expansions += j.stats.expansions;
      astar_expansions += a.stats.expansions;
      // The interpolated JPS path is a valid cell-by-cell path.
      for (std::size_t i = 1; i < j.path.size(); ++i) {
        const int dx = j.path[i].x - j.path[i - 1].x, dy = j.path[i].y - j.path[i - 1].y;
        ASSERT_TRUE(std::abs(dx) <= 1 && std::abs(dy) <= 1 && (dx || dy));
        ASSERT_TRUE(map.passable(j.path[i]));
        if (dx && dy) {
          ASSERT_TRUE(map.passable({j.path[i - 1].x + dx, j.path[i - 1].y}));
          ASSERT_TRUE(map.passable({j.path[i - 1].x, j.path[i - 1].y + dy}));
        }
      }
    }
  }
  EXPECT_GT(exact, 150);  // most problems are solvable at these densities
  EXPECT_LT(jps_expansions, astar_expansions);
}

TEST(JumpPointSearch, DiagonalThenStraightRouteEndsAfterTheStartExpansion) {
  // On an open 12 x 10 grid the route (1, 1) -> (8, 4) is 3 diagonal moves to (4, 4) and 4
  // straight ones. The diagonal jump from the start stops at (4, 4), where the straight jump
  // reaches the goal; the goal is generated there and then, so the start is the only node
  // expanded (the goal is taken off the open list before (4, 4)). In both jump modes, at the
  // optimal length, through every cell of the route.
  const GridMap map(Grid<std::uint8_t>(12, 10, 0));
  for (JumpMode mode : {JumpMode::Online, JumpMode::Precomputed, JumpMode::DiagonalTable}) {
    JumpPointSearch jps(map, mode);
    PlanQuery q;
    q.start = {1, 1};
    q.goal = {8, 4};
    const PlanResult r = jps.solve(q);
    ASSERT_EQ(r.status, PlanStatus::Exact);
    EXPECT_EQ(r.stats.expansions, 1u);
    EXPECT_DOUBLE_EQ(r.stats.length_cells, 4 + 3 * std::numbers::sqrt2);
    const std::vector<Cell> want{{1, 1}, {2, 2}, {3, 3}, {4, 4}, {5, 4}, {6, 4}, {7, 4}, {8, 4}};
    EXPECT_EQ(r.path, want);
    // An obstacle on the straight part: (6, 4) blocked, so the goal is not reached from (4, 4)
    // and the search goes on; the length is A*'s.
    Grid<std::uint8_t> g(12, 10, 0);
    g(6, 4) = 1;
    const GridMap blocked(g);
    JumpPointSearch around(blocked, mode);
    const PlanResult b = around.solve(q);
    ASSERT_EQ(b.status, PlanStatus::Exact);
    EXPECT_GT(b.stats.expansions, 1u);
    EXPECT_NEAR(b.stats.length_cells,
                plan(blocked, Algorithm::AStar, q.start, q.goal).stats.length_cells, 1e-9);
  }
}

// A serpentine: walls at x = 3, 7, 11, ... each with one gap, alternately at the top and the
// bottom row, so the route from (0, 0) to the far corner zigzags through every gap.
Grid<std::uint8_t> serpentine(int w, int h) {
  Grid<std::uint8_t> g(w, h, 0);
  for (int x = 3, k = 0; x < w; x += 4, ++k)
    for (int y = 0; y < h; ++y)
      if (y != (k % 2 == 0 ? h - 1 : 0)) g(x, y) = 1;
  return g;
}

TEST(JumpPointSearch, IterationBudgetGivesTimeoutInBothModes) {
  const GridMap map(serpentine(42, 30));
  for (JumpMode mode : {JumpMode::Online, JumpMode::Precomputed, JumpMode::DiagonalTable}) {
    JumpPointSearch jps(map, mode);
    PlanQuery q;
    q.start = {0, 0};
    q.goal = {41, 29};
    const PlanResult cut = jps.solve(q, Termination::iterations(5));
    EXPECT_EQ(cut.status, PlanStatus::Timeout);
    EXPECT_EQ(cut.stats.expansions, 5u);
    EXPECT_TRUE(cut.path.empty());
    // The same search object then solves the query in full: 10 walls crossed, each gap a
    // detour, the length A* finds.
    const PlanResult full = jps.solve(q);
    ASSERT_EQ(full.status, PlanStatus::Exact);
    const PlanResult a = plan(map, Algorithm::AStar, q.start, q.goal);
    EXPECT_NEAR(full.stats.length_cells, a.stats.length_cells, 1e-9);
    EXPECT_EQ(full.path.front(), q.start);
    EXPECT_EQ(full.path.back(), q.goal);
    EXPECT_EQ(full.path.size(), a.path.size());  // both list every cell of a shortest path
  }
}

TEST(JumpPointSearch, ReusedSearchMatchesFreshOnesWithManyNodes) {
  // A reused search keeps its node pool and cell slots from earlier queries; it must answer
  // exactly as a fresh one, including queries with hundreds of jump points (the pool grows
  // past its first 64 nodes) and unreachable goals (the A* fallback).
  int many = 0, approximate = 0;
  for (JumpMode mode : {JumpMode::Online, JumpMode::Precomputed, JumpMode::DiagonalTable})
    for (std::uint64_t seed = 1; seed <= 4; ++seed) {
      const GridMap map(random_map(96, 80, 0.3, seed));
      JumpPointSearch reused(map, mode);
      for (int k = 0; k < 12; ++k) {
        PlanQuery q;
        q.start = {int(seed * 13 + k * 29) % 96, int(seed * 7 + k * 11) % 80};
        q.goal = {int(seed * 31 + k * 17) % 96, int(seed * 3 + k * 23) % 80};
        if (!map.passable(q.start)) continue;
        const PlanResult a = reused.solve(q);
        const PlanResult b = JumpPointSearch(map, mode).solve(q);
        ASSERT_EQ(a.status, b.status) << seed << " " << k;
        EXPECT_EQ(a.path, b.path) << seed << " " << k;
        EXPECT_EQ(a.stats.expansions, b.stats.expansions) << seed << " " << k;
        const PlanResult s = plan(map, Algorithm::AStar, q.start, q.goal);
        EXPECT_EQ(a.status, s.status) << seed << " " << k;
        EXPECT_NEAR(a.stats.length_cells, s.stats.length_cells, 1e-9) << seed << " " << k;
        if (a.status == PlanStatus::Exact && a.stats.expansions > 64) ++many;
        if (a.status == PlanStatus::Approximate) ++approximate;
      }
    }
  EXPECT_GT(many, 4);
  EXPECT_GT(approximate, 0);
}

TEST(ThetaStar, OpenGridGivesTheStraightLine) {
  const GridMap map(Grid<std::uint8_t>(30, 30, 0));
  const auto r = plan(map, Algorithm::ThetaStar, {0, 0}, {29, 11});
  EXPECT_EQ(r.status, PlanStatus::Exact);
  EXPECT_EQ(r.path, (std::vector<Cell>{{0, 0}, {29, 11}}));
  EXPECT_DOUBLE_EQ(r.stats.length_cells, std::hypot(29.0, 11.0));
}

TEST(ThetaStar, AroundAWallTurnsAtItsEnd) {
  // A wall x = 5, y = 0..8 on an 11 x 11 grid, from (0,0) to (10,0). In cell-centre
  // coordinates the wall covers [4.5, 5.5] x [-0.5, 8.5]; the shortest Euclidean route goes over
  // its corners (4.5, 8.5) and (5.5, 8.5): 2 hypot(4.5, 8.5) + 1. Theta*'s vertices are cell
  // centres, so it can only be longer than that, and shorter than A*'s grid path.
  Grid<std::uint8_t> g(11, 11, 0);
  for (int y = 0; y <= 8; ++y) g(5, y) = 1;
  const GridMap map(g);
  const auto r = plan(map, Algorithm::ThetaStar, {0, 0}, {10, 0});
  ASSERT_EQ(r.status, PlanStatus::Exact);
  for (std::size_t i = 1; i < r.path.size(); ++i)
    EXPECT_TRUE(line_of_sight(map, r.path[i - 1], r.path[i]));
  const auto a = plan(map, Algorithm::AStar, {0, 0}, {10, 0});
  EXPECT_LT(r.stats.length_cells, a.stats.length_cells);
  EXPECT_GT(r.stats.length_cells, 2 * std::hypot(4.5, 8.5) + 1);
  // The best route through cell centres: (0,0) -> (4,9) -> (6,9) -> (10,0) (a line to (5,9)
  // would cross the wall cell (5,8) at x = 4.5, y = 8.1).
  EXPECT_NEAR(r.stats.length_cells, 2 * std::hypot(4.0, 9.0) + 2, 1e-9);
}

TEST(ThetaStar, NeverLongerThanAStarOnRandomMaps) {
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    const GridMap map(random_map(40, 40, 0.2, seed));
    const auto a = plan(map, Algorithm::AStar, {1, 1}, {38, 37});
    const auto t = plan(map, Algorithm::ThetaStar, {1, 1}, {38, 37});
    ASSERT_EQ(a.status == PlanStatus::Exact, t.status == PlanStatus::Exact);
    if (a.status != PlanStatus::Exact) continue;
    EXPECT_LE(t.stats.length_cells, a.stats.length_cells + 1e-9) << seed;
    for (std::size_t i = 1; i < t.path.size(); ++i)
      EXPECT_TRUE(line_of_sight(map, t.path[i - 1], t.path[i]));
  }
}

TEST(LineOfSight, CornerSqueezeIsBlockedAndGrazingIsNot) {
  Grid<std::uint8_t> g(4, 4, 0);
  g(1, 0) = g(0, 1) = 1;
  const GridMap map(g);
  EXPECT_FALSE(line_of_sight(map, {0, 0}, {1, 1}));  // between two diagonal obstacles
  EXPECT_FALSE(line_of_sight(map, {0, 0}, {3, 3}));
  EXPECT_TRUE(line_of_sight(map, {1, 1}, {3, 3}));
  // A line of slope 1/2 from (0,2) to (2,3) crosses cells (0,2), (1,2), (1,3), (2,3): blocking
  // (1,3) blocks it, blocking (0,3) does not.
  Grid<std::uint8_t> h(4, 4, 0);
  h(0, 3) = 1;
  EXPECT_TRUE(line_of_sight(GridMap(h), {0, 2}, {2, 3}));
  h(1, 3) = 1;
  EXPECT_FALSE(line_of_sight(GridMap(h), {0, 2}, {2, 3}));
  int n = 0;
  traverse_segment({0, 2}, {2, 3}, [&](int, int) { return ++n, true; });
  EXPECT_EQ(n, 4);
}

}  // namespace
}  // namespace swarmmap::planning

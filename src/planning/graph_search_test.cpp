// Dijkstra and A* on hand-made grids with lengths known from geometry, the thesis semantics
// (4-connected, start shift, closest-reachable path), the contract's statuses and termination.
#include "planning/graph_search.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <numbers>

#include "planning/cost_field.hpp"
#include "planning/planner.hpp"
#include "planning/random_map.hpp"

namespace swarmmap::planning {
namespace {

constexpr double kSqrt2 = std::numbers::sqrt2;

Grid<std::uint8_t> from_rows(const std::vector<std::string>& rows) {
  // rows[0] is y = 0 here (tests read top to bottom as y increasing).
  Grid<std::uint8_t> g(static_cast<int>(rows[0].size()), static_cast<int>(rows.size()), 0);
  for (int y = 0; y < g.height(); ++y)
    for (int x = 0; x < g.width(); ++x) g(x, y) = rows[y][x] == '#' ? 1 : 0;
  return g;
}

PlanResult plan(const GridMap& map, Algorithm a, Cell s, Cell t,
                Connectivity c = Connectivity::Eight, bool cut = false, bool shift = false) {
  PlanProblem pr;
  pr.query = {s, t, c, cut, shift};
  pr.algorithm = a;
  return solve(map, pr);
}

// Every step of a grid path moves to a free 4/8-neighbour, no diagonal past a blocked side cell.
void expect_valid_grid_path(const GridMap& map, const std::vector<Cell>& path, bool eight) {
  ASSERT_FALSE(path.empty());
  for (std::size_t i = 0; i < path.size(); ++i) {
    EXPECT_TRUE(map.passable(path[i])) << i;
    if (i == 0) continue;
    const int dx = path[i].x - path[i - 1].x, dy = path[i].y - path[i - 1].y;
    ASSERT_LE(std::abs(dx), 1);
    ASSERT_LE(std::abs(dy), 1);
    ASSERT_NE(std::abs(dx) + std::abs(dy), 0);
    if (dx != 0 && dy != 0) {
      EXPECT_TRUE(eight);
      EXPECT_TRUE(map.passable({path[i - 1].x + dx, path[i - 1].y}));
      EXPECT_TRUE(map.passable({path[i - 1].x, path[i - 1].y + dy}));
    }
  }
}

TEST(GraphSearch, OpenGridLengthsAreOctileAndManhattan) {
  const GridMap map(Grid<std::uint8_t>(10, 10, 0), 0.1);
  for (Algorithm a : {Algorithm::Dijkstra, Algorithm::AStar}) {
    const auto r8 = plan(map, a, {0, 0}, {9, 5});
    EXPECT_EQ(r8.status, PlanStatus::Exact);
    EXPECT_DOUBLE_EQ(r8.stats.length_cells, 4 + 5 * kSqrt2);
    EXPECT_DOUBLE_EQ(r8.stats.length_m, 0.1 * (4 + 5 * kSqrt2));
    EXPECT_EQ(r8.path.size(), 10u);
    const auto r4 = plan(map, a, {0, 0}, {9, 5}, Connectivity::Four);
    EXPECT_DOUBLE_EQ(r4.stats.length_cells, 14.0);
    EXPECT_EQ(r4.path.size(), 15u);
    expect_valid_grid_path(map, r4.path, false);
  }
}

TEST(GraphSearch, CornerCuttingOffGoesAroundAndOnSqueezesThrough) {
  // Two diagonal obstacles: without corner cutting (0,0)->(1,1) must go around them.
  const GridMap map(from_rows({".#.", "#..", "..."}));
  const auto off = plan(map, Algorithm::AStar, {0, 0}, {1, 1});
  EXPECT_EQ(off.status, PlanStatus::Approximate);  // (0,0) is sealed in without cutting corners
  const auto on = plan(map, Algorithm::AStar, {0, 0}, {1, 1}, Connectivity::Eight, true);
  EXPECT_EQ(on.status, PlanStatus::Exact);
  EXPECT_DOUBLE_EQ(on.stats.length_cells, kSqrt2);
  const GridMap map2(from_rows({"...", ".#.", "..."}));
  // Around a single block: no diagonal may touch it, so (0,0)->(2,2) is 4 axis moves; with
  // corner cutting 2 axis moves and one diagonal past its corner.
  const auto r = plan(map2, Algorithm::AStar, {0, 0}, {2, 2});
  EXPECT_DOUBLE_EQ(r.stats.length_cells, 4.0);
  const auto c = plan(map2, Algorithm::AStar, {0, 0}, {2, 2}, Connectivity::Eight, true);
  EXPECT_DOUBLE_EQ(c.stats.length_cells, 2 + kSqrt2);
}

TEST(GraphSearch, DijkstraAndAStarAgreeOnRandomMaps) {
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    const GridMap map(random_map(30, 25, 0.25, seed));
    for (auto conn : {Connectivity::Four, Connectivity::Eight}) {
      const auto d = plan(map, Algorithm::Dijkstra, {0, 0}, {29, 24}, conn, false, true);
      const auto a = plan(map, Algorithm::AStar, {0, 0}, {29, 24}, conn, false, true);
      ASSERT_EQ(d.status, a.status) << seed;
      EXPECT_NEAR(d.stats.length_cells, a.stats.length_cells, 1e-9) << seed;
      if (d.status == PlanStatus::Exact) {
        EXPECT_LE(a.stats.expansions, d.stats.expansions);
        expect_valid_grid_path(map, a.path, conn == Connectivity::Eight);
      }
    }
  }
}

// The unweighted A* leaves out relaxations its parent has made pointless (graph_search.cpp),
// which depends on which moves are legal from the parent: with and without corner cutting,
// every exact length must equal the cost field's optimum and a path without corner cutting
// must never pass a blocked corner, from many starts on cluttered maps (a wrongly pruned move
// shows as a longer path or an unreached goal).
TEST(GraphSearch, AStarLengthsEqualTheCostFieldWithAndWithoutCornerCutting) {
  int exact = 0;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    const GridMap map(random_map(40, 30, 0.3, seed));
    CostField field(map);
    Planner planner(map);
    for (bool cut : {false, true}) {
      for (int i = 0; i < 12; ++i) {
        const Cell s{(i * 7 + static_cast<int>(seed)) % 40, (i * 11) % 30};
        if (!map.passable(s)) continue;
        field.compute(s, {Connectivity::Eight, cut});
        for (int j = 0; j < 15; ++j) {
          const Cell t{(j * 13 + i) % 40, (j * 17 + 3 * i) % 30};
          if (!map.passable(t) || t == s) continue;
          PlanProblem pr;
          pr.query = {s, t, Connectivity::Eight, cut, false};
          pr.algorithm = Algorithm::AStar;
          const PlanResult r = planner.solve(pr);
          const double opt = field.cost(t);
          if (opt < 0) {
            EXPECT_EQ(r.status, PlanStatus::Approximate) << seed << " " << i << " " << j;
            continue;
          }
          ASSERT_EQ(r.status, PlanStatus::Exact) << seed << " " << i << " " << j;
          EXPECT_NEAR(r.stats.length_cells, opt, 1e-9) << seed << " " << i << " " << j;
          EXPECT_NEAR(polyline_length(r.path), opt, 1e-9);
          if (!cut) expect_valid_grid_path(map, r.path, true);
          ++exact;
        }
      }
    }
  }
  EXPECT_GT(exact, 1000);
}

TEST(GraphSearch, ThesisSemanticsStartShiftAndClosestReachableRoute) {
  // Start (0,0) and (1,1) blocked: the thesis moves the start to (2,2).
  Grid<std::uint8_t> g(8, 8, 0);
  g(0, 0) = g(1, 1) = 1;
  // Goal (7,7) walled in by a blocked ring around it.
  g(6, 6) = g(6, 7) = g(7, 6) = 1;
  const GridMap map(g);
  const auto r = plan(map, Algorithm::Dijkstra, {0, 0}, {7, 7}, Connectivity::Four, false, true);
  EXPECT_EQ(r.start_used, (Cell{2, 2}));
  EXPECT_EQ(r.status, PlanStatus::Approximate);
  // Closest reachable cells to (7,7): (5,7) and (7,5), both at distance 2 and 8 moves away.
  ASSERT_FALSE(r.path.empty());
  EXPECT_EQ(r.path.front(), (Cell{2, 2}));
  const Cell end = r.path.back();
  EXPECT_DOUBLE_EQ(std::hypot(end.x - 7.0, end.y - 7.0), 2.0);
  EXPECT_DOUBLE_EQ(r.stats.length_cells, 8.0);
  expect_valid_grid_path(map, r.path, false);
  // Without the shift the blocked start is invalid.
  EXPECT_EQ(plan(map, Algorithm::Dijkstra, {0, 0}, {7, 7}).status, PlanStatus::InvalidStart);
}

TEST(GraphSearch, BlockedGoalGivesPathToItsNeighbour) {
  Grid<std::uint8_t> g(5, 1, 0);
  g(4, 0) = 1;
  const GridMap map(g);
  const auto r = plan(map, Algorithm::AStar, {0, 0}, {4, 0});
  EXPECT_EQ(r.status, PlanStatus::Approximate);
  EXPECT_EQ(r.path.back(), (Cell{3, 0}));
  EXPECT_DOUBLE_EQ(r.stats.length_cells, 3.0);
}

TEST(GraphSearch, InvalidStartGoalAndTrivialQuery) {
  const GridMap map(Grid<std::uint8_t>(4, 4, 0));
  EXPECT_EQ(plan(map, Algorithm::AStar, {-1, 0}, {3, 3}).status, PlanStatus::InvalidStart);
  EXPECT_EQ(plan(map, Algorithm::AStar, {0, 0}, {4, 3}).status, PlanStatus::InvalidGoal);
  const auto r = plan(map, Algorithm::AStar, {2, 2}, {2, 2});
  EXPECT_EQ(r.status, PlanStatus::Exact);
  EXPECT_EQ(r.path, (std::vector<Cell>{{2, 2}}));
  EXPECT_EQ(r.stats.length_cells, 0.0);
  // The shift walks off the grid: invalid start.
  Grid<std::uint8_t> g(3, 3, 1);
  EXPECT_EQ(
      plan(GridMap(g), Algorithm::AStar, {0, 0}, {2, 2}, Connectivity::Eight, false, true).status,
      PlanStatus::InvalidStart);
}

TEST(GraphSearch, IterationBudgetAndCancelFlagGiveTimeout) {
  const GridMap map(Grid<std::uint8_t>(200, 200, 0));
  PlanProblem pr;
  pr.query = {{0, 0}, {199, 199}};
  pr.algorithm = Algorithm::Dijkstra;
  const auto r = solve(map, pr, Termination::iterations(100));
  EXPECT_EQ(r.status, PlanStatus::Timeout);
  EXPECT_EQ(r.stats.expansions, 100u);
  EXPECT_TRUE(r.path.empty());
  std::atomic<bool> cancel{true};
  EXPECT_EQ(solve(map, pr, Termination::cancelled_by(&cancel)).status, PlanStatus::Timeout);
  cancel = false;
  const auto ok =
      solve(map, pr, Termination::cancelled_by(&cancel) || Termination::iterations(1u << 30));
  EXPECT_EQ(ok.status, PlanStatus::Exact);
  EXPECT_NEAR(ok.stats.length_cells, 199 * kSqrt2, 1e-9);
  // The composition keeps the smaller budget.
  EXPECT_EQ(
      solve(map, pr, Termination::iterations(1000) || Termination::iterations(10)).stats.expansions,
      10u);
}

TEST(GraphSearch, ReusedPlannerGivesSameAnswersAsFreshOnes) {
  const GridMap map(random_map(40, 40, 0.2, 3));
  Planner planner(map);
  for (int i = 0; i < 30; ++i) {
    PlanProblem pr;
    pr.query = {{i % 40, (i * 7) % 40}, {(i * 13) % 40, 39 - i % 40}};
    pr.query.thesis_start_shift = true;
    pr.algorithm = i % 2 ? Algorithm::AStar : Algorithm::Jps;
    const auto a = planner.solve(pr);
    const auto b = solve(map, pr);
    EXPECT_EQ(a.status, b.status);
    EXPECT_EQ(a.path, b.path);
  }
}

}  // namespace
}  // namespace swarmmap::planning

namespace swarmmap::planning {
namespace {

TEST(Planner, UntimedQueriesGiveTheSameResultsWithoutTheirTime) {
  const GridMap map(random_map(40, 30, 0.2, 7));
  for (Algorithm a :
       {Algorithm::Dijkstra, Algorithm::AStar, Algorithm::Jps, Algorithm::ThetaStar}) {
    PlanProblem pr;
    pr.query.start = {0, 0};
    pr.query.goal = {39, 29};
    pr.query.thesis_start_shift = true;
    pr.algorithm = a;
    Planner planner(map);
    const PlanResult timed = planner.solve(pr);
    pr.query.timed = false;
    const PlanResult untimed = planner.solve(pr);
    EXPECT_EQ(untimed.stats.time_us, 0.0) << to_string(a);
    EXPECT_EQ(untimed.status, timed.status) << to_string(a);
    EXPECT_EQ(untimed.path, timed.path) << to_string(a);
    EXPECT_EQ(untimed.stats.expansions, timed.stats.expansions) << to_string(a);
    EXPECT_EQ(untimed.stats.length_cells, timed.stats.length_cells) << to_string(a);
  }
}

}  // namespace
}  // namespace swarmmap::planning

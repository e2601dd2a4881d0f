// Costmap inflation against hand-computed Nav2 costs, the distance transform against brute
// force, and planning on the costmap (blocked inscribed cells, detours away from cost).
#include "planning/costmap.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "planning/distance_transform.hpp"
#include "planning/path_smoothing.hpp"
#include "planning/planner.hpp"
#include "planning/random_map.hpp"

namespace swarmmap::planning {
namespace {

TEST(DistanceTransform, MatchesBruteForce) {
  const auto g = random_map(23, 17, 0.05, 9);
  const auto d2 = squared_distance_to_occupied(g);
  for (int y = 0; y < g.height(); ++y)
    for (int x = 0; x < g.width(); ++x) {
      double best = std::numeric_limits<double>::infinity();
      for (int v = 0; v < g.height(); ++v)
        for (int u = 0; u < g.width(); ++u)
          if (g(u, v)) best = std::min(best, double((u - x) * (u - x) + (v - y) * (v - y)));
      EXPECT_EQ(d2(x, y), best) << x << "," << y;
    }
  const auto empty = squared_distance_to_occupied(Grid<std::uint8_t>(4, 3, 0));
  EXPECT_TRUE(std::isinf(empty(2, 1)));
}

TEST(Costmap, NavTwoInflationValues) {
  Grid<std::uint8_t> g(21, 21, 0);
  g(10, 10) = 1;
  InflationParams p;
  p.cell_size_m = 0.1;
  p.inscribed_radius_m = 0.15;
  p.inflation_radius_m = 0.5;
  p.cost_scaling_factor = 5.0;
  const auto c = inflate(g, p);
  EXPECT_EQ(c(10, 10), kLethalCost);
  EXPECT_EQ(c(11, 10), kInscribedCost);  // 0.1 m
  EXPECT_EQ(c(11, 11), kInscribedCost);  // 0.1414 m
  // 0.2 m: 252 exp(-5 (0.2 - 0.15)) = 196.25 -> 196
  EXPECT_EQ(c(12, 10), 196);
  // (13, 11): sqrt(0.09 + 0.01) = 0.3162 m: 252 exp(-5 * 0.1662) = 109.78 -> 110
  EXPECT_EQ(c(13, 11), 110);
  EXPECT_EQ(c(15, 10), static_cast<int>(std::lround(252 * std::exp(-5 * 0.35))));  // 0.5 m
  EXPECT_EQ(c(16, 10), 0);  // 0.6 m, beyond the inflation radius
  const auto occ = inflated_occupancy(c);
  EXPECT_EQ(occ(11, 11), 1);
  EXPECT_EQ(occ(12, 10), 0);
}

TEST(Costmap, BadParametersAreErrors) {
  Grid<std::uint8_t> g(3, 3, 0);
  InflationParams p;
  p.inflation_radius_m = 0.01;
  p.inscribed_radius_m = 0.05;
  EXPECT_THROW(inflate(g, p), Error);
  p = {};
  p.cell_size_m = 0;
  EXPECT_THROW(inflate(g, p), Error);
}

TEST(Costmap, PlannerAvoidsInscribedCellsAndPrefersClearance) {
  // A corridor 7 cells tall with one obstacle row at y = 0; a robot of radius 0.15 m (1.5 cells)
  // must keep y >= 2; with costs it drifts to the middle of the free band.
  Grid<std::uint8_t> g(30, 9, 0);
  for (int x = 0; x < 30; ++x) g(x, 0) = g(x, 8) = 1;
  InflationParams p;
  p.cell_size_m = 0.1;
  p.inscribed_radius_m = 0.15;
  p.inflation_radius_m = 0.4;
  p.cost_scaling_factor = 10;
  const auto cost = inflate(g, p);
  const GridMap map(g, cost, 2.0, 0.1);
  EXPECT_FALSE(map.passable({5, 1}));
  EXPECT_TRUE(map.passable({5, 2}));
  PlanProblem pr;
  pr.query.start = {0, 2};
  pr.query.goal = {29, 2};
  pr.algorithm = Algorithm::AStar;
  const auto r = solve(map, pr);
  ASSERT_EQ(r.status, PlanStatus::Exact);
  int mid = 0;
  for (const auto& c : r.path) {
    EXPECT_GE(c.y, 2);
    EXPECT_LE(c.y, 6);
    if (c.y == 4) ++mid;
  }
  EXPECT_GT(mid, 15);  // most of the way along the centre line, where the cost is lowest
  // Shortcutting on the same map never enters an inscribed cell and never lengthens the path.
  const auto s = shortcut_path(map, r.path);
  EXPECT_LE(polyline_length(s), polyline_length(r.path) + 1e-12);
  EXPECT_EQ(s.front(), r.path.front());
  EXPECT_EQ(s.back(), r.path.back());
}

TEST(PathSmoothing, WaypointsInMetresForBothRowConventions) {
  const std::vector<Cell> path{{0, 0}, {3, 2}};
  GridFrame f{{1.0, -2.0}, 0.1, 10, false};
  auto w = to_waypoints(path, f);
  EXPECT_NEAR(w[1].x, 1.35, 1e-12);
  EXPECT_NEAR(w[1].y, -1.75, 1e-12);
  f.rows_top_down = true;  // row 2 of 10 counted from the top is row 7 from the bottom
  w = to_waypoints(path, f);
  EXPECT_NEAR(w[1].y, -2.0 + 7.5 * 0.1, 1e-12);
  EXPECT_EQ(world_to_cell(w[1], f), (Cell{3, 2}));
}

}  // namespace
}  // namespace swarmmap::planning

// CostField against GraphSearch's Dijkstra flood, cell by cell and bit for bit (random maps
// with and without a costmap, corners cut or not, 4- and 8-connected, a maze), against geometry
// on an open grid, and its bound, parents, reuse and bad starts.
#include "planning/cost_field.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <utility>

#include "core/rng.hpp"
#include "planning/costmap.hpp"
#include "planning/graph_search.hpp"
#include "planning/random_map.hpp"

namespace swarmmap::planning {
namespace {

constexpr double kSqrt2 = std::numbers::sqrt2;

// The flood the frontier explorer ran before: Dijkstra (h = 0) towards a blocked cell, so it
// exhausts the start's component and leaves every reachable cell closed with its cost.
void expect_same_as_graph_search(const GridMap& map, Cell start, Connectivity conn, bool cut,
                                 std::uint64_t* reached_out = nullptr) {
  ASSERT_TRUE(map.passable(start));
  ASSERT_FALSE(map.passable({0, 0}));
  GraphSearch gs(map);
  PlanQuery q;
  q.start = start;
  q.goal = {0, 0};
  q.connectivity = conn;
  q.corner_cutting = cut;
  q.timed = false;
  const PlanResult r = gs.solve(q, Heuristic::Zero);
  ASSERT_EQ(r.status, PlanStatus::Approximate);
  const SearchBuffers& b = gs.buffers();

  CostField field(map);
  CostFieldOptions o;
  o.connectivity = conn;
  o.corner_cutting = cut;
  ASSERT_TRUE(field.compute(start, o));
  EXPECT_TRUE(field.exhausted());
  std::uint64_t closed = 0, mismatched = 0;
  for (int y = 0; y < map.height(); ++y)
    for (int x = 0; x < map.width(); ++x) {
      const std::uint32_t i = map.index({x, y});
      ASSERT_EQ(field.reached(i), b.closed(i)) << x << "," << y;
      if (!b.closed(i)) continue;
      ++closed;
      // Bit-identical doubles, not merely close.
      if (field.cost(i) != b.state[i].g) ++mismatched;
    }
  EXPECT_EQ(mismatched, 0u);
  EXPECT_EQ(field.reached_count(), closed);
  EXPECT_EQ(r.stats.expansions, closed);
  if (reached_out) *reached_out = closed;
}

Grid<std::uint8_t> with_blocked_corner(Grid<std::uint8_t> g) {
  g(0, 0) = 1;
  return g;
}

Cell free_cell_near_centre(const GridMap& map) {
  for (int r = 0;; ++r)
    for (int y = map.height() / 2 - r; y <= map.height() / 2 + r; ++y)
      for (int x = map.width() / 2 - r; x <= map.width() / 2 + r; ++x)
        if (map.passable({x, y})) return {x, y};
}

// A perfect maze (randomised depth-first carving on a lattice of odd cells): one corridor
// between any two cells, so costs run to several times the map's size.
Grid<std::uint8_t> maze(int cells_x, int cells_y, std::uint64_t seed) {
  Grid<std::uint8_t> g(2 * cells_x + 1, 2 * cells_y + 1, 1);
  Rng rng(seed);
  std::vector<std::pair<int, int>> stack{{0, 0}};
  std::vector<char> seen(static_cast<std::size_t>(cells_x * cells_y), 0);
  seen[0] = 1;
  g(1, 1) = 0;
  const int dx[4] = {1, -1, 0, 0}, dy[4] = {0, 0, 1, -1};
  while (!stack.empty()) {
    const auto [cx, cy] = stack.back();
    int options[4], n = 0;
    for (int d = 0; d < 4; ++d) {
      const int nx = cx + dx[d], ny = cy + dy[d];
      if (nx >= 0 && ny >= 0 && nx < cells_x && ny < cells_y && !seen[ny * cells_x + nx])
        options[n++] = d;
    }
    if (n == 0) {
      stack.pop_back();
      continue;
    }
    const int d = options[std::min(n - 1, static_cast<int>(rng.uniform() * n))];
    const int nx = cx + dx[d], ny = cy + dy[d];
    seen[ny * cells_x + nx] = 1;
    g(2 * cx + 1 + dx[d], 2 * cy + 1 + dy[d]) = 0;
    g(2 * nx + 1, 2 * ny + 1) = 0;
    stack.push_back({nx, ny});
  }
  return g;
}

TEST(CostField, MatchesGraphSearchOnRandomMapsWithoutCosts) {
  for (const double density : {0.0, 0.1, 0.2, 0.3})
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      const GridMap map(with_blocked_corner(random_map(61, 47, density, seed)));
      const Cell s = free_cell_near_centre(map);
      SCOPED_TRACE(testing::Message() << "density " << density << " seed " << seed);
      std::uint64_t reached = 0;
      expect_same_as_graph_search(map, s, Connectivity::Eight, false, &reached);
      EXPECT_GT(reached, density < 0.25 ? 1000u : 10u);
      expect_same_as_graph_search(map, s, Connectivity::Eight, true);
    }
}

TEST(CostField, MatchesGraphSearchOnRandomMapsWithACostmap) {
  for (const double density : {0.02, 0.05, 0.1})
    for (const double weight : {0.0, 1.0, 4.0, 40.0})
      for (std::uint64_t seed = 4; seed <= 5; ++seed) {
        const Grid<std::uint8_t> occ = with_blocked_corner(random_map(64, 50, density, seed));
        InflationParams p;
        p.cell_size_m = 0.025;
        p.inscribed_radius_m = 0.02;
        p.inflation_radius_m = 0.15;
        p.cost_scaling_factor = 10.0;
        const Grid<std::uint8_t> cost = inflate(occ, p);
        const GridMap map(occ, cost, weight, 0.025);
        ASSERT_TRUE(map.weighted());
        const Cell s = free_cell_near_centre(map);
        SCOPED_TRACE(testing::Message()
                     << "density " << density << " weight " << weight << " seed " << seed);
        expect_same_as_graph_search(map, s, Connectivity::Eight, false);
        expect_same_as_graph_search(map, s, Connectivity::Eight, true);
        expect_same_as_graph_search(map, s, Connectivity::Four, false);
      }
}

TEST(CostField, MatchesGraphSearchOnAMaze) {
  const Grid<std::uint8_t> occ = maze(40, 30, 7);  // 81 x 61 cells, (0, 0) is wall
  const GridMap map(occ);
  std::uint64_t reached = 0;
  expect_same_as_graph_search(map, {1, 1}, Connectivity::Eight, false, &reached);
  EXPECT_EQ(reached, 40u * 30u + (40u * 30u - 1u));  // lattice cells + one opening per tree edge
  // A perfect maze has no cycles, so 4- and 8-connected costs agree without corner cutting.
  CostField f(map);
  ASSERT_TRUE(f.compute({1, 1}));
  EXPECT_EQ(f.cost(Cell{79, 59}), std::round(f.cost(Cell{79, 59})));
  EXPECT_GT(f.cost(Cell{79, 59}), 80 + 60 - 4);
  InflationParams p;
  p.inscribed_radius_m = 0.01;
  p.inflation_radius_m = 0.3;
  const GridMap weighted(occ, inflate(occ, p), 2.0, 0.1);
  expect_same_as_graph_search(weighted, {1, 1}, Connectivity::Eight, false);
}

TEST(CostField, OpenGridCostsAreOctileDistances) {
  const GridMap map(Grid<std::uint8_t>(30, 20, 0));
  CostField f(map);
  ASSERT_TRUE(f.compute({4, 7}));
  EXPECT_EQ(f.reached_count(), 600u);
  for (int y = 0; y < 20; ++y)
    for (int x = 0; x < 30; ++x) {
      const int dx = std::abs(x - 4), dy = std::abs(y - 7);
      const int mn = std::min(dx, dy), mx = std::max(dx, dy);
      EXPECT_NEAR(f.cost(Cell{x, y}), (mx - mn) + kSqrt2 * mn, 1e-12) << x << "," << y;
    }
  CostFieldOptions four;
  four.connectivity = Connectivity::Four;
  ASSERT_TRUE(f.compute({4, 7}, four));
  EXPECT_EQ(f.cost(Cell{29, 0}), 25.0 + 7.0);
}

TEST(CostField, BoundStopsEarlyWithExactCostsInside) {
  const Grid<std::uint8_t> occ = with_blocked_corner(random_map(80, 80, 0.05, 11));
  InflationParams p;
  const GridMap map(occ, inflate(occ, p), 3.0, 0.1);
  const Cell s = free_cell_near_centre(map);
  CostField full(map), bounded(map);
  ASSERT_TRUE(full.compute(s));
  CostFieldOptions o;
  o.bound = 12.5;
  ASSERT_TRUE(bounded.compute(s, o));
  EXPECT_FALSE(bounded.exhausted());
  EXPECT_LT(bounded.reached_count(), full.reached_count() / 4);
  std::uint64_t inside = 0;
  for (int y = 0; y < 80; ++y)
    for (int x = 0; x < 80; ++x) {
      const double c = full.cost(Cell{x, y});
      if (c < 0) {
        EXPECT_LT(bounded.cost(Cell{x, y}), 0);
        continue;
      }
      if (c <= o.bound) {
        ++inside;
        EXPECT_EQ(bounded.cost(Cell{x, y}), c) << x << "," << y;
      } else if (bounded.cost(Cell{x, y}) >= 0) {
        EXPECT_EQ(bounded.cost(Cell{x, y}), c);  // past the bound, reached ones are exact too
        EXPECT_LT(c, std::floor(o.bound) + 1);   // and lie in the bound's bucket
      }
    }
  EXPECT_GT(inside, 100u);
}

TEST(CostField, ParentsGiveOptimalPaths) {
  const Grid<std::uint8_t> occ = random_map(50, 40, 0.2, 3);
  InflationParams p;
  const GridMap map(occ, inflate(occ, p), 2.0, 0.1);
  const Cell s = free_cell_near_centre(map);
  CostField f(map);
  ASSERT_TRUE(f.compute(s));
  const auto& F = map.cost_factors();
  int checked = 0;
  for (int y = 0; y < map.height(); ++y)
    for (int x = 0; x < map.width(); ++x) {
      const std::uint32_t i = map.index({x, y});
      if (!f.reached(i)) continue;
      const std::vector<Cell> path = f.path_to(i);
      ASSERT_FALSE(path.empty());
      EXPECT_EQ(path.front(), s);
      EXPECT_EQ(path.back(), (Cell{x, y}));
      double sum = 0;
      for (std::size_t k = 1; k < path.size(); ++k) {
        const int dx = path[k].x - path[k - 1].x, dy = path[k].y - path[k - 1].y;
        ASSERT_LE(std::abs(dx) + std::abs(dy), 2);
        ASSERT_TRUE(map.passable(path[k]));
        if (dx != 0 && dy != 0) {  // no corner cutting
          ASSERT_TRUE(map.passable({path[k - 1].x + dx, path[k - 1].y}));
          ASSERT_TRUE(map.passable({path[k - 1].x, path[k - 1].y + dy}));
        }
        sum += (dx != 0 && dy != 0 ? kSqrt2 : 1.0) * F[map.index(path[k])];
      }
      EXPECT_NEAR(sum, f.cost(i), 1e-9);
      ++checked;
    }
  EXPECT_GT(checked, 500);
}

TEST(CostField, ReuseGivesFreshResultsAndBadStartsReachNothing) {
  const GridMap map(with_blocked_corner(random_map(40, 40, 0.2, 9)));
  CostField warm(map);
  ASSERT_TRUE(warm.compute(free_cell_near_centre(map)));
  const Cell other{38, 38};
  Cell s2 = other;
  while (!map.passable(s2)) --s2.x;
  ASSERT_TRUE(warm.compute(s2));
  CostField fresh(map);
  ASSERT_TRUE(fresh.compute(s2));
  EXPECT_EQ(warm.reached_count(), fresh.reached_count());
  for (int y = 0; y < 40; ++y)
    for (int x = 0; x < 40; ++x) EXPECT_EQ(warm.cost(Cell{x, y}), fresh.cost(Cell{x, y}));
  EXPECT_FALSE(warm.compute({0, 0}));   // blocked
  EXPECT_FALSE(warm.compute({-1, 3}));  // outside
  EXPECT_EQ(warm.reached_count(), 0u);
  EXPECT_LT(warm.cost(Cell{s2.x, s2.y}), 0);
}

}  // namespace
}  // namespace swarmmap::planning

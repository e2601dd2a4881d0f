#include "planning/benchmark_maps.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "planning/cost_field.hpp"
#include "planning/jump_point_search.hpp"
#include "planning/planner.hpp"

namespace swarmmap::planning {
namespace {

std::size_t blocked_cells(const Grid<std::uint8_t>& g) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < g.size(); ++i) n += g[i] != 0;
  return n;
}

TEST(RoomMap, WallsOnThePitchDoorsConnectEveryRoom) {
  const RoomMapParams p;  // 512 x 512, 8 x 8 rooms of 64
  const auto g = room_map(p, 7);
  EXPECT_EQ(g, room_map(p, 7));
  EXPECT_NE(g, room_map(p, 8));
  int openings = 0;  // free cells on wall lines (doors), interior cells all free
  for (int y = 0; y < p.height; ++y)
    for (int x = 0; x < p.width; ++x) {
      const bool wall = x % 64 == 0 || y % 64 == 0 || x == 511 || y == 511;
      if (!wall) {
        ASSERT_EQ(g(x, y), 0) << x << "," << y;
        continue;
      }
      const bool outer = x == 0 || y == 0 || x == 511 || y == 511;
      const bool crossing = x % 64 == 0 && y % 64 == 0;
      if (outer || crossing) {
        ASSERT_EQ(g(x, y), 1) << x << "," << y;
      }
      openings += g(x, y) == 0;
    }
  // 112 walls between neighbouring rooms; the 63 of a spanning tree all have a door of 1 to 8
  // cells, the 49 others with probability 0.5.
  EXPECT_GE(openings, 63);
  EXPECT_LE(openings, 112 * 8);
  // Every free cell is reachable from one corner of the first room.
  const GridMap map(g);
  CostField field(map);
  ASSERT_TRUE(field.compute({1, 1}));
  EXPECT_EQ(field.reached_count(), g.size() - blocked_cells(g));
  EXPECT_THROW(room_map({512, 512, 3, 1, 0.5}, 1), Error);
  EXPECT_THROW(room_map({512, 512, 64, 62, 0.5}, 1), Error);
  EXPECT_THROW(room_map({512, 512, 64, 8, 1.5}, 1), Error);
}

TEST(RoomMap, SizesThatAreNoMultipleOfThePitch) {
  const auto g = room_map({100, 70, 32, 4, 1.0}, 3);  // rooms of 31, 31, 34 x 31, 37 cells
  const GridMap map(g);
  CostField field(map);
  ASSERT_TRUE(field.compute({1, 1}));
  EXPECT_EQ(field.reached_count(), g.size() - blocked_cells(g));
  EXPECT_EQ(g(99, 5), 1);
  EXPECT_EQ(g(5, 69), 1);
}

TEST(OpenMap, CoverageAsRequested) {
  const OpenMapParams p;  // 6 % of 512 x 512
  const auto g = open_map(p, 5);
  EXPECT_EQ(g, open_map(p, 5));
  EXPECT_NE(g, open_map(p, 6));
  const double cells = 512.0 * 512.0, blocked = static_cast<double>(blocked_cells(g));
  // The pillars stop at the first cell at or above the target.
  EXPECT_GE(blocked, p.coverage * cells);
  EXPECT_LT(blocked, p.coverage * cells + 1);
  EXPECT_THROW(open_map({512, 512, 0.7, 3, 24, 0.1}, 1), Error);
  EXPECT_THROW(open_map({512, 512, 0.1, 5, 4, 0.1}, 1), Error);
}

// The generated queries carry optimal lengths (cost field); A* and both JPS modes must find
// exactly these, on both map classes.
TEST(BenchQueries, AStarAndJpsFindTheOptimalLengths) {
  for (const auto& g : {room_map({}, 11), open_map({}, 11), room_map({256, 256, 32, 6, 0.3}, 4)}) {
    const auto qs = bench_queries(g, 6, 8, 2);
    ASSERT_EQ(qs.size(), 48u);
    EXPECT_EQ(qs.front().start, bench_queries(g, 6, 8, 2).front().start);
    const GridMap map(g);
    Planner planner(map);
    JumpPointSearch table(map, JumpMode::Precomputed), online(map, JumpMode::Online);
    for (const auto& q : qs) {
      ASSERT_FALSE(g(q.start.x, q.start.y));
      ASSERT_FALSE(g(q.goal.x, q.goal.y));
      ASSERT_FALSE(q.start == q.goal);
      ASSERT_GT(q.optimal_length, 0);
      PlanProblem pr;
      pr.query = {q.start, q.goal};
      for (Algorithm a : {Algorithm::AStar, Algorithm::Jps}) {
        pr.algorithm = a;
        const PlanResult r = planner.solve(pr);
        ASSERT_EQ(r.status, PlanStatus::Exact);
        EXPECT_NEAR(r.stats.length_cells, q.optimal_length, 1e-9) << to_string(a);
        EXPECT_NEAR(polyline_length(r.path), q.optimal_length, 1e-9);
      }
      const PlanResult rt = table.solve(pr.query), ro = online.solve(pr.query);
      EXPECT_NEAR(rt.stats.length_cells, q.optimal_length, 1e-9);
      EXPECT_EQ(rt.path, ro.path);
      EXPECT_EQ(rt.stats.expansions, ro.stats.expansions);
    }
  }
}

}  // namespace
}  // namespace swarmmap::planning

// ACO and PSO tested statistically, as OMPL tests its randomised planners: on 100 seeded
// 20 x 20 maps with 10 % obstacles (start lower-left, goal upper-right, as the thesis tested),
// at least 95 must find a collision-free path within 10 % of the 8-connected optimum (A*).
#include <gtest/gtest.h>

#include <cstdio>

#include "planning/line_of_sight.hpp"
#include "planning/planner.hpp"
#include "planning/random_map.hpp"

namespace swarmmap::planning {
namespace {

struct Trial {
  int solvable = 0;
  int within = 0;
};

// Checks that consecutive vertices see each other (so the path is collision-free).
bool collision_free(const GridMap& map, const std::vector<Cell>& path) {
  for (std::size_t i = 1; i < path.size(); ++i)
    if (!line_of_sight(map, path[i - 1], path[i])) return false;
  return !path.empty();
}

Trial run_trials(Algorithm algorithm) {
  Trial t;
  for (std::uint64_t seed = 1; t.solvable < 100; ++seed) {
    Grid<std::uint8_t> g = random_map(20, 20, 0.10, seed);
    g(0, 0) = 0;
    g(19, 19) = 0;
    const GridMap map(g);
    PlanProblem pr;
    pr.query.start = {0, 0};
    pr.query.goal = {19, 19};
    pr.algorithm = Algorithm::AStar;
    const PlanResult best = solve(map, pr);
    if (best.status != PlanStatus::Exact) continue;  // no path exists: not a trial
    ++t.solvable;
    pr.algorithm = algorithm;
    pr.aco.seed = seed;
    pr.pso.seed = seed;
    const PlanResult r = solve(map, pr);
    if (r.status == PlanStatus::Exact && collision_free(map, r.path) &&
        r.path.front() == pr.query.start && r.path.back() == pr.query.goal &&
        r.stats.length_cells <= 1.10 * best.stats.length_cells + 1e-9)
      ++t.within;
  }
  return t;
}

TEST(AntColonyPath, AtLeast95Of100SeededMapsWithin10PercentOfOptimal) {
  const Trial t = run_trials(Algorithm::Aco);
  std::printf("ACO: %d of %d within 10 %% of optimal\n", t.within, t.solvable);
  EXPECT_GE(t.within, 95) << "of " << t.solvable;
}

TEST(ParticleSwarmPath, AtLeast95Of100SeededMapsWithin10PercentOfOptimal) {
  const Trial t = run_trials(Algorithm::Pso);
  std::printf("PSO: %d of %d within 10 %% of optimal\n", t.within, t.solvable);
  EXPECT_GE(t.within, 95) << "of " << t.solvable;
}

// Long routes (issue 14 item 21): ants died at their first dead end, so ACO returned no_path on
// routes of a few hundred cells through 10 % clutter that A* solves. On 10 seeded 160 x 160 maps,
// start (2, 2), goal (157, 157): an octile distance of 219 cells.
struct LongRoutes {
  int solvable = 0;
  int solved = 0;
};

LongRoutes run_long_routes(Algorithm algorithm) {
  LongRoutes t;
  for (std::uint64_t seed = 1; t.solvable < 10; ++seed) {
    Grid<std::uint8_t> g = random_map(160, 160, 0.10, seed);
    g(2, 2) = 0;
    g(157, 157) = 0;
    const GridMap map(g);
    PlanProblem pr;
    pr.query.start = {2, 2};
    pr.query.goal = {157, 157};
    if (solve(map, pr).status != PlanStatus::Exact) continue;
    ++t.solvable;
    pr.algorithm = algorithm;
    pr.aco.seed = seed;
    pr.pso.seed = seed;
    const PlanResult r = solve(map, pr);
    if (r.status == PlanStatus::Exact && collision_free(map, r.path) &&
        r.path.front() == pr.query.start && r.path.back() == pr.query.goal)
      ++t.solved;
  }
  return t;
}

TEST(AntColonyPath, SolvesEveryLongRouteThatAStarSolves) {
  const LongRoutes t = run_long_routes(Algorithm::Aco);
  EXPECT_EQ(t.solved, 10) << "of " << t.solvable;
}

TEST(AntColonyPath, SameSeedSamePath) {
  const GridMap map(random_map(20, 20, 0.1, 7));
  PlanProblem pr;
  pr.query.start = {1, 1};
  pr.query.goal = {18, 17};
  pr.algorithm = Algorithm::Aco;
  pr.aco.seed = 42;
  const auto a = solve(map, pr), b = solve(map, pr);
  EXPECT_EQ(a.path, b.path);
  pr.algorithm = Algorithm::Pso;
  pr.pso.seed = 42;
  EXPECT_EQ(solve(map, pr).path, solve(map, pr).path);
}

TEST(AntColonyPath, WalledOffGoalIsNoPath) {
  Grid<std::uint8_t> g(10, 10, 0);
  for (int y = 0; y < 10; ++y) g(5, y) = 1;
  const GridMap map(g);
  PlanProblem pr;
  pr.query.start = {0, 0};
  pr.query.goal = {9, 9};
  pr.algorithm = Algorithm::Aco;
  pr.aco.iterations = 5;
  EXPECT_EQ(solve(map, pr).status, PlanStatus::NoPath);
  pr.algorithm = Algorithm::Pso;
  pr.pso.iterations = 20;
  pr.pso.restarts = 1;
  EXPECT_EQ(solve(map, pr).status, PlanStatus::NoPath);
}

}  // namespace
}  // namespace swarmmap::planning

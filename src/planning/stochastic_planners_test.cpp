// ACO and PSO tested statistically, as OMPL tests its randomised planners: on 100 seeded
// 20 x 20 maps with 10 % obstacles (start lower-left, goal upper-right, as the thesis tested),
// at least 95 must find a collision-free path within 10 % of the 8-connected optimum (A*).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>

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

// Long routes (issue 14 item 21). Before the fix, ants died at their first dead end and PSO's
// few uniformly drawn waypoints never gave a free polyline, so both returned no_path on routes
// of a few hundred cells through 10 % clutter that A* solves. On 10 seeded 160 x 160 maps,
// start (2, 2), goal (157, 157) (an octile distance of 219 cells), each must return a valid path
// (ACO: every step a free 8-neighbour move without corner cutting; PSO: every segment in line
// of sight) no longer than `factor` times A*'s optimum.
struct LongRoutes {
  int solvable = 0;
  int solved = 0;
  double worst_ratio = 0;  ///< max length / optimum over the solved routes
};

// Each step a legal 8-connected move between free cells, no corner cut.
bool grid_steps_valid(const GridMap& map, const std::vector<Cell>& path) {
  for (std::size_t i = 1; i < path.size(); ++i) {
    const int dx = path[i].x - path[i - 1].x, dy = path[i].y - path[i - 1].y;
    if (std::abs(dx) > 1 || std::abs(dy) > 1 || (dx == 0 && dy == 0)) return false;
    if (!map.passable(path[i])) return false;
    if (dx != 0 && dy != 0 &&
        !(map.passable({path[i - 1].x + dx, path[i - 1].y}) &&
          map.passable({path[i - 1].x, path[i - 1].y + dy})))
      return false;
  }
  return !path.empty() && map.passable(path.front());
}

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
    const PlanResult best = solve(map, pr);
    if (best.status != PlanStatus::Exact) continue;
    ++t.solvable;
    pr.algorithm = algorithm;
    pr.aco.seed = seed;
    pr.pso.seed = seed;
    const PlanResult r = solve(map, pr);
    const bool valid =
        algorithm == Algorithm::Aco ? grid_steps_valid(map, r.path) : collision_free(map, r.path);
    if (r.status == PlanStatus::Exact && valid && r.path.front() == pr.query.start &&
        r.path.back() == pr.query.goal) {
      ++t.solved;
      t.worst_ratio = std::max(t.worst_ratio, r.stats.length_cells / best.stats.length_cells);
    }
  }
  return t;
}

TEST(AntColonyPath, SolvesEveryLongRouteThatAStarSolvesWithin15PercentOfOptimal) {
  const LongRoutes t = run_long_routes(Algorithm::Aco);
  std::printf("ACO long routes: %d of %d, worst %.3f x optimal\n", t.solved, t.solvable,
              t.worst_ratio);
  EXPECT_EQ(t.solved, 10) << "of " << t.solvable;
  EXPECT_LE(t.worst_ratio, 1.15);
}

TEST(ParticleSwarmPath, SolvesEveryLongRouteThatAStarSolvesWithin10PercentOfOptimal) {
  const LongRoutes t = run_long_routes(Algorithm::Pso);
  std::printf("PSO long routes: %d of %d, worst %.3f x optimal\n", t.solved, t.solvable,
              t.worst_ratio);
  EXPECT_EQ(t.solved, 10) << "of " << t.solvable;
  EXPECT_LE(t.worst_ratio, 1.10);
}

// The thesis's uniform initialisation stays available, and is what failed on long routes.
TEST(ParticleSwarmPath, UniformInitialisationFailsOnTheLongRoutes) {
  Grid<std::uint8_t> g = random_map(160, 160, 0.10, 1);
  g(2, 2) = 0;
  g(157, 157) = 0;
  const GridMap map(g);
  PlanProblem pr;
  pr.query.start = {2, 2};
  pr.query.goal = {157, 157};
  ASSERT_EQ(solve(map, pr).status, PlanStatus::Exact);
  pr.algorithm = Algorithm::Pso;
  pr.pso.init = PsoInit::Uniform;
  EXPECT_EQ(solve(map, pr).status, PlanStatus::NoPath);
  pr.pso.init = PsoInit::FeasibleSeed;
  EXPECT_EQ(solve(map, pr).status, PlanStatus::Exact);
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

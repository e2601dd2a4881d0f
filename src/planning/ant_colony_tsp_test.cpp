// ACS (thesis equations (3)-(9)) against the brute-force optimum on goal sets of 3 to 9 goals.
#include "planning/ant_colony_tsp.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "core/rng.hpp"

namespace swarmmap::planning {
namespace {

TourProblem random_points(int goals, std::uint64_t seed, bool closed) {
  Rng rng(seed);
  std::vector<std::pair<double, double>> pts(goals + 1);
  for (auto& p : pts) p = {rng.uniform(0, 10), rng.uniform(0, 10)};
  TourProblem tp;
  tp.return_to_start = closed;
  tp.distance.assign(pts.size(), std::vector<double>(pts.size()));
  for (std::size_t i = 0; i < pts.size(); ++i)
    for (std::size_t j = 0; j < pts.size(); ++j)
      tp.distance[i][j] = std::hypot(pts[i].first - pts[j].first, pts[i].second - pts[j].second);
  return tp;
}

TEST(AntColonySystem, MatchesBruteForceUpToNineGoals) {
  int trials = 0, optimal = 0;
  double worst_ratio = 1;
  for (int goals = 3; goals <= 9; ++goals)
    for (std::uint64_t seed = 1; seed <= 6; ++seed)
      for (bool closed : {false, true}) {
        const auto tp = random_points(goals, seed * 100 + goals, closed);
        const Tour exact = brute_force_tour(tp);
        AntColonySystemParams p;
        p.seed = seed;
        const Tour acs = ant_colony_system_tour(tp, p);
        ASSERT_EQ(acs.order.size(), tp.distance.size());
        EXPECT_EQ(acs.order.front(), 0);
        EXPECT_NEAR(acs.length, tour_length(tp, acs.order), 1e-12);
        // Every node exactly once.
        std::vector<int> sorted = acs.order;
        std::sort(sorted.begin(), sorted.end());
        for (int i = 0; i < static_cast<int>(sorted.size()); ++i) EXPECT_EQ(sorted[i], i);
        EXPECT_GE(acs.length, exact.length - 1e-9);
        ++trials;
        if (acs.length <= exact.length + 1e-9) ++optimal;
        worst_ratio = std::max(worst_ratio, acs.length / exact.length);
      }
  std::printf("ACS: %d of %d tours optimal, worst ratio %.4f\n", optimal, trials, worst_ratio);
  EXPECT_EQ(optimal, trials);  // 84 tours, every one optimal with the default parameters
}

TEST(AntColonySystem, BruteForceKnownSquare) {
  // Four corners of a unit square, start at (0,0): the closed optimum is the perimeter 4; the
  // open optimum walks three sides, 3.
  const double s = std::sqrt(2.0);
  TourProblem tp;
  tp.distance = {{0, 1, s, 1}, {1, 0, 1, s}, {s, 1, 0, 1}, {1, s, 1, 0}};
  tp.return_to_start = true;
  EXPECT_DOUBLE_EQ(brute_force_tour(tp).length, 4.0);
  EXPECT_DOUBLE_EQ(ant_colony_system_tour(tp, {}).length, 4.0);
  tp.return_to_start = false;
  EXPECT_DOUBLE_EQ(brute_force_tour(tp).length, 3.0);
  EXPECT_DOUBLE_EQ(ant_colony_system_tour(tp, {}).length, 3.0);
}

TEST(AntColonySystem, SameSeedSameTourAndBadInputRejected) {
  const auto tp = random_points(8, 5, false);
  AntColonySystemParams p;
  p.seed = 3;
  EXPECT_EQ(ant_colony_system_tour(tp, p).order, ant_colony_system_tour(tp, p).order);
  TourProblem bad;
  bad.distance = {{0, 1}, {1}};
  EXPECT_THROW(ant_colony_system_tour(bad, {}), Error);
  bad.distance = {{0, -1}, {1, 0}};
  EXPECT_THROW(brute_force_tour(bad), Error);
  p.q0 = 1.5;
  EXPECT_THROW(ant_colony_system_tour(tp, p), Error);
}

}  // namespace
}  // namespace swarmmap::planning

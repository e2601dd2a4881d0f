// The master's frontier allocation (team/frontier_allocation.hpp): Burgard et al. 2005's
// utility discount keeps robots off the same place; ACS orders a robot's targets.
#include "team/frontier_allocation.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"

namespace swarmmap::team {
namespace {

TEST(FrontierAllocation, VisibilityFallsLinearlyToZeroAtTheSensorRange) {
  EXPECT_DOUBLE_EQ(visibility_probability(0.0, 1.2), 1.0);
  EXPECT_DOUBLE_EQ(visibility_probability(0.3, 1.2), 0.75);
  EXPECT_DOUBLE_EQ(visibility_probability(1.2, 1.2), 0.0);
  EXPECT_DOUBLE_EQ(visibility_probability(5.0, 1.2), 0.0);
}

// Two robots side by side, both nearest to a cluster of frontiers at x = 2 and each seeing one
// far frontier. Greedy nearest choice would send both into the cluster; the discount sends the
// second robot elsewhere.
TEST(FrontierAllocation, TheDiscountSendsTheSecondRobotAwayFromTheFirstsTarget) {
  const std::vector<FrontierCandidate> cluster{
      {{2.0, 0.0}, 1.0, 2.0}, {{2.2, 0.0}, 0.95, 2.2}, {{2.0, 0.2}, 0.9, 2.0}};
  RobotFrontiers a{0, {0.0, 0.0}, cluster};
  a.candidates.push_back({{0.0, 5.0}, 0.8, 5.0});
  RobotFrontiers b{1, {0.0, -0.1}, cluster};
  b.candidates.push_back({{0.0, -5.0}, 0.8, 4.9});
  FrontierAllocationConfig c;
  c.beta = 0.05;  // gain per metre of path: cost matters, but less than a discounted gain
  c.targets_per_robot = 1;
  const std::vector<RobotAssignment> out = allocate_frontiers({a, b}, c);
  ASSERT_EQ(out.size(), 2u);
  ASSERT_EQ(out[0].targets_m.size(), 1u);
  ASSERT_EQ(out[1].targets_m.size(), 1u);
  // Robot 0 wins the best of the cluster (1.0 - 0.05 * 2.0 = 0.9 is the largest score).
  EXPECT_DOUBLE_EQ(out[0].targets_m[0].x, 2.0);
  EXPECT_DOUBLE_EQ(out[0].targets_m[0].y, 0.0);
  // The cluster's others are within 0.2 m: discounted by 1 - 0.2 / 1.2 = 0.833 to <= 0.16 gain.
  // Robot 1's own far frontier scores 0.8 - 0.05 * 4.9 = 0.555 and wins (robot 0's, 5.1 m in a
  // straight line, 0.545).
  EXPECT_DOUBLE_EQ(out[1].targets_m[0].x, 0.0);
  EXPECT_DOUBLE_EQ(out[1].targets_m[0].y, -5.0);

  // Without a discount (zero range) both robots would go to the cluster.
  c.sensor_range_m = 1e-9;
  const std::vector<RobotAssignment> greedy = allocate_frontiers({a, b}, c);
  EXPECT_LT(std::abs(greedy[1].targets_m[0].x - 2.0), 0.25);
}

TEST(FrontierAllocation, AFrontierReportedByTwoRobotsIsOneTarget) {
  // The same frontier, seen 5 cm apart by two robots, is given to one robot only.
  RobotFrontiers a{0, {0.0, 0.0}, {{{1.0, 0.0}, 1.0, 1.0}}};
  RobotFrontiers b{1, {2.0, 0.0}, {{{1.05, 0.0}, 1.0, 0.95}}};
  FrontierAllocationConfig c;
  c.targets_per_robot = 1;
  const auto out = allocate_frontiers({a, b}, c);
  const std::size_t given = out[0].targets_m.size() + out[1].targets_m.size();
  EXPECT_EQ(given, 1u);
  // Robot 1 has the lower own path cost (0.95 < 1.0) and gets it.
  EXPECT_TRUE(out[0].targets_m.empty());
  ASSERT_EQ(out[1].targets_m.size(), 1u);
}

TEST(FrontierAllocation, ARobotsSeveralTargetsAreInTheShortestVisitingOrder) {
  // One robot at the origin, four frontiers far apart (no discount between them) reported in
  // a scrambled order; the shortest open route from the origin is 1, 2, 3, 4 m along x.
  RobotFrontiers a{7, {0.0, 0.0}, {}};
  for (double x : {3.0, 1.0, 4.0, 2.0}) a.candidates.push_back({{x * 10.0, 0.0}, 5.0, x * 10.0});
  FrontierAllocationConfig c;
  c.beta = 0.0;
  c.targets_per_robot = 4;
  const auto out = allocate_frontiers({a}, c);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].robot, 7);
  ASSERT_EQ(out[0].targets_m.size(), 4u);
  for (int i = 0; i < 4; ++i) EXPECT_DOUBLE_EQ(out[0].targets_m[i].x, 10.0 * (i + 1));
}

// Hysteresis: a robot heading to X (its first reported candidate: gain 1.0 m^2, path 2.0 m,
// score 1.0 - 2.0 = -1.0) is shown Y (gain 1.5 m^2, path 1.5 m, score 0.0). Burgard et al.'s
// plain rule switches it to Y; with a bonus it keeps X unless Y is better by more than the bonus.
TEST(FrontierAllocation, ARobotKeepsItsCurrentGoalUnlessAnotherIsBetterByMoreThanTheBonus) {
  const RobotFrontiers a{0, {0.0, 0.0}, {{{2.0, 0.0}, 1.0, 2.0}, {{0.0, 3.0}, 1.5, 1.5}}};
  FrontierAllocationConfig c;
  c.beta = 1.0;
  c.targets_per_robot = 1;
  auto first_x = [&](double bonus) {
    c.keep_bonus_m2 = bonus;
    const auto out = allocate_frontiers({a}, c);
    EXPECT_EQ(out.at(0).targets_m.size(), 1u);
    return out.at(0).targets_m.at(0).x;
  };
  EXPECT_DOUBLE_EQ(first_x(0.0), 0.0);   // Y: 0.0 > -1.0
  EXPECT_DOUBLE_EQ(first_x(0.9), 0.0);   // Y: 0.0 > -1.0 + 0.9 = -0.1
  EXPECT_DOUBLE_EQ(first_x(1.1), 2.0);   // X: -1.0 + 1.1 = 0.1 > 0.0
  EXPECT_DOUBLE_EQ(first_x(10.0), 2.0);  // the mission's 10 m^2: X whatever Y offers
  // Only the first target gets the bonus: with two targets X comes first (bonus), then Y.
  c.targets_per_robot = 2;
  const auto two = allocate_frontiers({a}, c);
  ASSERT_EQ(two.at(0).targets_m.size(), 2u);
  c.keep_bonus_m2 = -1.0;
  EXPECT_THROW(allocate_frontiers({a}, c), Error);
}

// Two robots heading to the same frontier X (2, 0), robot 0 1.0 m from it by its path, robot 1
// 1.5 m: both have the bonus, robot 0's claim scores 1.0 - 1.0 + 10 = 10 against robot 1's 9.5,
// so robot 0 keeps X; robot 1 gets its own other frontier W (4, 4) (1.0 - 3.0 = -2.0) rather
// than robot 0's Z (0, -3) (1.0 - 4.12 m in a straight line from (1, 1)).
TEST(FrontierAllocation, OfTwoRobotsHeadingToOneFrontierTheNearerKeepsIt) {
  const RobotFrontiers a{0, {0.0, 0.0}, {{{2.0, 0.0}, 1.0, 1.0}, {{0.0, -3.0}, 1.0, 3.0}}};
  const RobotFrontiers b{1, {1.0, 1.0}, {{{2.05, 0.0}, 1.0, 1.5}, {{4.0, 4.0}, 1.0, 3.0}}};
  FrontierAllocationConfig c;
  c.targets_per_robot = 1;
  c.keep_bonus_m2 = 10.0;
  for (const bool swapped : {false, true}) {
    SCOPED_TRACE(swapped);
    const auto out = swapped ? allocate_frontiers({b, a}, c) : allocate_frontiers({a, b}, c);
    const RobotAssignment& ra = out[swapped ? 1 : 0];
    const RobotAssignment& rb = out[swapped ? 0 : 1];
    ASSERT_EQ(ra.targets_m.size(), 1u);
    ASSERT_EQ(rb.targets_m.size(), 1u);
    EXPECT_NEAR(ra.targets_m[0].x, 2.0, 0.051);  // X, as pooled from whichever reported first
    EXPECT_DOUBLE_EQ(ra.targets_m[0].y, 0.0);
    EXPECT_DOUBLE_EQ(rb.targets_m[0].x, 4.0);
    EXPECT_DOUBLE_EQ(rb.targets_m[0].y, 4.0);
  }
}

TEST(FrontierAllocation, NothingToAssignAndBadSettings) {
  FrontierAllocationConfig c;
  const auto out = allocate_frontiers({{0, {0, 0}, {}}, {1, {1, 0}, {{{2, 0}, 0.0, 1.0}}}}, c);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_TRUE(out[0].targets_m.empty());
  EXPECT_TRUE(out[1].targets_m.empty());  // a frontier without gain is no target
  c.targets_per_robot = 0;
  EXPECT_THROW(allocate_frontiers({}, c), Error);
  c = {};
  c.sensor_range_m = 0.0;
  EXPECT_THROW(allocate_frontiers({}, c), Error);
  c = {};
  c.keep_factor = 0.9;
  EXPECT_THROW(allocate_frontiers({}, c), Error);
}

// What held map 1's 5-robot T90 up (docs/study-team.md): every robot has small re-opened
// frontiers near it (0.06 m^2 at 1 m) and one opening into an unexplored region is far off
// (1.5 m^2 at 3.5 m). By the pair's U - V every robot takes a small one; by utility first the
// large place goes to the robot nearest it, and the other keeps its small goal.
TEST(FrontierAllocation, ValueFirstSendsTheNearestRobotToTheLargestPlace) {
  RobotFrontiers a{0, {0.0, 0.0}, {{{1.0, 0.0}, 0.06, 1.0}, {{0.0, 3.0}, 1.5, 3.5}}};
  RobotFrontiers b{1, {0.0, -2.0}, {{{-1.0, -2.0}, 0.07, 1.0}, {{0.0, 3.0}, 1.5, 5.5}}};
  FrontierAllocationConfig c;
  c.targets_per_robot = 1;
  const auto pair = allocate_frontiers({a, b}, c);
  ASSERT_EQ(pair[0].targets_m.size(), 1u);
  ASSERT_EQ(pair[1].targets_m.size(), 1u);
  EXPECT_DOUBLE_EQ(pair[0].targets_m[0].x, 1.0);  // 0.06 - 1.0 beats 1.5 - 3.5
  EXPECT_DOUBLE_EQ(pair[1].targets_m[0].x, -1.0);
  c.rule = AllocationRule::ValueFirst;
  const auto vf = allocate_frontiers({a, b}, c);
  ASSERT_EQ(vf[0].targets_m.size(), 1u);
  ASSERT_EQ(vf[1].targets_m.size(), 1u);
  EXPECT_DOUBLE_EQ(vf[0].targets_m[0].y, 3.0);   // robot 0's own path, 3.5 m < 5.5 m
  EXPECT_DOUBLE_EQ(vf[1].targets_m[0].x, -1.0);  // its current goal, kept
}

// value_first's hysteresis: a robot's current goal (its first candidate) ranks keep_factor
// times higher and stays its target, unless another place is worth more than that.
TEST(FrontierAllocation, ValueFirstKeepsACurrentGoalUnlessAnotherIsWorthKeepFactorTimesMore) {
  FrontierAllocationConfig c;
  c.rule = AllocationRule::ValueFirst;
  c.targets_per_robot = 1;
  c.keep_factor = 2.0;
  RobotFrontiers a{0, {0.0, 0.0}, {{{1.0, 0.0}, 1.0, 1.0}, {{-3.0, 0.0}, 1.9, 3.0}}};
  auto out = allocate_frontiers({a}, c);
  ASSERT_EQ(out[0].targets_m.size(), 1u);
  EXPECT_DOUBLE_EQ(out[0].targets_m[0].x, 1.0);  // 1.9 < 2 x 1.0: kept
  a.candidates[1].gain_m2 = 2.1;
  out = allocate_frontiers({a}, c);
  EXPECT_DOUBLE_EQ(out[0].targets_m[0].x, -3.0);  // 2.1 > 2 x 1.0: the larger place
}

}  // namespace
}  // namespace swarmmap::team

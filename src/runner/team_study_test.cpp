// study team's pieces that need no run: the starts of N robots (deterministic, collision-free,
// apart, reachable, prefix-stable) and the grid of cases the options select.
#include "runner/team_study.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "world/footprint.hpp"
#include "world/load_world.hpp"

namespace swarmmap::runner {
namespace {

world::World map1() {
  return world::load_world(std::string(SWARMMAP_ROOT) + "/worlds/thesis-map1.yaml").world;
}

TEST(TeamStudyStarts, EightRobotsOnMap1AreApartClearAndTheSameEveryTime) {
  const world::World w = map1();
  const Pose2 area(-1.4, -1.9, 1.5708);  // section6
  const auto s = team_start_poses(w, "thesis-map1", area, 8);
  ASSERT_EQ(s.size(), 8u);
  EXPECT_DOUBLE_EQ(s[0].x(), area.x());
  EXPECT_DOUBLE_EQ(s[0].y(), area.y());
  for (std::size_t i = 0; i < s.size(); ++i) {
    EXPECT_DOUBLE_EQ(s[i].yaw, area.yaw);
    EXPECT_GE(world::clearance(w, s[i].position), 0.15) << i;
    // Near the area: within a few lattice rings (0.3 m each).
    EXPECT_LE(distance(s[i].position, area.position), 1.2 + 1e-9) << i;
    for (std::size_t j = 0; j < i; ++j)
      EXPECT_GE(distance(s[i].position, s[j].position), 0.3 - 1e-9) << i << " " << j;
  }
  // Deterministic, and a smaller team takes the first N of a larger one's.
  const auto again = team_start_poses(w, "thesis-map1", area, 8);
  const auto three = team_start_poses(w, "thesis-map1", area, 3);
  for (std::size_t i = 0; i < s.size(); ++i) {
    EXPECT_EQ(s[i].x(), again[i].x());
    EXPECT_EQ(s[i].y(), again[i].y());
    if (i < 3) {
      EXPECT_EQ(s[i].x(), three[i].x());
      EXPECT_EQ(s[i].y(), three[i].y());
    }
  }
  // The room south of wall(1)'s end and west of wall(3): the arena's south face is at -2.5 m and
  // wall(1)'s east face at x = -2.09, so every start lies within x > -2.09 + 0.15, y > -2.35.
  for (const Pose2& p : s) {
    EXPECT_GE(p.x(), -1.94 - 1e-9);
    EXPECT_GE(p.y(), -2.35 - 1e-9);
  }
  // Section1, the corridor 0.33 m wide west of wall(1), holds one robot 0.15 m clear of its
  // sides and not two 0.3 m apart on a hexagonal lattice: an Error naming the world.
  EXPECT_THROW(team_start_poses(w, "thesis-map1", Pose2(-2.31867, -2.11749, 1.5708), 2), Error);
}

TEST(TeamStudyStarts, TooManyRobotsOrABlockedAreaIsAnError) {
  const world::World w = map1();
  EXPECT_THROW(team_start_poses(w, "thesis-map1", Pose2(-2.31867, -2.11749, 0.0), 1000), Error);
  EXPECT_THROW(team_start_poses(w, "thesis-map1", Pose2(-2.46, 0.0, 0.0), 2), Error);  // at a wall
  EXPECT_THROW(team_start_poses(w, "thesis-map1", Pose2(-2.31867, -2.11749, 0.0), 0), Error);
}

TEST(TeamStudyCases, TheDefaultSetAndTheFullGridAndBadNames) {
  TeamStudyWorld w;
  w.world.name = "thesis-map1";
  w.time_limit_s = 420;
  w.fail_at_s = 25;
  TeamStudyOptions o;
  // Default: N = 1, 3, 5 lossless, N = 3 with the three failures, one seed.
  auto c = team_study_cases(o, {w});
  ASSERT_EQ(c.size(), 6u);
  EXPECT_EQ(c[0].robots, 1);
  EXPECT_EQ(c[1].robots, 3);
  EXPECT_EQ(c[1].variant, "lossless");
  EXPECT_EQ(c[2].variant, "master_killed");
  EXPECT_EQ(c[2].fail_at_s, 25);
  EXPECT_EQ(c[3].variant, "loss30");
  EXPECT_EQ(c[3].fail_at_s, -1);
  EXPECT_EQ(c[4].variant, "robot_dead");
  EXPECT_EQ(c[5].robots, 5);
  // Full: 5 sizes lossless + 2 sizes x 3 failures, 3 seeds, per world.
  o.full = true;
  EXPECT_EQ(team_study_cases(o, {w, w}).size(), 2u * (5 + 2 * 3) * 3);
  // Lossless only: the failure sizes add nothing; failures only: their lossless references.
  o = {};
  o.robots = {1};
  o.variants = {"lossless"};
  ASSERT_EQ(team_study_cases(o, {w}).size(), 1u);
  o.variants = {"loss30"};
  c = team_study_cases(o, {w});
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].robots, 3);
  EXPECT_EQ(c[0].variant, "loss30");
  o = {};
  o.variants = {"lossles"};
  EXPECT_THROW(team_study_cases(o, {w}), Error);
  o = {};
  o.robots = {0};
  EXPECT_THROW(team_study_cases(o, {w}), Error);
  o = {};
  o.failure_robots = {1};
  EXPECT_THROW(team_study_cases(o, {w}), Error);
  EXPECT_THROW(team_study_worlds({"thesis-map2"}, {}), Error);
}

}  // namespace
}  // namespace swarmmap::runner

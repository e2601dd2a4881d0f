// `swarmmap run` of the ToF-ring frontier scenario (pololu-3pi-plus, six VL53L0X cones, motion
// model and EKF on, thesis map 1 from section 1): the first 100 s of exploring, in the 0.33 m
// section-1 corridor between the outer wall and thin wall 1, where the cones' grazing rays
// clear thin walls in the map and routes planned on that map drove the body into them.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli_harness.hpp"

namespace swarmmap::test {
namespace {

struct TofRun {
  int collisions = 0;        ///< metrics.json: contact episodes
  int collision_events = 0;  ///< events.jsonl `collision`
  int goals = 0;             ///< events.jsonl `exploration_goal`
  double explored = 0.0;     ///< metrics.json map.explored_fraction
};

TofRun tof_run(const std::string& tag, const std::vector<std::string>& extra) {
  std::vector<std::string> args{"run",        "scenarios/explore-frontier-tof-map1.yaml",
                                "--set",      "behaviour.mission.0.duration_s=100",
                                "--duration", "100"};
  args.insert(args.end(), extra.begin(), extra.end());
  const std::string out = run_into_temp(tag, args);
  TofRun t;
  const auto m = read_metrics(out);
  t.collisions = m["robots"][0]["collisions"].get<int>();
  t.explored = m["robots"][0]["map"]["explored_fraction"].get<double>();
  for (const auto& e : read_events(out)) {
    t.collision_events += e["kind"] == "collision";
    t.goals += e["kind"] == "exploration_goal";
  }
  return t;
}

// As shipped (follow_route: 1): the navigator follows the explorer's own routes (known-free
// cells, 0.085 m off walls), and a route the ring finds blocked fails and plugs the explorer's
// map: no contact. When this was added, the same run with the navigator planning its own routes
// on the robot's map (follow_route 0) touched wall 1 at 8.5 s (reversing onto the route behind
// it) and at its north end at 86.6 s (cutting round it): 2 episodes, 3 contacts. Since the
// frontier gain counts only the unknown a goal can see, that variant no longer meets the wall in
// these 100 s either, so the contrast is not asserted; the full-length figures per seed are in
// docs/exploration.md (scripts/explore_targets.sh).
TEST(FrontierTofRun, FollowingTheExplorersRoutesTheRingRobotTouchesNoWall) {
  const TofRun shipped = tof_run("tof_shipped", {});
  EXPECT_EQ(shipped.collisions, 0);
  EXPECT_EQ(shipped.collision_events, 0);
  EXPECT_GE(shipped.goals, 5);
  EXPECT_GT(shipped.explored, 0.04);  // most of the corridor
}

}  // namespace
}  // namespace swarmmap::test

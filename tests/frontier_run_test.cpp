// `swarmmap run` with the frontier explorer on the occupancy grid (lidar profile, thesis map 1,
// section 1): a 30 s explore phase, then back to the start.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli_harness.hpp"

namespace swarmmap::test {
namespace {

CliResult short_frontier_run(const std::string& out) {
  return run_cli({"run", "scenarios/explore-frontier-lidar-map1.yaml", "--set",
                  "behaviour.mission.0.duration_s=30", "--duration", "60", "--out", out,
                  "--quiet"});
}

TEST(FrontierRun, ExploresWritesItsGridAndEndsForAReason) {
  const std::string a = make_temp_dir("frontier_a"), b = make_temp_dir("frontier_b");
  const auto r = short_frontier_run(a);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* f : {"map_r0.yaml", "map_r0.pgm", "coverage.csv", "metrics.json"})
    EXPECT_TRUE(std::filesystem::exists(a + "/" + f)) << f;
  EXPECT_NE(slurp(a + "/map_r0.yaml").find("mode: trinary"), std::string::npos);
  const auto m = read_metrics(a);
  const auto& r0 = m["robots"][0];
  ASSERT_TRUE(r0.contains("map"));
  // Measured 0.173 (seed 1, EKF; 0.109 on wheel odometry): in 30 s the lidar robot maps part of
  // the section-1
  // corridor and what it sees beyond; the reachable free space of map 1 is about nine times that.
  // The range allows a changed controller or explorer setting and still catches an empty map (0)
  // or one scored in the wrong frame (which loses explored cells to false free ones).
  const double explored = r0["map"]["explored_fraction"].get<double>();
  EXPECT_GT(explored, 0.05);
  EXPECT_LT(explored, 0.30);
  EXPECT_GT(r0["map"]["map_accuracy"].get<double>(), 0.6);  // measured 0.81
  // The explore phase ran out before the map was explored: time_up, in metrics and events.
  EXPECT_EQ(r0["exploration_end"]["reason"], "time_up");
  EXPECT_NE(slurp(a + "/events.jsonl").find("\"kind\":\"exploration_end\""), std::string::npos);
  // Every new goal is an event with its figures; the first is chosen once the start is known.
  int goals = 0, ends = 0;
  for (const auto& e : read_events(a)) {
    if (e["kind"] == "exploration_goal") {
      ++goals;
      const auto& d = e["data"];
      EXPECT_EQ(d["goal_id"].get<int>(), goals);
      EXPECT_EQ(d["previous_goal_id"].get<int>(), goals - 1);
      for (const char* k : {"goal_x_m", "goal_y_m", "path_cost_m", "gain", "score", "robot_x_m"})
        EXPECT_TRUE(d[k].is_number()) << k;
      EXPECT_GE(d["size_cells"].get<int>(), 4);  // min_frontier_length_m 0.1 at 0.025 m cells
      EXPECT_GE(d["candidates"].get<int>(), 1);
      EXPECT_FALSE(d["reason"].get<std::string>().empty());
    }
    if (e["kind"] == "exploration_end") {
      ++ends;
      EXPECT_EQ(e["data"]["reason"], "time_up");
      EXPECT_NEAR(e["data"]["t_s"].get<double>(), 30.0, 0.02);
    }
  }
  EXPECT_GE(goals, 2);
  EXPECT_EQ(ends, 1);
  // coverage.csv: one row about every simulated second.
  std::istringstream cov(slurp(a + "/coverage.csv"));
  int rows = 0;
  for (std::string line; std::getline(cov, line);) ++rows;
  EXPECT_GE(rows, 30);
  // The same scenario and seed: the same files.
  ASSERT_EQ(short_frontier_run(b).exit_code, 0);
  expect_identical_runs(
      a, b, {"map_r0.pgm", "map_r0.yaml", "coverage.csv", "events.jsonl", "trajectory.csv"});
}

TEST(FrontierRun, TheFrontierExplorerNeedsTheOccupancyGrid) {
  const auto r =
      run_cli({"run", "scenarios/explore-frontier-lidar-map1.yaml", "--set",
               "behaviour.mapping.kind=points", "--out", make_temp_dir("frontier_bad"), "--quiet"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("occupancy_grid"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace swarmmap::test

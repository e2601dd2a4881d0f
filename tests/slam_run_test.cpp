// `swarmmap run` with behaviour.estimation.kind slam (the lidar robot on thesis map 1): a short
// run is deterministic, reports its pose error, and bad SLAM settings are one line, exit 2.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "cli_harness.hpp"

namespace swarmmap::test {
namespace {

CliResult short_slam_run(const std::string& out) {
  return run_cli({"run", "scenarios/explore-frontier-lidar-slam-map1.yaml", "--set",
                  "behaviour.mission.0.duration_s=20", "--duration", "30", "--out", out,
                  "--quiet"});
}

TEST(SlamRun, SameSeedSameOutputs) {
  const std::string a = make_temp_dir("slam_a"), b = make_temp_dir("slam_b");
  const auto r = short_slam_run(a);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto m = read_metrics(a);
  const auto& r0 = m["robots"][0];
  // The estimate follows the robot: measured ATE 0.012 m over these 30 s (seed 1).
  EXPECT_LT(r0["ate_rmse_m"].get<double>(), 0.03);
  EXPECT_GT(r0["map"]["explored_fraction"].get<double>(), 0.05);  // measured 0.071
  EXPECT_NE(slurp(a + "/scenario.resolved.yaml").find("slam_voxel_m"), std::string::npos);
  ASSERT_EQ(short_slam_run(b).exit_code, 0);
  expect_identical_runs(
      a, b, {"map_r0.pgm", "map_r0.yaml", "coverage.csv", "events.jsonl", "trajectory.csv"});
}

TEST(SlamRun, BadSlamSettingsAreOneLineExit2) {
  for (const char* set : {"behaviour.estimation.slam_voxel_m=-1", "behaviour.mapping.kind=points",
                          "behaviour.estimation.slam_keyframes=3"}) {
    const auto r = run_cli({"run", "scenarios/explore-frontier-lidar-slam-map1.yaml", "--set", set,
                            "--out", make_temp_dir("slam_bad"), "--quiet"});
    EXPECT_EQ(r.exit_code, 2) << set;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
  const auto ekf = run_cli({"run", "scenarios/explore-frontier-lidar-map1.yaml", "--set",
                            "behaviour.estimation.slam_voxel_m=0.05", "--out",
                            make_temp_dir("slam_bad_kind"), "--quiet"});
  EXPECT_EQ(ekf.exit_code, 2);
  EXPECT_NE(ekf.err.find("applies to kind slam only"), std::string::npos) << ekf.err;
}

}  // namespace
}  // namespace swarmmap::test

// behaviour.estimation.scan_to_map through the CLI: bad values are one line naming file, line and
// key with exit 2; a short ToF run with it on writes the key back to scenario.resolved.yaml and
// its counts to metrics.json. `swarmmap study slam`: a small set (map 1, 20 s, one profile)
// writes study.csv with the documented columns, one row per case in order, the scan-to-map
// counts only on the ekf+scan_to_map row, the same files for --jobs 1 and 2; bad options exit 2.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "cli_harness.hpp"

namespace swarmmap::test {
namespace {

namespace fs = std::filesystem;

// A ToF robot on map 1; the estimation block on line 6.
std::string scenario(const std::string& estimation) {
  return "world: " + repo_root() +
         "/worlds/thesis-map1.yaml\nduration_s: 2\nrobots:\n"
         "  - {name: r0, profile: pololu-3pi-plus, start: section1}\nbehaviour:\n  estimation: " +
         estimation + "\n  mapping: {kind: occupancy_grid}\n";
}

void expect_rejected(const std::string& estimation, const std::string& key_and_what) {
  const std::string dir = make_temp_dir("s2mbad");
  std::ofstream(dir + "/bad.yaml") << scenario(estimation);
  const auto r = run_cli({"run", dir + "/bad.yaml", "--out", dir + "/out", "--quiet"});
  EXPECT_EQ(r.exit_code, 2) << estimation;
  EXPECT_NE(r.err.find("bad.yaml:6: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(key_and_what), std::string::npos)
      << "want: " << key_and_what << "\ngot: " << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(fs::exists(dir + "/out"));
}

TEST(ScanToMapKeys, BadValuesAreOneLineAndExit2) {
  expect_rejected("{kind: ekf, scan_to_map: {enabled: true, window: 1}}",
                  "unknown key 'window' in 'behaviour.estimation.scan_to_map'");
  expect_rejected("{kind: ekf, scan_to_map: {window_s: 0}}",
                  "behaviour.estimation.scan_to_map.window_s: value 0 is out of range [0.05, 10]");
  expect_rejected("{kind: ekf, scan_to_map: {min_returns: 2}}",
                  "behaviour.estimation.scan_to_map.min_returns: value 2 is out of range");
  expect_rejected("{kind: ekf, scan_to_map: {min_score: 1.5}}",
                  "behaviour.estimation.scan_to_map.min_score: value 1.5 is out of range [0, 1]");
  expect_rejected("{kind: ekf, scan_to_map: {max_std_m: -1}}",
                  "behaviour.estimation.scan_to_map.max_std_m: value -1 is out of range");
  expect_rejected("{kind: ekf, scan_to_map: {search_angular_rad: x}}",
                  "behaviour.estimation.scan_to_map.search_angular_rad: expected a number");
  expect_rejected("{kind: ekf, scan_to_map: {enabled: sometimes}}",
                  "behaviour.estimation.scan_to_map.enabled: expected a boolean");
  expect_rejected("{kind: ekf, scan_to_map: true}", "behaviour.estimation.scan_to_map");
  expect_rejected("{kind: wheel_odometry, scan_to_map: {enabled: true}}",
                  "behaviour.estimation.scan_to_map: applies to kind ekf only (kind is "
                  "'wheel_odometry')");
}

TEST(ScanToMapKeys, WrittenBackAndCountedInMetrics) {
  const std::string dir = make_temp_dir("s2mrun");
  std::ofstream(dir + "/s.yaml") << scenario(
      "{kind: ekf, scan_to_map: {enabled: true, window_s: 0.5, min_returns: 5}}");
  const auto r = run_cli({"run", dir + "/s.yaml", "--out", dir + "/out", "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string resolved = slurp(dir + "/out/scenario.resolved.yaml");
  for (const char* k :
       {"scan_to_map:", "enabled: true", "window_s: 0.5", "min_returns: 5",
        "search_linear_m:", "search_angular_rad:", "min_score:", "max_std_m:", "fuse: true"})
    EXPECT_NE(resolved.find(k), std::string::npos) << k << "\n" << resolved;
  const auto m = read_metrics(dir + "/out");
  const auto& s = m["robots"][0]["scan_to_map"];
  ASSERT_TRUE(s.is_object()) << m.dump(2);
  // 2 s (the last frame at 1.99 s) in windows of 0.5 s: they close at 0.5, 1.0 and 1.5 s.
  EXPECT_EQ(s["windows"].get<int>(), 3);
  const int sum = s["accepted"].get<int>() + s["few_returns"].get<int>() + s["no_map"].get<int>() +
                  s["poor_score"].get<int>() + s["degenerate"].get<int>() + s["gated"].get<int>();
  EXPECT_EQ(sum, 3);
  // Six sensors at 30 Hz: at most 6 x 16 returns in half a second.
  EXPECT_GT(s["mean_returns"].get<double>(), 0.0);
  EXPECT_LE(s["mean_returns"].get<double>(), 6.0 * 16);
  // Without the key, no scan_to_map block.
  std::ofstream(dir + "/t.yaml") << scenario("{kind: ekf}");
  ASSERT_EQ(run_cli({"run", dir + "/t.yaml", "--out", dir + "/out2", "--quiet"}).exit_code, 0);
  EXPECT_FALSE(read_metrics(dir + "/out2")["robots"][0].contains("scan_to_map"));
}

const char* kHeader =
    "estimator,profile,world,seed,time_limit_s,ran,ate_rmse_m,rpe_m_per_m,rpe_rad_per_m,"
    "map_accuracy,explored_fraction,collisions,distance_m,sim_time_s,end_reason,s2m_windows,"
    "s2m_accepted,s2m_gated,s2m_rejected,s2m_mean_returns,s2m_mean_innovation_m,"
    "s2m_mean_constrained,not_run";

std::vector<std::string> small_study(const std::string& out, const std::string& jobs) {
  return {"study",        "slam", "--out",  out,  "--profiles", "pololu-3pi-plus",
          "--time-limit", "20",   "--jobs", jobs, "--quiet"};
}

TEST(StudySlam, SmallSetWritesOneRowPerEstimatorAndTheSameFilesForAnyJobs) {
  const std::string a = make_temp_dir("slam1"), b = make_temp_dir("slam2");
  auto r = run_cli(small_study(a, "1"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ASSERT_EQ(run_cli(small_study(b, "2")).exit_code, 0);
  EXPECT_EQ(slurp(a + "/study.csv"), slurp(b + "/study.csv"));
  EXPECT_EQ(slurp(a + "/study.md"), slurp(b + "/study.md"));

  const auto csv = lines_of(slurp(a + "/study.csv"));
  ASSERT_GE(csv.size(), 4u);
  EXPECT_EQ(csv[0], kHeader);
  const std::size_t columns = csv_fields(kHeader).size();
  // The first three rows: odometry, ekf, ekf+scan_to_map (registered kinds follow).
  const std::vector<std::string> first{"odometry", "ekf", "ekf+scan_to_map"};
  for (std::size_t i = 1; i < csv.size(); ++i) {
    const auto f = csv_fields(csv[i]);
    ASSERT_EQ(f.size(), columns) << csv[i];
    if (i <= 3) {
      EXPECT_EQ(f[0], first[i - 1]);
    }
    EXPECT_EQ(f[1], "pololu-3pi-plus");
    EXPECT_EQ(f[2], "thesis-map1");
    EXPECT_EQ(f[3], "1");
    EXPECT_EQ(f[4], "20");
    if (f[5] != "true") continue;
    const double ate = std::stod(f[6]), acc = std::stod(f[9]), sim = std::stod(f[13]);
    EXPECT_GE(ate, 0.0);
    EXPECT_LT(ate, 1.0);
    EXPECT_GT(acc, 0.0);
    EXPECT_LE(acc, 1.0);
    EXPECT_GT(sim, 0.0);
    EXPECT_LE(sim, 21.0);
    // The scan-to-map counts only where it is on: 20 windows of 1 s (the last may not close
    // when the run stops at 20.01 s).
    if (f[0] == "ekf+scan_to_map") {
      EXPECT_GE(std::stoi(f[15]), 19) << csv[i];
      EXPECT_LE(std::stoi(f[15]), 20) << csv[i];
      EXPECT_EQ(std::stoi(f[16]) + std::stoi(f[17]) + std::stoi(f[18]), std::stoi(f[15]));
    } else {
      EXPECT_EQ(f[15], "") << csv[i];
    }
  }
  EXPECT_EQ(csv_fields(csv[3])[5], "true");  // the ring's robot runs scan_to_map
  const std::string md = slurp(a + "/study.md");
  EXPECT_NE(md.find("## Scan-to-map on the ToF ring"), std::string::npos);
  EXPECT_NE(md.find("| thesis-map1 | pololu-3pi-plus | ekf+scan_to_map | 1 |"), std::string::npos);
}

TEST(StudySlam, ALidarRobotDoesNotRunTheRingsScanToMap) {
  const std::string a = make_temp_dir("slam3");
  const auto r = run_cli({"study", "slam", "--out", a, "--profiles", "pololu-3pi-plus-lidar",
                          "--estimators", "ekf+scan_to_map", "--time-limit", "2", "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto csv = lines_of(slurp(a + "/study.csv"));
  ASSERT_EQ(csv.size(), 2u);
  const auto f = csv_fields(csv[1]);
  EXPECT_EQ(f[5], "false");
  EXPECT_NE(f.back().find("lidar robot"), std::string::npos) << csv[1];
}

TEST(StudySlam, BadOptionsAreOneLineAndExit2) {
  const std::string a = make_temp_dir("slam4");
  for (const std::vector<std::string>& extra :
       {std::vector<std::string>{"--estimators", "ukf"},
        {"--profiles", "roomba"},
        {"--worlds", "cave"},
        {"--set", "behaviour.estimation.scan_to_map.window_s=0"}}) {
    std::vector<std::string> args{"study", "slam", "--out", a, "--time-limit", "1", "--quiet"};
    args.insert(args.end(), extra.begin(), extra.end());
    const auto r = run_cli(args);
    EXPECT_EQ(r.exit_code, 2) << extra[1] << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(a + "/study.csv"));
  }
}

}  // namespace
}  // namespace swarmmap::test

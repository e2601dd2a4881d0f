// The complete missions through the CLI, as a user runs them: the thesis's three-robot team run
// to the checkpoint on map 1 and the single-robot return to the start (issue 5's figures), with
// placement noise so that the seeds really differ (the thesis lasers are noise-free).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli_harness.hpp"

namespace {

using swarmmap::test::expect_identical_runs;
using swarmmap::test::make_temp_dir;
using swarmmap::test::read_metrics;
using swarmmap::test::run_cli;
using swarmmap::test::slurp;

const std::vector<std::string> kNoise{"--set", "start_noise.position_m=0.015", "--set",
                                      "start_noise.yaw_rad=0.02"};

nlohmann::json run_mission(const std::string& scenario, int seed, const std::string& out,
                           std::vector<std::string> extra = {}) {
  std::vector<std::string> args{"run",   scenario, "--seed", std::to_string(seed),
                                "--out", out,      "--quiet"};
  args.insert(args.end(), kNoise.begin(), kNoise.end());
  args.insert(args.end(), extra.begin(), extra.end());
  const auto r = run_cli(args);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return read_metrics(out);
}

TEST(Mission, TeamReachesTheCheckpointWithoutRobotCollisions) {
  const std::string dir = make_temp_dir("team");
  int all_reached = 0;
  std::vector<double> first_lengths;
  for (int seed = 1; seed <= 10; ++seed) {
    const std::string out = dir + "/s" + std::to_string(seed);
    // Plots for the first seed only (they take longer than the run).
    std::vector<std::string> extra;
    if (seed > 1) extra = {"--set", "outputs.plots=false", "--set", "outputs.report=false"};
    const auto m = run_mission("scenarios/team-map1.yaml", seed, out, extra);
    ASSERT_EQ(m["robots"].size(), 3u);
    bool every = true;
    for (const auto& r : m["robots"]) {
      // The checkpoint is a 0.6 m disc at (-0.57, 1.14); reached = true pose inside it.
      every = every && r["goal_reached"].get<bool>();
      EXPECT_TRUE(r["merged_map"].get<bool>()) << "seed " << seed;
      EXPECT_EQ(r["robot_collisions_following"], 0) << "seed " << seed << " " << r["name"];
      EXPECT_GT(r["route_length_m"].get<double>(), 0.5);
      EXPECT_GT(r["driven_length_m"].get<double>(), 0.5);
      EXPECT_LT(r["tracking_rmse_m"].get<double>(), 0.05) << "seed " << seed;
      if (r["goal_reached"].get<bool>()) {
        EXPECT_LE(r["final_goal_distance_m"].get<double>(), 0.6);
        EXPECT_EQ(r["end_reason"], "reached");
        EXPECT_GT(r["time_to_goal_s"].get<double>(), 0.0);
      } else {
        EXPECT_FALSE(r["end_reason"].get<std::string>().empty());
      }
    }
    all_reached += every;
    first_lengths.push_back(m["robots"][0]["driven_length_m"].get<double>());
    // The radio carried three reports and three merged maps (no loss by default).
    EXPECT_EQ(m["radio"]["lost"], 0);
    EXPECT_GE(m["radio"]["delivered"].get<int>(), 6);
  }
  EXPECT_GE(all_reached, 9);
  // The seeds differ: not every run drove the same path.
  EXPECT_NE(*std::min_element(first_lengths.begin(), first_lengths.end()),
            *std::max_element(first_lengths.begin(), first_lengths.end()));
  // The first seed's report: the merged map with the three routes, and each robot's route.
  const std::string s1 = dir + "/s1";
  EXPECT_TRUE(std::filesystem::exists(s1 + "/plots/team_routes.png"));
  for (const char* r : {"r0", "r1", "r2"}) {
    EXPECT_TRUE(std::filesystem::exists(s1 + "/plots/route_" + std::string(r) + ".png"));
    EXPECT_TRUE(std::filesystem::exists(s1 + "/route_" + std::string(r) + ".csv"));
  }
  EXPECT_TRUE(std::filesystem::exists(s1 + "/merged_points.csv"));
  // The maps in ROS map_server format, which the world loaders read back (and `plan` plans on).
  for (const char* m : {"map_r0", "map_r1", "map_r2", "map_team"}) {
    EXPECT_TRUE(std::filesystem::exists(s1 + "/" + m + ".pgm")) << m;
    EXPECT_EQ(run_cli({"world", s1 + "/" + m + ".yaml", "--info"}).exit_code, 0) << m;
  }
  const std::string html = slurp(s1 + "/report.html");
  EXPECT_NE(html.find("team_routes.png"), std::string::npos);
  EXPECT_NE(html.find("reached the goal"), std::string::npos);
}

TEST(Mission, ReturnToStartEndsWithinTwentyCentimetres) {
  const std::string dir = make_temp_dir("return");
  int within = 0;
  for (int seed = 1; seed <= 10; ++seed) {
    const auto m =
        run_mission("scenarios/return-to-start-s1.yaml", seed, dir + "/s" + std::to_string(seed),
                    {"--set", "outputs.plots=false", "--set", "outputs.report=false"});
    const auto& r = m["robots"][0];
    // 10 minutes of exploring from section 1: the robot is far from its start by then.
    EXPECT_GT(r["route_length_m"].get<double>(), 2.0) << "seed " << seed;
    within += r["final_goal_distance_m"].get<double>() <= 0.2;
    EXPECT_EQ(r["goal_reached"].get<bool>(), r["final_goal_distance_m"].get<double>() <= 0.2);
  }
  EXPECT_GE(within, 9);
}

TEST(Mission, LossyRadioAndNoRadioStillEndEveryRobotWithAReason) {
  const std::string dir = make_temp_dir("radio");
  // Lossy, late radio: robots send again until answered.
  const auto lossy = run_mission("scenarios/team-map1.yaml", 1, dir + "/lossy",
                                 {"--set", "team.radio.loss_probability=0.5", "--set",
                                  "team.radio.latency_s=0.25", "--set", "outputs.plots=false"});
  EXPECT_GT(lossy["radio"]["lost"].get<int>(), 0);
  EXPECT_GT(lossy["radio"]["sent"].get<int>(), 6);  // some sent again
  // Out of range of the fusion node: the share phase times out, each robot plans on its own map.
  const auto alone =
      run_mission("scenarios/team-map1.yaml", 1, dir + "/alone",
                  {"--set", "team.radio.range_m=0.1", "--set", "outputs.plots=false"});
  EXPECT_EQ(alone["radio"]["delivered"], 0);
  EXPECT_GT(alone["radio"]["out_of_range"].get<int>(), 0);
  for (const auto& r : alone["robots"]) {
    EXPECT_FALSE(r["merged_map"].get<bool>());
    EXPECT_FALSE(r["end_reason"].get<std::string>().empty());
  }
  const std::string ev = slurp(dir + "/alone/events.jsonl");
  EXPECT_NE(ev.find("no merged map within the share phase"), std::string::npos);
}

TEST(Mission, SameSeedGivesIdenticalTeamRuns) {
  const std::string a = make_temp_dir("team-a"), b = make_temp_dir("team-b");
  for (const auto& out : {a, b})
    run_mission("scenarios/team-map1.yaml", 4, out,
                {"--set", "outputs.plots=false", "--set", "outputs.report=false"});
  expect_identical_runs(a, b,
                        {"trajectory.csv", "events.jsonl", "route_r2.csv", "merged_points.csv"});
}

}  // namespace

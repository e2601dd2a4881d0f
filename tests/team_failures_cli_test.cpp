// Failures injected into a dsct team run (issue 12 section 5, docs/team.md): bad failure keys
// are one line naming the file and line (exit 2, no run directory); a robot that dies is dropped
// and rejoins when it comes back; the radio degraded and a partition are logged and counted.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include "cli_harness.hpp"

namespace swarmmap::test {
namespace {

struct BadFailure {
  const char* name;
  const char* key;  // the YAML under team: (one or more lines, two-space indented)
  int line;         // the line the error names
  const char* says;
};

class TeamFailuresBadInput : public ::testing::TestWithParam<BadFailure> {};

TEST_P(TeamFailuresBadInput, IsOneLineNamingFileAndLine) {
  const BadFailure& b = GetParam();
  const std::string dir = make_temp_dir(std::string("team-fail-") + b.name);
  {
    std::ofstream f(dir + "/bad.yaml");
    f << "world: " << repo_root() << "/worlds/thesis-map1.yaml\n"                   // 1
      << "duration_s: 120\n"                                                        // 2
      << "robots:\n"                                                                // 3
      << "  - {name: r0, profile: pololu-3pi-plus, start: team, start_index: 0}\n"  // 4
      << "  - {name: r1, profile: pololu-3pi-plus, start: team, start_index: 1}\n"  // 5
      << "behaviour:\n"                                                             // 6
      << "  mapping: {kind: occupancy_grid}\n"                                      // 7
      << "team:\n"                                                                  // 8
      << "  protocol: dsct\n"                                                       // 9
      << b.key;                                                                     // 10...
  }
  const auto r = run_cli({"run", dir + "/bad.yaml", "--out", dir + "/out", "--quiet"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("bad.yaml:" + std::to_string(b.line)), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(b.says), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/out"));
}

INSTANTIATE_TEST_SUITE_P(
    Keys, TeamFailuresBadInput,
    ::testing::Values(
        BadFailure{"death-after-run", "  failures:\n    robot_dies: {robot: r1, at_s: 130}\n", 11,
                   "outside the run [0, 120 s]"},
        BadFailure{"kill-negative", "  failures:\n    master_killed: {at_s: -5}\n", 11, "at_s"},
        BadFailure{"back-after-run", "  failures:\n    master_killed: {at_s: 10, back_at_s: 121}\n",
                   11, "outside the run"},
        BadFailure{"unknown-robot", "  failures:\n    robot_dies: {robot: r7, at_s: 10}\n", 11,
                   "no robot 'r7' (robots: r0, r1)"},
        BadFailure{"unknown-in-partition",
                   "  failures:\n    partition: {from_s: 5, to_s: 10, group: [r0, rx]}\n", 11,
                   "no robot 'rx'"},
        BadFailure{"window-reversed",
                   "  failures:\n    radio_degraded: {from_s: 50, to_s: 20, loss_probability: "
                   "0.3}\n",
                   11, "from_s < to_s"},
        BadFailure{"unknown-key", "  failures:\n    robot_dies: {robot: r1, at: 10}\n", 11, "at"},
        BadFailure{"packet-below-header", "  radio:\n    packet_bytes: 13\n", 11, "packet_bytes"}),
    [](const auto& info) {
      std::string n = info.param.name;
      std::replace(n.begin(), n.end(), '-', '_');
      return n;
    });

// Events of one kind, in order (lines of events.jsonl).
std::vector<std::string> events_of(const std::string& dir, const std::string& kind) {
  std::vector<std::string> out;
  for (const std::string& line : lines_of(slurp(dir + "/events.jsonl")))
    if (line.find("\"" + kind + "\"") != std::string::npos) out.push_back(line);
  return out;
}

// r2 dies at 6 s and comes back at 12 s: master r0 drops it after one timeout and tells r1; back,
// r2 finds its master silent, then hears r0 and is accepted again.
TEST(TeamFailuresRun, ADeadRobotIsDroppedAndRejoinsWhenItComesBack) {
  const std::string dir = make_temp_dir("team-fail-death");
  const auto r = run_cli({"run", "scenarios/team-dsct-map1.yaml", "--out", dir + "/a", "--quiet",
                          "--set", "duration_s=20", "--set", "team.failures.robot_dies.robot=r2",
                          "--set", "team.failures.robot_dies.at_s=6", "--set",
                          "team.failures.robot_dies.back_at_s=12"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string a = dir + "/a";
  ASSERT_EQ(events_of(a, "failure_robot_dies").size(), 1u);
  EXPECT_NE(events_of(a, "failure_robot_dies")[0].find("\"t_s\":6.0,"), std::string::npos);
  const auto dropped = events_of(a, "team_member_dropped");
  ASSERT_EQ(dropped.size(), 2u);  // by master r0, and r1 hearing the Drop
  EXPECT_NE(dropped[0].find("\"robot\":\"r0\""), std::string::npos) << dropped[0];
  EXPECT_NE(dropped[0].find("other 2 "), std::string::npos) << dropped[0];
  ASSERT_EQ(events_of(a, "failure_robot_back").size(), 1u);
  // Accepted again by r0 after coming back (its first acceptance was at 1.53 s).
  const auto joined = events_of(a, "team_joined");
  ASSERT_EQ(joined.size(), 3u);
  EXPECT_NE(joined[2].find("\"robot\":\"r2\""), std::string::npos) << joined[2];
  EXPECT_NE(joined[2].find("other 0 "), std::string::npos) << joined[2];
  const auto m = read_metrics(a);
  const auto& d = m["failures"]["deaths"][0];
  EXPECT_EQ(d["robot"], "r2");
  EXPECT_EQ(d["was_master"], false);
  EXPECT_EQ(d["detected_by"], "r0");
  // r2's last heartbeat left at 5.5 s, read at 5.51 s: silent > 1.5 s at 7.02 s, dropped in
  // r0's first step after that (7.03 s: r0 steps before r2's slot each step).
  EXPECT_NEAR(d["time_to_detect_s"].get<double>(), 1.03, 1e-9);
  EXPECT_GT(d["area_cells"].get<long long>(), 1000);
  EXPECT_LE(d["area_reexplored_cells"].get<long long>(), d["area_cells"].get<long long>());
}

// A partition {r0} | {r1, r2} from 5 to 12 s: r1 masters the second star one timeout after the
// split; at the heal r1 hears r0 (smaller id), steps down, and everyone follows r0. The radio
// degraded from 14 to 18 s loses packets only then.
TEST(TeamFailuresRun, APartitionMakesTwoStarsThatMergeAndALossWindowLoses) {
  const std::string dir = make_temp_dir("team-fail-split");
  const auto r = run_cli(
      {"run", "scenarios/team-dsct-map1.yaml", "--out", dir + "/a", "--quiet", "--set",
       "duration_s=20", "--set", "team.failures.partition.from_s=5", "--set",
       "team.failures.partition.to_s=12", "--set", "team.failures.partition.group=[r0]", "--set",
       "team.failures.radio_degraded.from_s=14", "--set", "team.failures.radio_degraded.to_s=18",
       "--set", "team.failures.radio_degraded.loss_probability=0.3"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string a = dir + "/a";
  EXPECT_EQ(events_of(a, "failure_partition").size(), 3u);  // one per robot
  EXPECT_EQ(events_of(a, "failure_partition_healed").size(), 3u);
  const auto became = events_of(a, "team_became_master");
  ASSERT_EQ(became.size(), 2u);
  EXPECT_NE(became[1].find("\"robot\":\"r1\""), std::string::npos) << became[1];
  EXPECT_NE(became[1].find("\"t_s\":6.02"), std::string::npos) << became[1];
  const auto down = events_of(a, "team_stepped_down");
  ASSERT_EQ(down.size(), 1u);
  EXPECT_NE(down[0].find("\"robot\":\"r1\""), std::string::npos) << down[0];
  EXPECT_NE(down[0].find("\"t_s\":12.01"), std::string::npos) << down[0];
  EXPECT_EQ(events_of(a, "failure_radio_degraded").size(), 3u);
  EXPECT_EQ(events_of(a, "failure_radio_restored").size(), 3u);
  const auto radio = read_metrics(a)["radio"];
  // Out of range only across the partition (the radio otherwise reaches everywhere), lost only
  // in the loss window (the scenario's radio loses nothing).
  EXPECT_GT(radio["out_of_range"].get<long long>(), 0);
  EXPECT_GT(radio["lost"].get<long long>(), 0);
}

}  // namespace
}  // namespace swarmmap::test

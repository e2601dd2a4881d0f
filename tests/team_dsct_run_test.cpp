// team.protocol dsct in a run (scenarios/team-dsct-map1.yaml, docs/team.md): the star forms by
// election over the radio, every packet decodes, and the same seed gives the same outputs.
#include <gtest/gtest.h>

#include <string>

#include "cli_harness.hpp"

namespace swarmmap::test {
namespace {

TEST(TeamDsctRun, TheStarFormsOverTheRadioAndTheSameSeedGivesTheSameRun) {
  const std::string dir = make_temp_dir("team-dsct");
  for (const char* out : {"/a", "/b"}) {
    const auto r = run_cli({"run", "scenarios/team-dsct-map1.yaml", "--out", dir + out, "--quiet",
                            "--set", "duration_s=12"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  expect_identical_runs(dir + "/a", dir + "/b", {"events.jsonl", "trajectory.csv"});
  // No robot hears a smaller searching id for one timeout (1.5 s): r0 becomes master at 1.5 s,
  // r1 and r2 are accepted; nothing else happens on a lossless radio.
  int became = 0, joined = 0, member_joined = 0, other = 0;
  for (const std::string& line : lines_of(slurp(dir + "/a/events.jsonl"))) {
    // Protocol events only (an explorer goal's reason "team_targets" is not one).
    if (line.find("\"kind\":\"team_") == std::string::npos) continue;
    if (line.find("team_became_master") != std::string::npos) {
      ++became;
      EXPECT_NE(line.find("\"robot\":\"r0\""), std::string::npos) << line;
      EXPECT_NE(line.find("\"t_s\":1.5,"), std::string::npos) << line;
    } else if (line.find("team_joined") != std::string::npos) {
      ++joined;
    } else if (line.find("team_member_joined") != std::string::npos) {
      ++member_joined;
    } else if (line.find("team_master_changed") == std::string::npos) {
      ++other;
    }
  }
  EXPECT_EQ(became, 1);
  EXPECT_EQ(joined, 2);
  EXPECT_EQ(member_joined, 2);
  EXPECT_EQ(other, 0);
  const auto radio = read_metrics(dir + "/a")["radio"];
  ASSERT_TRUE(radio.contains("decode"));
  // Every delivered message is a team packet here, and each decodes.
  EXPECT_EQ(radio["decode"]["ok"], radio["delivered"]);
  for (const char* bad :
       {"truncated", "oversized", "unknown_version", "bad_checksum", "unknown_type", "malformed"})
    EXPECT_EQ(radio["decode"][bad], 0) << bad;
  EXPECT_GT(radio["bytes_sent_by_node"][1].get<long long>(), 0);  // r1 sends its grid
}

}  // namespace
}  // namespace swarmmap::test

namespace swarmmap::test {
namespace {

// The master killed at 10 s (team.failures.master_killed): r1, the next smallest id, is master
// within one timeout, inherits every known cell of r0's fused grid, and the same seed gives the
// same run (events, trajectories, metrics).
TEST(TeamDsctRun, TheMasterKilledIsReplacedWithinATimeoutKeepingTheFusedMap) {
  const std::string dir = make_temp_dir("team-dsct-kill");
  for (const char* out : {"/a", "/b"}) {
    const auto r =
        run_cli({"run", "scenarios/team-dsct-map1.yaml", "--out", dir + out, "--quiet", "--set",
                 "duration_s=20", "--set", "team.failures.master_killed.at_s=10"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  expect_identical_runs(dir + "/a", dir + "/b", {"events.jsonl", "trajectory.csv"});
  int killed = 0, became = 0, lost = 0;
  for (const std::string& line : lines_of(slurp(dir + "/a/events.jsonl"))) {
    if (line.find("\"failure_master_killed\"") != std::string::npos) {
      ++killed;
      EXPECT_NE(line.find("\"robot\":\"r0\""), std::string::npos) << line;
      EXPECT_NE(line.find("\"t_s\":10.0,"), std::string::npos) << line;
    }
    if (line.find("\"team_became_master\"") != std::string::npos) ++became;
    if (line.find("\"team_master_lost\"") != std::string::npos) ++lost;
  }
  EXPECT_EQ(killed, 1);
  EXPECT_EQ(became, 2);  // r0 at 1.5 s, r1 after the kill
  EXPECT_EQ(lost, 2);    // r1 and r2 both notice
  const auto m = read_metrics(dir + "/a");
  ASSERT_TRUE(m.contains("failures"));
  const auto& d = m["failures"]["deaths"][0];
  EXPECT_EQ(d["robot"], "r0");
  EXPECT_EQ(d["was_master"], true);
  EXPECT_EQ(d["new_master"], "r1");
  // Master heartbeats every 0.5 s from 1.5 s; the last one before the kill left at 9.5 s and
  // is read at 9.51 s (0.01 s control steps: delivered at the next step); silence longer than
  // the 1.5 s timeout is first seen at 11.02 s, and r1 elects itself in that step.
  EXPECT_NEAR(d["detected_s"].get<double>(), 11.02, 1e-9);
  EXPECT_NEAR(d["time_to_detect_s"].get<double>(), 1.02, 1e-9);
  EXPECT_NEAR(d["time_to_elect_s"].get<double>(), 1.02, 1e-9);
  EXPECT_LE(d["time_to_elect_timeouts"].get<double>(), 3.0);
  // Every known cell of r0's last fused grid is in r1's first one.
  EXPECT_GT(d["fused_known_cells"].get<long long>(), 10000);
  EXPECT_EQ(d["fused_cells_kept"], d["fused_known_cells"]);
  EXPECT_EQ(d["inherited_known_cells"], d["fused_known_cells"]);
  EXPECT_DOUBLE_EQ(d["fused_kept_fraction"].get<double>(), 1.0);
}

}  // namespace
}  // namespace swarmmap::test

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
    if (line.find("\"team_") == std::string::npos) continue;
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

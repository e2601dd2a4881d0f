// swarmmap study team: a tiny study (thesis map 1, teams of 1 and 2, 12 s runs, the failures at
// 4 s) writes study.csv with real numbers: one robot overlaps nothing and sends only
// membership packets, two robots overlap and send map deltas, the killed master is replaced
// within 3 heartbeat timeouts, 30 % loss loses packets; the same files for --jobs 1 and 2 and
// for a second study; bad options are one line and exit 2 with nothing written.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>

#include "cli_harness.hpp"

namespace swarmmap::test {
namespace {

namespace fs = std::filesystem;

const char* kHeader =
    "world,robots,variant,seed,time_limit_s,fail_at_s,t50_s,t90_s,explored_fraction,"
    "map_accuracy,overlap_cells,overlap_explored_cells,overlap_fraction,bytes_sent,"
    "bytes_per_robot,bytes_max_robot,radio_lost,collisions,alive,ended_explored,"
    "time_to_detect_s,time_to_elect_s,elect_timeouts,fused_known_cells,fused_cells_kept,"
    "kept_fraction,new_master,sim_time_s,ends";

std::vector<std::string> tiny_study(const std::string& out, const std::string& jobs) {
  return {"study",
          "team",
          "--out",
          out,
          "--worlds",
          "thesis-map1",
          "--robots",
          "1,2",
          "--failure-robots",
          "2",
          "--time-limit",
          "12",
          "--fail-at",
          "4",
          "--jobs",
          jobs,
          "--quiet"};
}

TEST(StudyTeam, TinyStudyWritesRealNumbersAndTheSameFilesForAnyJobs) {
  const std::string a = make_temp_dir("team1"), b = make_temp_dir("team2"),
                    c = make_temp_dir("team3");
  auto r = run_cli(tiny_study(a, "1"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("study team: 5 runs"), std::string::npos) << r.out;

  const auto csv = lines_of(slurp(a + "/study.csv"));
  ASSERT_EQ(csv.size(), 1u + 5);  // N=1 lossless; N=2 lossless, master_killed, loss30, robot_dead
  EXPECT_EQ(csv[0], kHeader);
  std::map<std::string, std::vector<std::string>> row;
  for (std::size_t i = 1; i < csv.size(); ++i) {
    const auto f = csv_fields(csv[i]);
    ASSERT_EQ(f.size(), 29u) << csv[i];
    EXPECT_EQ(f[0], "thesis-map1");
    EXPECT_EQ(f[3], "1");
    EXPECT_EQ(f[4], "12");
    row[f[1] + "/" + f[2]] = f;
    const double explored = std::stod(f[8]), accuracy = std::stod(f[9]);
    EXPECT_GT(explored, 0.0) << csv[i];
    EXPECT_LE(explored, 1.0);
    EXPECT_GT(accuracy, 0.5) << csv[i];
    EXPECT_LE(accuracy, 1.0);
    EXPECT_LE(std::stoll(f[10]), std::stoll(f[11]));  // overlap within the explored cells
    EXPECT_GT(std::stoll(f[11]), 0);
    EXPECT_NEAR(std::stod(f[27]), 12.0, 1.0 + 0.011) << csv[i];  // explored, or at the limit
  }
  ASSERT_EQ(row.size(), 5u);
  // One robot: nothing overlaps; it is master of a team of one and sends only join requests
  // (16 bytes each, while searching) and heartbeats (22 bytes every 0.5 s): no map deltas, so
  // less than 16 x 3 + 22 x (12 / 0.5 + 1) bytes.
  const auto& one = row["1/lossless"];
  EXPECT_EQ(one[10], "0");
  EXPECT_EQ(one[12], "0.0000");
  const long long one_bytes = std::stoll(one[13]);
  EXPECT_GT(one_bytes, 0);
  EXPECT_LE(one_bytes, 16 * 3 + 22 * 25);
  EXPECT_EQ(one[16], "0");  // lossless
  EXPECT_EQ(one[18], "1");
  EXPECT_TRUE(one[5].empty() && one[20].empty() && one[21].empty());
  // Two robots 0.3 m apart: their grids overlap, and they send map deltas (kilobytes).
  const auto& two = row["2/lossless"];
  EXPECT_GT(std::stoll(two[10]), 0);
  EXPECT_GT(std::stod(two[12]), 0.0);
  EXPECT_LT(std::stod(two[12]), 1.0);
  EXPECT_GT(std::stod(two[14]), 20.0 * one_bytes);
  EXPECT_EQ(two[16], "0");
  EXPECT_EQ(two[18], "2");
  // The master (r0) killed at 4 s: r1 takes over within 3 timeouts and keeps >= 99 % of the
  // fused map; one robot is left.
  const auto& killed = row["2/master_killed"];
  EXPECT_EQ(killed[5], "4");
  EXPECT_EQ(killed[18], "1");
  EXPECT_EQ(killed[26], "r1");
  ASSERT_FALSE(killed[22].empty());
  EXPECT_GT(std::stod(killed[22]), 0.0);
  EXPECT_LE(std::stod(killed[22]), 3.0);
  EXPECT_GT(std::stoll(killed[23]), 0);
  EXPECT_GE(std::stod(killed[25]), 0.99);
  EXPECT_GT(std::stod(killed[20]), 0.0);  // detected after the death, not before
  // 30 % loss loses receptions; the dead robot (r1, not the master) is detected, nobody elected.
  EXPECT_GT(std::stoll(row["2/loss30"][16]), 0);
  const auto& dead = row["2/robot_dead"];
  EXPECT_EQ(dead[18], "1");
  EXPECT_TRUE(dead[21].empty() && dead[26].empty());
  EXPECT_GT(std::stod(dead[20]), 0.0);

  const std::string md = slurp(a + "/study.md");
  EXPECT_NE(md.find("## Targets (issue 12)"), std::string::npos);
  EXPECT_NE(md.find("| thesis-map1 | master killed, 2 robots: new master within <= 3 heartbeat "
                    "timeouts | worst of 1 runs: "),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| thesis-map1 | 3 robots: T90 <= 0.5 x one robot's | no lossless run of 3"),
            std::string::npos)
      << md;

  // Deterministic: the same files byte for byte for 2 jobs, and for the same options again.
  r = run_cli(tiny_study(b, "2"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_cli(tiny_study(c, "1"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* f : {"study.csv", "coverage.csv", "study.md", "plots/t90_vs_robots.png",
                        "plots/bytes_vs_robots.png"}) {
    ASSERT_TRUE(fs::exists(a + "/" + f)) << f;
    EXPECT_EQ(slurp(a + "/" + f), slurp(b + "/" + f)) << f;
    EXPECT_EQ(slurp(a + "/" + f), slurp(c + "/" + f)) << f;
  }
  fs::remove_all(a);
  fs::remove_all(b);
  fs::remove_all(c);
}

void expect_bad_study(const std::vector<std::string>& extra, const std::string& needle) {
  const std::string out = make_temp_dir("team_bad");
  std::vector<std::string> args{"study", "team", "--out", out, "--quiet", "--time-limit", "2"};
  args.insert(args.end(), extra.begin(), extra.end());
  const auto r = run_cli(args);
  EXPECT_EQ(r.exit_code, 2) << needle << "\n" << r.err;
  EXPECT_NE(r.err.find(needle), std::string::npos) << r.err;
  EXPECT_EQ(r.err.rfind("swarmmap: error: ", 0), 0u) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_FALSE(fs::exists(out + "/study.md"));
  EXPECT_FALSE(fs::exists(out + "/study.csv"));
  fs::remove_all(out);
}

TEST(StudyTeam, BadOptionsAreOneLineAndExit2) {
  expect_bad_study({"--worlds", "thesis-map2"}, "no world named 'thesis-map2'");
  expect_bad_study({"--variants", "lossles"}, "no variant named 'lossles'");
  expect_bad_study({"--robots", "0"}, "--robots");
  expect_bad_study({"--failure-robots", "1"}, "--failure-robots");
  expect_bad_study({"--seeds", "0"}, "--seeds");
  expect_bad_study({"--jobs", "0"}, "--jobs");
  // The failures at the worlds' 25 s come after a 2 s limit; so does --fail-at 5.
  expect_bad_study({}, "thesis-map1: the failures at 25 s come after the time limit 2 s");
  expect_bad_study({"--fail-at", "5"}, "the failures at 5 s come after the time limit 2 s");
  expect_bad_study(
      {"--robots", "1", "--variants", "lossless", "--set", "behaviour.explorer.bogus=1"},
      "unknown key 'bogus'");
}

}  // namespace
}  // namespace swarmmap::test

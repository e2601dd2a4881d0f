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

}  // namespace
}  // namespace swarmmap::test

// The team mission (scenarios/team-dsct-mission-map1.yaml, `make run`, docs/team.md) driven
// through `swarmmap run`, shortened for CI: the master allocates frontiers over the radio, the
// master is killed at 10 s, r1 takes over within 3 heartbeat timeouts keeping the fused map, the
// robots explore alone until it allocates, exploring ends (here by the explore phase's shortened
// time) and every robot alive drives back to its start.
#include <gtest/gtest.h>

#include <map>
#include <string>

#include "cli_harness.hpp"

namespace swarmmap::test {
namespace {

TEST(TeamMission, TheMasterIsReplacedTheTeamCoordinatesAndTheSurvivorsReturnToStart) {
  const std::string dir = make_temp_dir("team-mission");
  const auto r = run_cli({"run", "scenarios/team-dsct-mission-map1.yaml", "--out", dir, "--quiet",
                          "--set", "duration_s=120", "--set", "behaviour.mission.0.duration_s=40",
                          "--set", "behaviour.mission.2.duration_s=80", "--set",
                          "team.failures.master_killed.at_s=10"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto m = read_metrics(dir);
  // The election: r0 (master) killed at 10 s, r1 master within 3 timeouts, >= 99 % kept.
  const auto& d = m["failures"]["deaths"][0];
  EXPECT_EQ(d["robot"], "r0");
  EXPECT_TRUE(d["was_master"].get<bool>());
  EXPECT_EQ(d["new_master"], "r1");
  EXPECT_LE(d["time_to_elect_timeouts"].get<double>(), 3.0);
  EXPECT_GE(d["fused_kept_fraction"].get<double>(), 0.99);
  // Coordination events: every robot follows master 0's allocation, then r1 and r2 explore alone
  // when r0 is lost, then follow master 1's.
  std::map<std::string, std::string> last;
  int coordinated_by_1 = 0, alone = 0;
  std::map<std::string, std::string> back;
  for (const std::string& line : lines_of(slurp(dir + "/events.jsonl"))) {
    const auto robot_at = line.find("\"robot\":\"");
    const std::string robot = robot_at == std::string::npos ? "" : line.substr(robot_at + 9, 2);
    if (line.find("\"exploration_coordinated\"") != std::string::npos) {
      if (line.find("master 1") != std::string::npos) ++coordinated_by_1;
      last[robot] = "coordinated";
    }
    if (line.find("\"exploration_alone\"") != std::string::npos) {
      ++alone;
      last[robot] = "alone";
    }
    if (line.find("\"navigation_end\"") != std::string::npos) back[robot] = line;
  }
  EXPECT_EQ(alone, 2);             // r1 and r2, once each
  EXPECT_EQ(coordinated_by_1, 2);  // r1 (itself) and r2
  EXPECT_EQ(last["r1"], "coordinated");
  EXPECT_EQ(last["r2"], "coordinated");
  // The end: exploring ended for r1 and r2 (at the shortened phase's end, or explored), and both
  // drove back to their starts (the goal `at: start`, within 0.2 m).
  for (const auto& rob : m["robots"]) {
    const std::string name = rob["name"];
    if (name == "r0") continue;
    const std::string why = rob["exploration_end"]["reason"];
    EXPECT_TRUE(why == "explored" || why == "time_up") << name << " " << why;
    ASSERT_TRUE(back.count(name)) << name;
    EXPECT_NE(back[name].find("\"detail\":\"reached\""), std::string::npos) << back[name];
  }
  EXPECT_EQ(back.count("r0"), 0u);  // dead robots do not drive back
}

}  // namespace
}  // namespace swarmmap::test

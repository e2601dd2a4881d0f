// team.failures (runner/team_failures.hpp): read strictly from its tables, written back whole,
// checked against the run (times, names), and every key in docs/team.md.
#include "runner/team_failures.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "core/error.hpp"

namespace swarmmap::runner {
namespace {

TEST(TeamFailures, ReadStrictlyAndWrittenBackWhole) {
  auto root = ConfigNode::parse(
      "f:\n  robot_dies: {robot: r1, at_s: 30, back_at_s: 50}\n  partition: {from_s: 5, to_s: "
      "9, group: [r0]}\n",
      "t.yaml");
  const TeamFailuresConfig c = team_failures_config_table().read_map(root.at("f"));
  EXPECT_EQ(c.robot_dies.robot, "r1");
  EXPECT_EQ(c.robot_dies.at_s, 30.0);
  EXPECT_EQ(c.robot_dies.back_at_s, 50.0);
  EXPECT_EQ(c.robot_dies.line, 2);
  EXPECT_EQ(c.partition.group, std::vector<std::string>{"r0"});
  EXPECT_EQ(c.partition.line, 3);
  EXPECT_EQ(c.master_killed.at_s, -1.0);
  EXPECT_TRUE(c.any());
  EXPECT_FALSE(TeamFailuresConfig{}.any());
  // Written back and read again: the same settings.
  const YAML::Node y = team_failures_config_table().to_yaml(c);
  auto again = ConfigNode::parse(YAML::Dump(y), "again.yaml");
  const TeamFailuresConfig d = team_failures_config_table().read_map(again);
  EXPECT_EQ(d.robot_dies.robot, "r1");
  EXPECT_EQ(d.robot_dies.back_at_s, 50.0);
  EXPECT_EQ(d.partition.to_s, 9.0);
  EXPECT_EQ(d.radio_degraded.loss_probability, -1.0);
  check_team_failures(d, 60.0, {"r0", "r1"}, "again.yaml");
  // The run's checks.
  EXPECT_THROW(check_team_failures(d, 40.0, {"r0", "r1"}, "x.yaml"), Error);  // back at 50 > 40
  EXPECT_THROW(check_team_failures(d, 60.0, {"r0", "r2"}, "x.yaml"), Error);  // no r1
  TeamFailuresConfig all = d;
  all.partition.group = {"r0", "r1"};
  EXPECT_THROW(check_team_failures(all, 60.0, {"r0", "r1"}, "x.yaml"), Error);  // nobody left
  auto bad = ConfigNode::parse("f: {master_killed: {at: 3}}\n", "t.yaml");
  EXPECT_THROW(team_failures_config_table().read_map(bad.at("f")), Error);
}

TEST(TeamFailures, EveryKeyIsInTheDocs) {
  std::ifstream in(std::string(SWARMMAP_ROOT) + "/docs/team.md");
  ASSERT_TRUE(in.good());
  std::stringstream text;
  text << in.rdbuf();
  const std::string doc = text.str();
  const std::string table = team_failures_markdown();
  std::istringstream rows(table);
  std::string row;
  int n = 0;
  while (std::getline(rows, row))
    if (++n > 2) {
      EXPECT_NE(doc.find(row), std::string::npos) << row << "\n(the table:\n" << table << ")";
    }
  EXPECT_EQ(n, 2 + 3 + 2 + 4 + 3);
}

}  // namespace
}  // namespace swarmmap::runner

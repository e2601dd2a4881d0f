// team.unknown_start_poses (and its alignment keys) and team.mlif: read strictly through their
// tables (team/team_merge_settings.hpp), written back to scenario.resolved.yaml, refused without
// the dsct protocol, and every row in docs/team.md.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "core/error.hpp"
#include "runner/scenario.hpp"

namespace swarmmap::runner {
namespace {

const std::string kHead =
    "world: worlds/thesis-map1.yaml\n"
    "robots:\n"
    "  - {name: r0, profile: thesis-webots, start: section1}\n"
    "behaviour: {mapping: {kind: occupancy_grid}}\n"
    "team:\n";

TEST(ScenarioTeamMerge, KeysAreReadStrictlyAndWrittenBack) {
  const Scenario s =
      parse_scenario(kHead +
                         "  protocol: dsct\n"
                         "  unknown_start_poses: true\n"
                         "  align_retry_s: 4\n"
                         "  align_min_omega: 0.9\n"
                         "  map_share_period_s: 1\n"
                         "  mlif: {enabled: true, age_out_s: 12, min_speck_m: 0.1}\n",
                     "s.yaml", SWARMMAP_ROOT);
  EXPECT_TRUE(s.team.merge.unknown_start_poses);
  EXPECT_EQ(s.team.merge.align_retry_s, 4.0);
  EXPECT_EQ(s.team.merge.align_min_omega, 0.9);
  EXPECT_EQ(s.team.merge.align_min_overlap_cells, 2000);  // the default
  EXPECT_EQ(s.team.merge.align_max_rotation_deg, 15.0);
  EXPECT_EQ(s.team.merge.align_confirmations, 2);
  EXPECT_EQ(s.team.merge.map_share_period_s, 1.0);
  EXPECT_TRUE(s.team.mlif.enabled);
  EXPECT_EQ(s.team.mlif.age_out_s, 12.0);
  EXPECT_EQ(s.team.mlif.min_speck_m, 0.1);
  EXPECT_EQ(s.team.mlif.body_radius_m, 0.05);
  const YAML::Node t = resolved_yaml(s)["team"];
  EXPECT_TRUE(t["unknown_start_poses"].as<bool>());
  EXPECT_EQ(t["align_retry_s"].as<double>(), 4.0);
  EXPECT_EQ(t["align_min_overlap_cells"].as<int>(), 2000);
  EXPECT_EQ(t["map_share_period_s"].as<double>(), 1.0);
  EXPECT_EQ(t["mlif"]["age_out_s"].as<double>(), 12.0);
  EXPECT_TRUE(t["mlif"]["enabled"].as<bool>());
  // Read back from the resolved file: the same settings.
  const Scenario again =
      parse_scenario(YAML::Dump(resolved_yaml(s)), "resolved.yaml", SWARMMAP_ROOT);
  EXPECT_TRUE(again.team.merge.unknown_start_poses);
  EXPECT_EQ(again.team.mlif.min_speck_m, 0.1);
}

TEST(ScenarioTeamMerge, BadValuesAndTheThesisProtocolAreRefusedAtTheirLine) {
  const auto error_of = [](const std::string& team) {
    try {
      parse_scenario(kHead + team, "s.yaml", SWARMMAP_ROOT);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error_of("  protocol: dsct\n  unknown_start_poses: maybe\n").find("s.yaml:7"),
            std::string::npos);
  EXPECT_NE(error_of("  protocol: dsct\n  align_min_omega: 1.5\n").find("align_min_omega"),
            std::string::npos);
  EXPECT_NE(error_of("  protocol: dsct\n  map_share_period_s: -1\n").find("s.yaml:7"),
            std::string::npos);
  EXPECT_NE(error_of("  protocol: dsct\n  mlif: {enable: true}\n").find("enable"),
            std::string::npos);
  // Every merge key, at its default value, is refused at its line without dsct.
  const YAML::Node defaults = team::team_merge_config_table().to_yaml(team::TeamMergeSettings{});
  for (const auto& row : team::team_merge_config_table().rows()) {
    const std::string line = "  " + row.key + ": " + defaults[row.key].as<std::string>() + "\n";
    const std::string e = error_of(line);
    EXPECT_NE(e.find("s.yaml:6"), std::string::npos) << line << e;
    EXPECT_NE(e.find("team." + row.key + " needs team.protocol: dsct"), std::string::npos)
        << line << e;
  }
  EXPECT_NE(error_of("  mlif: {enabled: true}\n").find("needs team.protocol: dsct"),
            std::string::npos);
  // The thesis's resolved file holds none of these keys (its outputs stay as they were).
  const Scenario thesis = parse_scenario(kHead + "  protocol: thesis\n", "s.yaml", SWARMMAP_ROOT);
  EXPECT_FALSE(resolved_yaml(thesis)["team"]["unknown_start_poses"]);
  EXPECT_FALSE(resolved_yaml(thesis)["team"]["mlif"]);
}

TEST(ScenarioTeamMerge, EveryKeyIsInTheDocs) {
  std::ifstream in(std::string(SWARMMAP_ROOT) + "/docs/team.md");
  ASSERT_TRUE(in.good());
  std::stringstream text;
  text << in.rdbuf();
  const std::string doc = text.str();
  int n = 0;
  for (const std::string& table :
       {team::team_merge_config_table().markdown(team::TeamMergeSettings{}, "team."),
        team::mlif_config_table().markdown(team::MlifSettings{}, "team.mlif.")}) {
    std::istringstream rows(table);
    std::string row;
    int k = 0;
    while (std::getline(rows, row))
      if (++k > 2) {
        ++n;
        EXPECT_NE(doc.find(row), std::string::npos) << row << "\n(the table:\n" << table << ")";
      }
  }
  EXPECT_EQ(n, 7 + 4);
}

}  // namespace
}  // namespace swarmmap::runner

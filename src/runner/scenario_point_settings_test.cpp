// Issue 14 item 11: the point map's ring radius and correction come from the robots' profiles
// unless the scenario sets them, and scenario.resolved.yaml writes them when the robots agree.
#include <gtest/gtest.h>

#include "runner/scenario.hpp"

namespace swarmmap::runner {
namespace {

std::string scenario(const std::string& robots, const std::string& mapping = "") {
  return "world: worlds/thesis-map1.yaml\nrobots:\n" + robots + mapping;
}

TEST(ScenarioPointSettings, TheThesisProfilesKeepFourCentimetresOthersNone) {
  const Scenario thesis =
      parse_scenario(scenario("  - {name: r0, profile: thesis-webots, start: section1}\n"),
                     "s.yaml", SWARMMAP_ROOT);
  EXPECT_DOUBLE_EQ(thesis.behaviour.mapping.points.correction_m, 0.04);
  EXPECT_DOUBLE_EQ(thesis.behaviour.mapping.points.ring_radius_m, 0.08);
  const YAML::Node ty = resolved_yaml(thesis);
  EXPECT_EQ(ty["behaviour"]["mapping"]["correction_m"].as<double>(), 0.04);
  EXPECT_EQ(ty["behaviour"]["mapping"]["ring_radius_m"].as<double>(), 0.08);

  const Scenario tof =
      parse_scenario(scenario("  - {name: r0, profile: pololu-3pi-plus, start: section1}\n"),
                     "s.yaml", SWARMMAP_ROOT);
  EXPECT_DOUBLE_EQ(tof.behaviour.mapping.points.correction_m, 0.0);
  EXPECT_DOUBLE_EQ(tof.behaviour.mapping.points.ring_radius_m, 0.045);

  // Both profiles in one team: each robot's extractor takes its own; the file lists neither.
  const Scenario mixed =
      parse_scenario(scenario("  - {name: r0, profile: thesis-webots, start: section1}\n"
                              "  - {name: r1, profile: pololu-3pi-plus, start: section6}\n"),
                     "s.yaml", SWARMMAP_ROOT);
  const YAML::Node my = resolved_yaml(mixed);
  EXPECT_FALSE(my["behaviour"]["mapping"]["correction_m"]);
  EXPECT_FALSE(my["behaviour"]["mapping"]["ring_radius_m"]);

  // A scenario's own value wins over the profile's.
  const Scenario set =
      parse_scenario(scenario("  - {name: r0, profile: pololu-3pi-plus, start: section1}\n",
                              "behaviour:\n  mapping: {correction_m: 0.04}\n"),
                     "s.yaml", SWARMMAP_ROOT);
  EXPECT_DOUBLE_EQ(set.behaviour.mapping.points.correction_m, 0.04);
}

}  // namespace
}  // namespace swarmmap::runner

// The scenario-level switch of the realistic motion model (docs/robot-profiles.md).
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "runner/scenario.hpp"

namespace swarmmap::runner {
namespace {

const char* kText =
    "world: worlds/thesis-map1.yaml\n"
    "robots:\n"
    "  - {name: r0, profile: thesis-webots, start: section1}\n"
    "  - {name: r1, profile: pololu-3pi-plus, start: section6}\n";

TEST(ScenarioMotionModel, ProfilesDecideUnlessTheRobotEntrySaysOtherwise) {
  const Scenario s = parse_scenario(kText, "s.yaml", SWARMMAP_ROOT);
  EXPECT_FALSE(s.robots[0].loaded.description.motion.enabled);  // thesis: exact wheels
  EXPECT_TRUE(s.robots[1].loaded.description.motion.enabled);   // the 3pi+: real wheels
  const YAML::Node y = resolved_yaml(s);
  EXPECT_FALSE(y["robots"][0]["motion_model"]);  // off: the resolved file is as before
  EXPECT_EQ(y["robots"][1]["motion_model"]["axle_scale"].as<double>(), 1.02);

  const Scenario on = parse_scenario(
      kText, "s.yaml", SWARMMAP_ROOT,
      {"robots.0.motion_model.enabled=true", "robots.1.motion_model.wheel_diameter_ratio=1.01"});
  EXPECT_TRUE(on.robots[0].loaded.description.motion.enabled);
  EXPECT_EQ(on.robots[0].loaded.description.motion.wheel_diameter_ratio, 1.002);  // default
  EXPECT_EQ(on.robots[1].loaded.description.motion.wheel_diameter_ratio, 1.01);
  EXPECT_EQ(on.robots[1].loaded.description.motion.axle_scale, 1.02);  // the profile's
}

TEST(ScenarioMotionModel, BadKeysAndValuesNameTheFileAndLine) {
  auto fails = [](const std::string& entry, const std::string& what) {
    const std::string text = std::string("world: worlds/thesis-map1.yaml\nrobots:\n") + entry;
    try {
      parse_scenario(text, "s.yaml", SWARMMAP_ROOT);
      ADD_FAILURE() << "accepted " << entry;
    } catch (const Error& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("s.yaml:3"), std::string::npos) << m;
      EXPECT_NE(m.find(what), std::string::npos) << m;
    }
  };
  fails("  - {profile: thesis-webots, start: section1, motion_model: {enable: true}}\n", "enable");
  fails("  - {profile: thesis-webots, start: section1, motion_model: {axle_scale: 0}}\n",
        "axle_scale");
  fails("  - {profile: thesis-webots, start: section1, motion_model: true}\n", "motion_model");
}

}  // namespace
}  // namespace swarmmap::runner

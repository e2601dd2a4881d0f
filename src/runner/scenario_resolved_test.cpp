// scenario.resolved.yaml is a scenario: for every shipped scenario, the resolved text read back
// (from another directory, as a run directory is) gives a scenario that resolves to the same
// text, with absolute world and profile paths, and YAML's .inf read as the radio's infinity.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "core/config.hpp"
#include "core/error.hpp"
#include "runner/scenario.hpp"

namespace swarmmap::runner {
namespace {

namespace fs = std::filesystem;

TEST(ResolvedScenario, EveryShippedScenarioReadsBackToItself) {
  int checked = 0;
  for (const auto& e : fs::recursive_directory_iterator(fs::path(SWARMMAP_ROOT) / "scenarios")) {
    if (e.path().extension() != ".yaml") continue;
    SCOPED_TRACE(e.path().string());
    const Scenario s = load_scenario(e.path().string(), {});
    const std::string text = to_yaml_text(resolved_yaml(s));
    // Read as a run directory's file would be: from a directory that is neither the scenario's
    // nor the repository.
    const Scenario back =
        parse_scenario(text, "/nonexistent/run/scenario.resolved.yaml", "/nonexistent/run", {});
    EXPECT_EQ(to_yaml_text(resolved_yaml(back)), text);
    EXPECT_TRUE(fs::path(back.world).is_absolute()) << back.world;
    EXPECT_EQ(back.world, fs::absolute(s.world).lexically_normal().string());
    EXPECT_TRUE(fs::exists(back.world));
    for (const ScenarioRobot& r : back.robots)
      EXPECT_TRUE(fs::path(r.loaded.path).is_absolute()) << r.loaded.path;
    EXPECT_EQ(back.seed, s.seed);
    EXPECT_EQ(back.dt_s, s.dt_s);
    EXPECT_EQ(back.team.radio.range_m, s.team.radio.range_m);
    ++checked;
  }
  EXPECT_GE(checked, 20);  // scenarios/, scenarios/thesis/, scenarios/study-explore/
}

TEST(ResolvedScenario, RadioRangeTakesYamlInfinityAndRefusesOtherNonNumbers) {
  const std::string head = std::string("world: ") + SWARMMAP_ROOT +
                           "/worlds/thesis-map1.yaml\nrobots:\n  - {start: section1}\n"
                           "team:\n  radio:\n    range_m: ";
  for (const char* inf : {".inf", ".Inf", ".INF", "+.inf"}) {
    const Scenario s = parse_scenario(head + inf + "\n", "s.yaml", "");
    EXPECT_TRUE(std::isinf(s.team.radio.range_m) && s.team.radio.range_m > 0) << inf;
  }
  EXPECT_DOUBLE_EQ(parse_scenario(head + "12.5\n", "s.yaml", "").team.radio.range_m, 12.5);
  for (const char* bad : {"-.inf", ".nan", "far", "-1"}) {
    try {
      (void)parse_scenario(head + bad + "\n", "s.yaml", "");
      ADD_FAILURE() << bad << " accepted";
    } catch (const Error& e) {
      EXPECT_EQ(e.line(), 6) << bad;
      EXPECT_NE(std::string(e.what()).find("range_m"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace swarmmap::runner

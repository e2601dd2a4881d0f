// The scenario's team.radio settings, read through sim::radio_config_table (docs/team.md).
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "runner/scenario.hpp"

namespace swarmmap::runner {
namespace {

const std::string kHead =
    "world: worlds/thesis-map1.yaml\n"
    "robots:\n"
    "  - {name: r0, profile: thesis-webots, start: section1}\n"
    "team:\n"
    "  radio:\n";

TEST(ScenarioTeamRadio, EveryTableKeyIsReadAndWrittenBack) {
  const Scenario s = parse_scenario(kHead +
                                        "    range_m: 3.5\n"
                                        "    jitter_s: 0.02\n"
                                        "    bandwidth_bytes_per_s: 125000\n"
                                        "    max_walls: 0\n"
                                        "    packet_bytes: 120\n"
                                        "    path_loss: {enabled: true, wall_loss_db: 7}\n",
                                    "s.yaml", SWARMMAP_ROOT);
  const sim::RadioConfig& r = s.team.radio;
  EXPECT_EQ(r.range_m, 3.5);
  EXPECT_EQ(r.jitter_s, 0.02);
  EXPECT_EQ(r.bandwidth_bytes_per_s, 125000.0);
  EXPECT_EQ(r.max_walls, 0);
  EXPECT_EQ(r.packet_bytes, 120);
  EXPECT_TRUE(r.path_loss.enabled);
  EXPECT_EQ(r.path_loss.wall_loss_db, 7.0);
  EXPECT_EQ(r.path_loss.exponent, 3.0);  // the default
  EXPECT_EQ(r.loss_probability, 0.0);

  // The resolved file holds every key of the table, and reads back to the same settings.
  const YAML::Node y = resolved_yaml(s)["team"]["radio"];
  for (const auto& row : sim::radio_config_table().rows()) EXPECT_TRUE(y[row.key]) << row.key;
  EXPECT_EQ(y["packet_bytes"].as<int>(), 120);
  EXPECT_EQ(y["path_loss"]["wall_loss_db"].as<double>(), 7.0);
  // Infinite values (the defaults of max_backlog_s and friends) are written as .inf, which
  // the strict reader refuses as not finite; the finite keys must read back as they were.
  YAML::Node finite;
  for (const auto& kv : y)
    if (kv.second.IsMap() || std::isfinite(kv.second.as<double>()))
      finite[kv.first.as<std::string>()] = kv.second;
  YAML::Emitter e;
  e << YAML::Flow << finite;
  const std::string head = kHead.substr(0, kHead.size() - std::string("  radio:\n").size());
  const Scenario again =
      parse_scenario(head + "  radio: " + e.c_str() + "\n", "s.yaml", SWARMMAP_ROOT);
  EXPECT_EQ(again.team.radio.packet_bytes, 120);
  EXPECT_EQ(again.team.radio.range_m, 3.5);
  EXPECT_EQ(again.team.radio.bandwidth_bytes_per_s, 125000.0);
  EXPECT_EQ(again.team.radio.jitter_s, 0.02);
  EXPECT_EQ(again.team.radio.max_walls, 0);
  EXPECT_TRUE(again.team.radio.path_loss.enabled);
  EXPECT_EQ(again.team.radio.path_loss.wall_loss_db, 7.0);
}

TEST(ScenarioTeamRadio, BadKeysAndValuesNameTheFileAndLine) {
  auto fails = [](const std::string& body, const std::string& what) {
    try {
      parse_scenario(kHead + body, "s.yaml", SWARMMAP_ROOT);
      ADD_FAILURE() << "accepted " << body;
    } catch (const Error& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("s.yaml:6"), std::string::npos) << m;
      EXPECT_NE(m.find(what), std::string::npos) << m;
    }
  };
  fails("    packet_bytes: 20\n", "packet_bytes");  // below header + one fragment byte
  fails("    loss_probability: 1.5\n", "loss_probability");
  fails("    max_wals: 0\n", "max_wals");
  fails("    path_loss: {enabled: true, exponant: 2}\n", "exponant");
}

}  // namespace
}  // namespace swarmmap::runner

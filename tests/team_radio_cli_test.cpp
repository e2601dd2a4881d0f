// The team's radio in a run (docs/team.md, docs/metrics.md): every counter of the radio in
// metrics.json, walls that block links when the scenario says so, and a packet size below the
// header refused with one line naming the file and line.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "cli_harness.hpp"

namespace swarmmap::test {
namespace {

TEST(TeamRadioCli, MetricsHoldEveryRadioCounterAndWallsBlockWhenAsked) {
  const std::string dir = make_temp_dir("team-radio");
  const auto open = run_cli({"run", "scenarios/team-map1.yaml", "--out", dir + "/open", "--quiet"});
  ASSERT_EQ(open.exit_code, 0) << open.err;
  const auto m = read_metrics(dir + "/open")["radio"];
  for (const char* k : {"sent", "delivered", "lost", "out_of_range", "blocked", "queue_dropped",
                        "bytes_sent", "bytes_delivered", "bytes_sent_by_node"})
    EXPECT_TRUE(m.contains(k)) << k;
  // Three robots and the fusion node; the radio reaches everywhere: nothing blocked or lost,
  // every byte sent is delivered (each message has one receiver), per node bytes add up.
  ASSERT_EQ(m["bytes_sent_by_node"].size(), 4u);
  std::int64_t sum = 0;
  for (const auto& b : m["bytes_sent_by_node"]) {
    EXPECT_GT(b.get<std::int64_t>(), 0);
    sum += b.get<std::int64_t>();
  }
  EXPECT_EQ(sum, m["bytes_sent"].get<std::int64_t>());
  EXPECT_EQ(m["blocked"], 0);
  EXPECT_EQ(m["lost"], 0);
  EXPECT_EQ(m["delivered"], m["sent"]);
  EXPECT_EQ(m["bytes_delivered"], m["bytes_sent"]);

  // No wall may be crossed: the fusion node in the middle of map 1 is behind walls for some
  // robot, so links are blocked (walls reach the medium only when they matter).
  const auto walled = run_cli({"run", "scenarios/team-map1.yaml", "--out", dir + "/walled",
                               "--quiet", "--set", "team.radio.max_walls=0"});
  ASSERT_EQ(walled.exit_code, 0) << walled.err;
  const auto w = read_metrics(dir + "/walled")["radio"];
  EXPECT_GT(w["blocked"].get<std::int64_t>(), 0);
  EXPECT_EQ(w["delivered"].get<std::int64_t>() + w["blocked"].get<std::int64_t>(),
            w["sent"].get<std::int64_t>());
}

TEST(TeamRadioCli, PacketSizeBelowTheHeaderIsOneLineNamingFileAndLine) {
  const std::string dir = make_temp_dir("team-radio-bad");
  {
    std::ofstream f(dir + "/bad.yaml");
    f << "world: " << repo_root() << "/worlds/thesis-map1.yaml\n"
      << "robots:\n"
      << "  - {name: r0, profile: thesis-webots, start: section1}\n"
      << "team:\n"
      << "  radio:\n"
      << "    packet_bytes: 14\n";
  }
  const auto r = run_cli({"run", dir + "/bad.yaml", "--out", dir + "/out", "--quiet"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("bad.yaml:6"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("packet_bytes"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/out"));
}

}  // namespace
}  // namespace swarmmap::test

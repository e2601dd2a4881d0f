// Issue 14 item 14: the thesis explorer's dithering is detected and reported, not changed: in a
// small world where its rules alternate -45 and +45 deg at one node, events.jsonl holds a
// dithering_start at that place and metrics.json a positive dithering_s; on thesis map 1 it
// never dithers and dithering_s is 0.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "cli_harness.hpp"

namespace swarmmap::test {
namespace {

std::vector<nlohmann::json> events_of(const std::string& dir, const std::string& kind) {
  std::vector<nlohmann::json> v;
  for (const std::string& l : lines_of(slurp(dir + "/events.jsonl"))) {
    const auto e = nlohmann::json::parse(l);
    if (e["kind"] == kind) v.push_back(e);
  }
  return v;
}

TEST(DitheringRun, TheThesisExplorerDithersInASmallBoxAndTheRunSaysWhereAndHowLong) {
  const std::string out = make_temp_dir("dithering-box");
  const auto r = run_cli({"run", "tests/data/dithering/box-1m-p2.yaml", "--out", out, "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto nodes = events_of(out, "node");
  ASSERT_GE(nodes.size(), 6u);
  // The rules as they are: every decision after the first alternates -45 and +45 deg, and the
  // robot stays within 2 cm of its first node.
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    EXPECT_LT(std::hypot(nodes[i]["x_m"].get<double>() - nodes[0]["x_m"].get<double>(),
                         nodes[i]["y_m"].get<double>() - nodes[0]["y_m"].get<double>()),
              0.02)
        << i;
    if (i > 0) {
      const std::string d = nodes[i]["detail"], prev = nodes[i - 1]["detail"];
      EXPECT_NE(d.substr(0, 8), prev.substr(0, 8)) << d;
      EXPECT_TRUE(d.rfind("turn 45 deg", 0) == 0 || d.rfind("turn -45 deg", 0) == 0) << d;
    }
  }
  const auto starts = events_of(out, "dithering_start");
  ASSERT_EQ(starts.size(), 1u);
  const auto& s = starts[0];
  EXPECT_DOUBLE_EQ(s["t_s"].get<double>(), nodes[5]["t_s"].get<double>());  // at the sixth node
  EXPECT_DOUBLE_EQ(s["x_m"].get<double>(), nodes[0]["x_m"].get<double>());  // the first's place
  EXPECT_DOUBLE_EQ(s["y_m"].get<double>(), nodes[0]["y_m"].get<double>());
  EXPECT_DOUBLE_EQ(s["data"]["since_s"].get<double>(), nodes[0]["t_s"].get<double>());
  EXPECT_EQ(s["data"]["nodes"].get<int>(), 6);
  EXPECT_TRUE(events_of(out, "dithering_end").empty());  // still at it when the run ends
  const auto m = read_metrics(out);
  const auto& r0 = m["robots"][0];
  EXPECT_DOUBLE_EQ(r0["dithering_s"].get<double>(),
                   nodes.back()["t_s"].get<double>() - nodes[0]["t_s"].get<double>());
  EXPECT_GT(r0["dithering_s"].get<double>(), 50.0);
  EXPECT_EQ(r0["dithering_episodes"].get<int>(), 1);
}

TEST(DitheringRun, AThesisRunOnMap1DoesNotDither) {
  const std::string out = make_temp_dir("dithering-map1");
  const auto r =
      run_cli({"run", "scenarios/thesis/p1-laser-s1-5min.yaml", "--out", out, "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto m = read_metrics(out);
  EXPECT_GT(m["robots"][0]["nodes"].get<int>(), 3);
  EXPECT_EQ(m["robots"][0]["dithering_s"].get<double>(), 0.0);
  EXPECT_EQ(m["robots"][0]["dithering_episodes"].get<int>(), 0);
  EXPECT_TRUE(events_of(out, "dithering_start").empty());
}

}  // namespace
}  // namespace swarmmap::test

// viewer.jsonl (src/runner/viewer_recording.hpp) as a run writes it: deterministic, its points
// add up to the brain's final obstacle points (points_<robot>.csv), its rays start on the robot.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli_harness.hpp"

namespace swarmmap::test {
namespace {

TEST(ViewerRecording, DeterministicAndConsistentWithTheRunFiles) {
  const std::string a = make_temp_dir("viewer-a"), b = make_temp_dir("viewer-b");
  for (const auto& out : {a, b})
    ASSERT_EQ(
        run_cli({"run", "scenarios/team-map1.yaml", "--duration", "40", "--out", out, "--quiet"})
            .exit_code,
        0);
  expect_identical_runs(a, b, {"viewer.jsonl", "trajectory.csv"});

  std::map<std::string, std::vector<std::array<double, 2>>> points;
  std::map<std::string, double> last_t;
  std::istringstream in(slurp(a + "/viewer.jsonl"));
  std::string line;
  std::map<std::string, std::vector<double>> ray_times;
  while (std::getline(in, line)) {
    const auto j = nlohmann::json::parse(line);
    const std::string robot = j["robot"];
    const double t = j["t_s"];
    EXPECT_GE(t, last_t[robot]);
    last_t[robot] = t;
    if (j["kind"] == "points") {
      auto& p = points[robot];
      ASSERT_LE(j["from"].get<std::size_t>(), p.size());
      p.resize(j["from"].get<std::size_t>());
      for (const auto& q : j["points"]) p.push_back({q[0].get<double>(), q[1].get<double>()});
    } else {
      ASSERT_EQ(j["kind"], "rays");
      ASSERT_EQ(j["rays"].size(), 6u);  // thesis-webots: six distance sensors
      for (const auto& r : j["rays"]) {
        ASSERT_EQ(r.size(), 5u);
        EXPECT_TRUE(r[4] == 0 || r[4] == 1);
      }
      ray_times[robot].push_back(t);
    }
  }
  // Every round(0.1 s / dt) steps from t = 0, for each robot, over the 40 s.
  ASSERT_EQ(ray_times.size(), 3u);
  for (const auto& [robot, ts] : ray_times) {
    ASSERT_GE(ts.size(), 400u) << robot;
    EXPECT_EQ(ts.front(), 0.0);
    const double period = ts[1] - ts[0];
    EXPECT_NEAR(period, 0.1, 0.005);
    for (std::size_t i = 1; i < ts.size(); ++i) EXPECT_NEAR(ts[i] - ts[i - 1], period, 1e-5);
    EXPECT_GT(ts.back() + period, 40.0 - 1e-6);
  }
  for (const std::string robot : {"r0", "r1", "r2"}) {
    std::istringstream csv(slurp(a + "/points_" + robot + ".csv"));
    std::getline(csv, line);  // header
    std::vector<std::array<double, 2>> want;
    while (std::getline(csv, line)) {
      const auto c = line.find(',');
      want.push_back({std::stod(line.substr(0, c)), std::stod(line.substr(c + 1))});
    }
    const auto& got = points[robot];
    ASSERT_EQ(got.size(), want.size()) << robot;
    for (std::size_t i = 0; i < want.size(); ++i) {
      EXPECT_NEAR(got[i][0], want[i][0], 1e-9) << robot << " point " << i;
      EXPECT_NEAR(got[i][1], want[i][1], 1e-9) << robot << " point " << i;
    }
  }
}

}  // namespace
}  // namespace swarmmap::test

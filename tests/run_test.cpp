// `swarmmap run` end to end: the run directory, invariants of a thesis run, determinism, and
// bad scenario files rejected with one line naming file and line (exit 2).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli_harness.hpp"

namespace swarmmap::test {
namespace {

TEST(Run, ThesisLaserRunWritesItsDirectoryAndHoldsItsInvariants) {
  const std::string out = make_temp_dir("run");
  const auto r = run_cli({"run", "scenarios/thesis/p2-laser-s1-60min.yaml", "--duration", "150",
                          "--out", out, "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* f : {"scenario.resolved.yaml", "metrics.json", "trajectory.csv", "events.jsonl",
                        "nodes_r0.csv", "points_r0.csv", "workspace_r0.csv"})
    EXPECT_TRUE(std::filesystem::exists(out + "/" + f)) << f;
  const auto m = read_metrics(out);
  EXPECT_DOUBLE_EQ(m["sim_time_s"].get<double>(), 150.0);
  const auto& r0 = m["robots"][0];
  for (const char* k :
       {"distance_m", "nodes", "collisions", "sections_entered", "thesis_error_pct_max",
        "position_error_m_max", "position_error_m_final", "drift_pct", "ate_rmse_m"})
    EXPECT_TRUE(r0.contains(k)) << k;
  // It starts in section 1, at its first step.
  ASSERT_FALSE(r0["sections_entered"].empty());
  EXPECT_EQ(r0["sections_entered"][0]["section"], "1");
  EXPECT_EQ(r0["sections_entered"][0]["first_entry_s"].get<double>(), 0.0);
  EXPECT_GT(r0["distance_m"].get<double>(), 3.0);  // up the 4 m corridor at least
  EXPECT_GT(r0["nodes"].get<int>(), 0);
  // Every trajectory value is finite; before the first collision the noiseless laser robot's
  // estimate stays within 2 cm of the truth (exact encoders and compass: only wheel slip and
  // the segment-heading mean remain).
  double first_collision = 1e9;
  for (const auto& j : read_events(out)) {
    if (j["kind"] == "collision")
      first_collision = std::min(first_collision, j["t_s"].get<double>());
  }
  std::istringstream tr(slurp(out + "/trajectory.csv"));
  std::string line;
  std::getline(tr, line);
  int rows = 0;
  while (std::getline(tr, line)) {
    std::vector<double> v;
    std::stringstream ls(line);
    std::string cell;
    int col = 0;
    while (std::getline(ls, cell, ',')) {
      if (col++ != 1) v.push_back(std::stod(cell));
    }
    ASSERT_EQ(v.size(), 9u) << line;
    for (double x : v) ASSERT_TRUE(std::isfinite(x)) << line;
    if (v[0] < first_collision) {
      EXPECT_LT(std::hypot(v[4] - v[1], v[5] - v[2]), 0.02) << line;
    }
    ++rows;
  }
  EXPECT_EQ(rows, 5000);  // 150 s / 3 ms / every 10 steps

  // Every section listed was really entered: some true position at or after its first-entry
  // time lies inside that section's polygon (sections from `swarmmap world --info`).
  const auto info = run_cli({"world", "worlds/thesis-map1.yaml", "--info"});
  ASSERT_EQ(info.exit_code, 0) << info.err;
  const auto world = nlohmann::json::parse(info.out);
  auto inside = [](const nlohmann::json& poly, double x, double y) {
    bool in = false;
    const std::size_t n = poly.size();
    for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
      const double xi = poly[i][0], yi = poly[i][1], xj = poly[j][0], yj = poly[j][1];
      if ((yi > y) != (yj > y) && x < xi + (y - yi) * (xj - xi) / (yj - yi)) in = !in;
    }
    return in;
  };
  for (const auto& entry : r0["sections_entered"]) {
    const std::string name = entry["section"];
    const double t0 = entry["first_entry_s"];
    const nlohmann::json* poly = nullptr;
    for (const auto& sec : world["sections"])
      if (sec["name"] == name) poly = &sec["polygon"];
    ASSERT_NE(poly, nullptr) << name;
    bool seen = false;
    std::istringstream t2(slurp(out + "/trajectory.csv"));
    std::getline(t2, line);
    while (!seen && std::getline(t2, line)) {
      std::vector<std::string> c;
      std::stringstream ls(line);
      for (std::string cell; std::getline(ls, cell, ',');) c.push_back(cell);
      if (std::stod(c[0]) + 1e-9 >= t0) seen = inside(*poly, std::stod(c[2]), std::stod(c[3]));
    }
    EXPECT_TRUE(seen) << "section " << name << " listed but never entered";
  }
  EXPECT_GE(r0["sections_entered"].size(), 2u);  // 150 s reach section 2 at the top of the corridor
  EXPECT_TRUE(std::filesystem::exists(out + "/report.html"));
  EXPECT_TRUE(std::filesystem::exists(out + "/plots/trajectory_r0.png"));
}

TEST(Run, SameSeedGivesIdenticalResults) {
  const std::string a = make_temp_dir("run-a"), b = make_temp_dir("run-b");
  for (const auto& out : {a, b})
    ASSERT_EQ(run_cli({"run", "scenarios/thesis/p1-sonar-s6-5min.yaml", "--duration", "90",
                       "--seed", "3", "--out", out, "--quiet"})
                  .exit_code,
              0);
  expect_identical_runs(a, b, {"trajectory.csv", "events.jsonl"});
  // The resolved scenario of a run is a scenario: run as it is, from another directory (its
  // world and profile paths do not depend on where the first run started), it gives the same
  // run, and resolves to the same file again.
  const std::string c = make_temp_dir("run-c"), elsewhere = make_temp_dir("run-cwd");
  const auto r =
      run_cli_in(elsewhere, {"run", a + "/scenario.resolved.yaml", "--out", c, "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_identical_runs(a, c,
                        {"trajectory.csv", "events.jsonl", "scenario.resolved.yaml", "viewer.jsonl",
                         "nodes_r0.csv", "points_r0.csv", "workspace_r0.csv", "map_r0.pgm"});
}

TEST(Run, TeamRunsResolvedScenarioRerunsIdenticallyFromAnyDirectory) {
  // A team run: three robots, the radio (range_m .inf, written as YAML's .inf), the fusion node,
  // routes planned on the merged map.
  const std::string a = make_temp_dir("team-a"), b = make_temp_dir("team-b");
  ASSERT_EQ(run_cli({"run", "scenarios/team-map1.yaml", "--out", a, "--quiet"}).exit_code, 0);
  const std::string resolved = slurp(a + "/scenario.resolved.yaml");
  EXPECT_NE(resolved.find("range_m: .inf"), std::string::npos) << resolved;
  const auto r = run_cli_in(make_temp_dir("team-cwd"),
                            {"run", a + "/scenario.resolved.yaml", "--out", b, "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_identical_runs(
      a, b,
      {"trajectory.csv", "events.jsonl", "scenario.resolved.yaml", "viewer.jsonl",
       "merged_points.csv", "map_team.pgm", "route_r0.csv", "route_r1.csv", "route_r2.csv"});
}

void expect_bad(const std::string& yaml, const std::string& needle,
                const std::vector<std::string>& extra = {}) {
  const std::string dir = make_temp_dir("bad");
  const std::string path = dir + "/bad.yaml";
  std::ofstream(path) << yaml;
  std::vector<std::string> args{"run", path, "--out", dir + "/out", "--quiet"};
  args.insert(args.end(), extra.begin(), extra.end());
  const auto r = run_cli(args);
  EXPECT_EQ(r.exit_code, 2) << yaml;
  EXPECT_NE(r.err.find(needle), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;  // one line
}

TEST(Run, BadScenariosAreRejectedWithFileAndLine) {
  const std::string world = repo_root() + "/worlds/thesis-map1.yaml";
  const std::string robot = "robots:\n  - {name: r0, profile: thesis-webots, start: section1}\n";
  expect_bad("world: " + world + "\n" + robot + "duraton_s: 5\n",
             "bad.yaml:4: unknown key 'duraton_s'");
  expect_bad("world: " + world + "\n" + robot + "duration_s: -5\n", "bad.yaml:4");
  expect_bad(
      "world: " + world + "\nrobots:\n  - {name: r0, profile: thesis-webots, start: nowhere}\n",
      "no start 'nowhere'");
  expect_bad("world: /no/such/world.yaml\n" + robot, "/no/such/world.yaml");
  expect_bad("world: " + world + "\n" + robot + "behaviour:\n  explorer: {prototype: 7}\n",
             "bad.yaml:5: behaviour.explorer.prototype");
  expect_bad("world: " + world + "\n" + robot + "behaviour:\n  mission: [{phase: scan}]\n",
             "bad.yaml:5: behaviour.mission[0]: mission phase 'scan' is not available");
  expect_bad(
      "world: " + world + "\n" + robot + "behaviour:\n  mission: [{phase: plan, duration_s: 3}]\n",
      "takes no duration_s");
  expect_bad("world: " + world + "\n" + robot +
                 "behaviour:\n  mission: [{phase: follow}]\n  goal: kitchen\n",
             "bad.yaml:6: behaviour.goal: world");
  expect_bad("world: " + world + "\n" + robot + "team:\n  radio: {loss_probability: 1.5}\n",
             "bad.yaml:5: team.radio.loss_probability");
  expect_bad("world: " + world + "\n" + robot + "start_noise: {position_m: -1}\n",
             "bad.yaml:4: start_noise.position_m");
  expect_bad("world: " + world + "\n" + robot, "unknown key 'bogus'", {"--set", "bogus=1"});
  expect_bad("robots: [}\n", "bad.yaml:1");
}

}  // namespace
}  // namespace swarmmap::test

// The outputs issue 10 adds to a run directory: rpe_m_per_m for every robot, and for
// occupancy-grid runs the coverage plot, each map's error plot, the team's merged grid scored as
// team.map, and for EKF robots the estimate plot; a thesis (point-map) run gets none of the files.
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include "cli_harness.hpp"

namespace swarmmap::test {
namespace {

namespace fs = std::filesystem;

// coverage.csv rows of one map: (t_s, explored_fraction).
std::vector<std::pair<double, double>> coverage_rows(const std::string& csv,
                                                     const std::string& map) {
  std::vector<std::pair<double, double>> rows;
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::istringstream f(line);
    std::string t, m, e;
    std::getline(f, t, ',');
    std::getline(f, m, ',');
    std::getline(f, e, ',');
    if (m == map) rows.emplace_back(std::stod(t), std::stod(e));
  }
  return rows;
}

TEST(RunOutputs, TeamGridRunScoresTheMergedMapAndDrawsEveryPlot) {
  const std::string out = make_temp_dir("teamgrid");
  const auto r = run_cli({"run", "scenarios/team-map1-grid.yaml", "--out", out, "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* f :
       {"map_team_grid.yaml", "map_team_grid.pgm", "coverage.csv", "plots/coverage.png",
        "plots/map_errors_r0.png", "plots/map_errors_r1.png", "plots/map_errors_r2.png",
        "plots/map_errors_team.png", "plots/estimate_r0.png", "plots/estimate_r1.png",
        "plots/estimate_r2.png", "map_r0.pgm"})
    EXPECT_TRUE(fs::exists(out + "/" + f)) << f;
  const std::string html = slurp(out + "/report.html");
  for (const char* f : {"plots/coverage.png", "plots/map_errors_team.png", "plots/estimate_r1.png"})
    EXPECT_NE(html.find(f), std::string::npos) << f;
  const auto m = read_metrics(out);
  ASSERT_TRUE(m.contains("team") && m["team"].contains("map"));
  const auto& team = m["team"]["map"];
  for (const char* k :
       {"map_accuracy", "map_known_cells", "occupied_precision", "occupied_recall",
        "explored_fraction", "false_free_cells", "false_occupied_cells", "t50_s", "t90_s"})
    EXPECT_TRUE(team.contains(k)) << k;
  // Three robots exploring different parts of map 1 for 2 minutes: together they know far more
  // of it than the best of them alone (single robots 0.39 to 0.74 on this seed; the team 0.98).
  double best = 0;
  for (const auto& rb : m["robots"]) {
    best = std::max(best, rb["map"]["explored_fraction"].get<double>());
    ASSERT_TRUE(rb["rpe_m_per_m"].is_number());
    // Exact wheels and an EKF on the compass: well under 1 cm per metre.
    EXPECT_LT(rb["rpe_m_per_m"].get<double>(), 0.01);
    EXPECT_GT(rb["rpe_m_per_m"].get<double>(), 0.0);
  }
  EXPECT_GT(team["explored_fraction"].get<double>(), best + 0.1);
  EXPECT_GE(team["map_accuracy"].get<double>(), 0.95);
  // coverage.csv has the team's curve at the same times as each robot's, and t50/t90 are the
  // first times at or above 0.5 / 0.9 of it.
  const std::string csv = slurp(out + "/coverage.csv");
  const auto tr = coverage_rows(csv, "team"), r0 = coverage_rows(csv, "r0");
  ASSERT_FALSE(tr.empty());
  ASSERT_EQ(tr.size(), r0.size());
  for (std::size_t i = 0; i < tr.size(); ++i) EXPECT_DOUBLE_EQ(tr[i].first, r0[i].first);
  const auto first_at = [&](double level) {
    for (const auto& [t, e] : tr)
      if (e >= level) return t;
    return -1.0;
  };
  ASSERT_TRUE(team["t50_s"].is_number() && team["t90_s"].is_number());
  EXPECT_NEAR(team["t50_s"].get<double>(), first_at(0.5), 1e-6);
  EXPECT_NEAR(team["t90_s"].get<double>(), first_at(0.9), 1e-6);
  EXPECT_NEAR(team["explored_fraction"].get<double>(), tr.back().second, 1e-6);
  // The same seed again: the same merged map and scores, bit for bit.
  const std::string again = make_temp_dir("teamgrid-again");
  ASSERT_EQ(run_cli({"run", "scenarios/team-map1-grid.yaml", "--out", again, "--quiet"}).exit_code,
            0);
  expect_identical_runs(out, again, {"coverage.csv", "map_team_grid.pgm", "map_team_grid.yaml"});
}

TEST(RunOutputs, ThesisRunHasRpeButNoGridOrEstimateFiles) {
  const std::string out = make_temp_dir("thesisout");
  const auto r = run_cli({"run", "scenarios/thesis/p2-laser-s1-60min.yaml", "--duration", "150",
                          "--out", out, "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto m = read_metrics(out);
  const auto& r0 = m["robots"][0];
  ASSERT_TRUE(r0["rpe_m_per_m"].is_number());
  EXPECT_GE(r0["rpe_m_per_m"].get<double>(), 0.0);
  EXPECT_FALSE(m.contains("team"));
  EXPECT_FALSE(r0.contains("map"));
  for (const char* f : {"coverage.csv", "plots/coverage.png", "plots/map_errors_r0.png",
                        "plots/estimate_r0.png", "map_team_grid.yaml"})
    EXPECT_FALSE(fs::exists(out + "/" + f)) << f;
}

}  // namespace
}  // namespace swarmmap::test

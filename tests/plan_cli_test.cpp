// `swarmmap plan` as a user runs it: lengths known from geometry on generated and written maps,
// the thesis semantics through the CLI, JSON keys, and bad input exiting 2.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_harness.hpp"

namespace swarmmap::test {
namespace {

nlohmann::json plan_json(std::vector<std::string> args) {
  const std::string dir = make_temp_dir("plan");
  args.insert(args.begin(), "plan");
  args.push_back("--json");
  args.push_back(dir + "/p.json");
  const auto r = run_cli(args);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(dir + "/p.json");
  nlohmann::json j = in ? nlohmann::json::parse(in) : nlohmann::json{};
  std::filesystem::remove_all(dir);
  return j;
}

TEST(PlanCli, EmptyRandomMapLengthsFromGeometry) {
  for (const char* algo : {"dijkstra", "astar", "jps"}) {
    const auto j =
        plan_json({"random:20x20:0:1", "--from", "0,0", "--to", "19,19", "--algo", algo});
    EXPECT_EQ(j["status"], "exact") << algo;
    EXPECT_NEAR(j["length_cells"].get<double>(), 19 * std::sqrt(2.0), 1e-9) << algo;
    EXPECT_NEAR(j["length_m"].get<double>(), 19 * std::sqrt(2.0), 1e-9) << algo;
    EXPECT_EQ(j["path"].size(), 20u) << algo;
    EXPECT_EQ(j["path"][0], nlohmann::json::array({0, 0}));
    EXPECT_EQ(j["path"][19], nlohmann::json::array({19, 19}));
    EXPECT_TRUE(j.contains("expansions") && j.contains("time_us"));
  }
  const auto d4 = plan_json({"random:20x20:0:1", "--from", "0,0", "--to", "19,19", "--algo",
                             "dijkstra", "--connectivity", "4"});
  EXPECT_NEAR(d4["length_cells"].get<double>(), 38.0, 1e-12);
  const auto t =
      plan_json({"random:20x20:0:1", "--from", "0,0", "--to", "19,7", "--algo", "thetastar"});
  EXPECT_NEAR(t["length_cells"].get<double>(), std::hypot(19.0, 7.0), 1e-9);
  EXPECT_EQ(t["path"].size(), 2u);
}

TEST(PlanCli, ThesisWorkspaceCsvBlockedGoalIsApproximateAndExitZero) {
  // 0.1 m cells; the goal (4,4) (north-east) is boxed in; the start (0,0) is blocked and
  // shifted to (1,1) as the thesis does.
  const std::string dir = make_temp_dir("plancsv");
  std::ofstream(dir + "/w.csv") << "0,0,0,1,0\n0,0,0,1,1\n0,0,0,0,0\n0,0,0,0,0\n1,0,0,0,0\n";
  const auto j = plan_json({dir + "/w.csv", "--from", "0,0", "--to", "4,4", "--algo", "dijkstra",
                            "--connectivity", "4", "--thesis-start-shift"});
  EXPECT_EQ(j["status"], "approximate");
  EXPECT_EQ(j["start_used"], nlohmann::json::array({1, 1}));
  // Closest reachable cells to (4,4): (2,4) and (4,2), distance 2, 4 moves from (1,1).
  EXPECT_NEAR(j["length_cells"].get<double>(), 4.0, 1e-12);
  EXPECT_NEAR(j["length_m"].get<double>(), 0.4, 1e-12);
  // Waypoints in metres: cell (1,1) centre at (0.15, 0.15).
  EXPECT_NEAR(j["waypoints_m"][0][0].get<double>(), 0.15, 1e-12);
  EXPECT_NEAR(j["waypoints_m"][0][1].get<double>(), 0.15, 1e-12);
  std::filesystem::remove_all(dir);
}

TEST(PlanCli, MovingAiMapInFileCoordinates) {
  const std::string dir = make_temp_dir("planmap");
  // File row 0 is y = 0: a wall across row 1 with a gap at x = 4.
  std::ofstream(dir + "/m.map") << "type octile\nheight 3\nwidth 5\nmap\n.....\n@@@@.\n.....\n";
  const auto j = plan_json({dir + "/m.map", "--from", "0,0", "--to", "0,2", "--algo", "astar"});
  EXPECT_EQ(j["status"], "exact");
  // 4 right, 2 down, 4 left: the diagonals round the wall end would touch its corner cell.
  EXPECT_NEAR(j["length_cells"].get<double>(), 10.0, 1e-12);
  std::filesystem::remove_all(dir);
}

TEST(PlanCli, StochasticPlannersAreSeededAndDeterministic) {
  for (const char* algo : {"aco", "pso"}) {
    const auto a = plan_json({"random:20x20:0.1:2", "--from", "1,1", "--to", "18,18", "--algo",
                              algo, "--seed", "9", "--thesis-start-shift"});
    const auto b = plan_json({"random:20x20:0.1:2", "--from", "1,1", "--to", "18,18", "--algo",
                              algo, "--seed", "9", "--thesis-start-shift"});
    EXPECT_EQ(a["path"], b["path"]) << algo;
    EXPECT_EQ(a["status"], "exact") << algo;
  }
}

TEST(PlanCli, InflationKeepsTheRouteOffTheWalls) {
  const auto plain =
      plan_json({"random:30x30:0.15:4", "--from", "0,0", "--to", "29,29", "--thesis-start-shift"});
  const auto infl = plan_json({"random:30x30:0.15:4", "--from", "0,0", "--to", "29,29",
                               "--thesis-start-shift", "--inflate", "0.4", "--cell-size", "1"});
  ASSERT_EQ(plain["status"], "exact");
  // With a 0.4-cell radius only obstacle cells themselves are inscribed, so a path still exists
  // but the cost pushes it away from obstacles: it is at least as long.
  ASSERT_EQ(infl["status"], "exact");
  EXPECT_GE(infl["length_cells"].get<double>(), plain["length_cells"].get<double>() - 1e-9);
}

TEST(PlanCli, BadInputExitsTwo) {
  const std::string dir = make_temp_dir("planbad");
  std::ofstream(dir + "/bad.csv") << "0,0\n0,7\n";
  std::ofstream(dir + "/bad.map") << "type octile\nheight 2\nwidth 2\nmap\n..\n.\n";
  struct Case {
    std::vector<std::string> args;
    std::string needle;
  };
  const std::vector<Case> cases{
      {{"plan", dir + "/bad.csv", "--from", "0,0", "--to", "1,1"}, "bad.csv:2"},
      {{"plan", dir + "/bad.map", "--from", "0,0", "--to", "1,1"}, "bad.map:6"},
      {{"plan", "random:20x20:0.1", "--from", "0,0", "--to", "1,1"}, "random"},
      {{"plan", "random:20x20:1.5:1", "--from", "0,0", "--to", "1,1"}, "density"},
      {{"plan", "random:20x20:0.1:1", "--from", "0;0", "--to", "1,1"}, "--from"},
      {{"plan", "random:20x20:0.1:1", "--from", "0.5,0", "--to", "1,1"}, "--from"},
      {{"plan", "random:20x20:0.1:1", "--from", "0,0", "--to", "1,1", "--algo", "bfs"}, "--algo"},
      {{"plan", "random:20x20:0.1:1", "--from", "0,0", "--to", "1,1", "--connectivity", "6"},
       "4 or 8"},
      {{"plan", "random:20x20:0.1:1", "--from", "0,0", "--to", "1,1", "--inflate", "-1"},
       "--inflate"},
      {{"plan", dir + "/missing.map", "--from", "0,0", "--to", "1,1"}, "missing.map"},
      {{"plan", dir + "/x.txt", "--from", "0,0", "--to", "1,1"}, "x.txt"},
  };
  for (const auto& c : cases) {
    const auto r = run_cli(c.args);
    EXPECT_EQ(r.exit_code, 2) << c.needle << ": " << r.err;
    EXPECT_NE(r.err.find(c.needle), std::string::npos) << r.err;
  }
  std::filesystem::remove_all(dir);
}

TEST(PlanCli, ThesisWorldInMetresWithBothViews) {
  // Thesis map 1 (5 m x 5 m arena): from section 6 (lower left) to the checkpoint (-0.57, 1.14).
  const std::string dir = make_temp_dir("planworld");
  const auto j = plan_json({repo_root() + "/worlds/thesis-map1.yaml", "--from", "-1.5,-2.0", "--to",
                            "-0.57,1.14", "--algo", "astar", "--inflate", "0.05", "--png",
                            dir + "/route.png", "--png3d", dir + "/route3d.png"});
  EXPECT_EQ(j["map_kind"], "world");
  ASSERT_EQ(j["status"], "exact");
  // The route cannot be shorter than the straight line between the two points (minus the
  // half-cell rounding of each end to a cell centre), and walls force a detour.
  const double straight = std::hypot(-0.57 + 1.5, 1.14 + 2.0);
  EXPECT_GT(j["length_m"].get<double>(), straight - 0.1);
  const auto& w = j["waypoints_m"];
  EXPECT_NEAR(w[0][0].get<double>(), -1.5, 0.05 + 1e-9);
  EXPECT_NEAR(w[0][1].get<double>(), -2.0, 0.05 + 1e-9);
  EXPECT_NEAR(w[w.size() - 1][0].get<double>(), -0.57, 0.05 + 1e-9);
  EXPECT_NEAR(w[w.size() - 1][1].get<double>(), 1.14, 0.05 + 1e-9);
  for (const char* f : {"/route.png", "/route3d.png"}) {
    std::ifstream in(dir + f, std::ios::binary);
    char magic[8] = {};
    in.read(magic, 8);
    EXPECT_EQ(std::string(magic + 1, 3), "PNG") << f;
    EXPECT_GT(std::filesystem::file_size(dir + f), 2000u) << f;
  }
  std::filesystem::remove_all(dir);
}

// An impossible start or goal is bad input (exit 2, README), and its status still reaches the
// JSON (tests/cli_hardening_test.cpp checks the reasons).
TEST(PlanCli, OutOfGridStartOrGoalIsAStatusAndExitsTwo) {
  const std::string dir = make_temp_dir("planout");
  auto r = run_cli(
      {"plan", "random:10x10:0:1", "--from", "0,0", "--to", "10,3", "--json", dir + "/g.json"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  const auto j = nlohmann::json::parse(slurp(dir + "/g.json"));
  EXPECT_EQ(j["status"], "invalid_goal");
  EXPECT_TRUE(j["path"].empty());
  r = run_cli(
      {"plan", "random:10x10:0:1", "--from", "-1,0", "--to", "3,3", "--json", dir + "/s.json"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(nlohmann::json::parse(slurp(dir + "/s.json"))["status"], "invalid_start");
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace swarmmap::test

// `swarmmap scen` on the Moving AI benchmarks: every arena problem exact for Dijkstra, A* and
// JPS; samples of maze512-1-0 and random512-10-0; Theta* never above the optimum; malformed
// files and problems outside the map exit 2 naming the line.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>

#include "cli_harness.hpp"

namespace swarmmap::test {
namespace {

std::string dataset(const std::string& name) {
  return repo_root() + "/../shared/datasets/movingai/" + name;
}

#define REQUIRE_DATASET(name)                  \
  if (!std::filesystem::exists(dataset(name))) \
  GTEST_SKIP() << "missing " << dataset(name) << " (../shared/datasets/movingai absent)"

nlohmann::json run_scen(const std::string& scen, const std::string& algo, int every = 1) {
  const std::string dir = make_temp_dir("scen");
  const auto r = run_cli({"scen", dataset(scen), "--algo", algo, "--every", std::to_string(every),
                          "--json", dir + "/s.json"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(dir + "/s.json");
  nlohmann::json j = nlohmann::json::parse(in);
  std::filesystem::remove_all(dir);
  return j;
}

TEST(ScenCli, ArenaEveryProblemExactForDijkstraAStarJps) {
  REQUIRE_DATASET("arena.map.scen");
  for (const char* algo : {"dijkstra", "astar", "jps"}) {
    const auto j = run_scen("arena.map.scen", algo);
    EXPECT_EQ(j["problems"], 130) << algo;
    EXPECT_EQ(j["mismatches"], 0) << algo;
    EXPECT_LT(j["max_abs_error"].get<double>(), 1e-4) << algo;
    EXPECT_GT(j["median_query_us"].get<double>(), 0) << algo;
  }
}

TEST(ScenCli, Maze512SampleExact) {
  REQUIRE_DATASET("maze512-1-0.map.scen");
  for (const char* algo : {"astar", "jps"}) {
    const auto j = run_scen("maze512-1-0.map.scen", algo, 40);
    EXPECT_EQ(j["problems"], 303) << algo;
    EXPECT_EQ(j["mismatches"], 0) << algo;
  }
  const auto d = run_scen("maze512-1-0.map.scen", "dijkstra", 400);
  EXPECT_EQ(d["problems"], 31);
  EXPECT_EQ(d["mismatches"], 0);
}

TEST(ScenCli, Random512SampleExact) {
  REQUIRE_DATASET("random512-10-0.map.scen");
  for (const char* algo : {"dijkstra", "astar", "jps"}) {
    const auto j =
        run_scen("random512-10-0.map.scen", algo, std::string(algo) == "dijkstra" ? 30 : 6);
    EXPECT_EQ(j["mismatches"], 0) << algo;
    EXPECT_GT(j["problems"].get<int>(), 50) << algo;
  }
}

TEST(ScenCli, ThetaStarNeverAboveTheOptimumOnArena) {
  REQUIRE_DATASET("arena.map.scen");
  const auto j = run_scen("arena.map.scen", "thetastar");
  EXPECT_EQ(j["mismatches"], 0);
  // Any-angle paths are shorter on open maps: reported under their own name, not as an error.
  EXPECT_GT(j["shorter_than_optimum_max"].get<double>(), 0.1);
  EXPECT_LT(j["max_abs_error"].get<double>(), 1e-4);
  EXPECT_EQ(j["length_errors"], 0);
}

// Failures are counted by status with their lines, apart from length errors, and make
// max_abs_error infinite (null in JSON, "inf (N failures)" on stdout) instead of being left out.
TEST(ScenCli, FailuresByStatusApartFromLengthErrors) {
  const std::string dir = make_temp_dir("scenfail");
  {
    // 7 x 5, the goal (5, 2) walled in; problem 2 is solvable, problems 1 and 3 are not.
    std::ofstream(dir + "/w.map") << "type octile\nheight 5\nwidth 7\nmap\n"
                                  << ".......\n....@@@\n....@.@\n....@@@\n.......\n";
    std::ofstream(dir + "/w.map.scen") << "version 1\n"
                                       << "0\tw.map\t7\t5\t0\t0\t5\t2\t5\n"
                                       << "0\tw.map\t7\t5\t0\t0\t3\t4\t5.24264069\n"
                                       << "0\tw.map\t7\t5\t1\t4\t5\t2\t4\n";
  }
  for (const char* algo : {"astar", "aco"}) {
    const auto r =
        run_cli({"scen", dir + "/w.map.scen", "--algo", algo, "--json", dir + "/s.json"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    std::ifstream in(dir + "/s.json");
    const auto j = nlohmann::json::parse(in);
    const std::string status = std::string(algo) == "aco" ? "no_path" : "approximate";
    EXPECT_EQ(j["problems"], 3) << algo;
    EXPECT_EQ(j["failures"], 2) << algo;
    EXPECT_EQ(j["failures_by_status"][status]["count"], 2) << algo << j.dump();
    EXPECT_EQ(j["failures_by_status"][status]["lines"], nlohmann::json::array({2, 4})) << algo;
    EXPECT_EQ(j["length_errors"], 0) << algo;
    EXPECT_EQ(j["mismatches"], 2) << algo;
    EXPECT_TRUE(j["max_abs_error"].is_null()) << algo;
    EXPECT_LT(j["max_abs_error_solved"].get<double>(), 1e-4) << algo;
    EXPECT_NE(r.out.find("failures_" + status + " 2 lines 2 4\n"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("max_abs_error inf (2 failures)\n"), std::string::npos) << r.out;
  }
  std::filesystem::remove_all(dir);
}

// The stochastic planners' parameters are options of scen and plan; bad values exit 2.
TEST(ScenCli, AcoAndPsoParametersOnTheCommandLine) {
  REQUIRE_DATASET("arena.map.scen");
  const std::string dir = make_temp_dir("scenparam");
  auto r = run_cli({"scen", dataset("arena.map.scen"), "--algo", "aco", "--every", "40",
                    "--aco-ants", "3", "--aco-iterations", "2", "--json", dir + "/a.json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_cli({"scen", dataset("arena.map.scen"), "--algo", "aco", "--every", "40", "--json",
               dir + "/b.json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream ia(dir + "/a.json"), ib(dir + "/b.json");
  const auto a = nlohmann::json::parse(ia), b = nlohmann::json::parse(ib);
  // 3 ants x 2 iterations walk far fewer steps than the default 20 x 60.
  EXPECT_LT(a["expansions"].get<double>() * 20, b["expansions"].get<double>());
  EXPECT_EQ(run_cli({"scen", dataset("arena.map.scen"), "--aco-ants", "0"}).exit_code, 2);
  EXPECT_EQ(run_cli({"scen", dataset("arena.map.scen"), "--pso-c1", "nan"}).exit_code, 2);
  r = run_cli({"plan", "random:30x30:0.1:3", "--from", "0,0", "--to", "29,29", "--algo", "pso",
               "--pso-particles", "10", "--pso-iterations", "20", "--pso-waypoints", "2"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(
      run_cli({"plan", "random:30x30:0.1:3", "--from", "0,0", "--to", "29,29", "--aco-rho", "0"})
          .exit_code,
      2);
  std::filesystem::remove_all(dir);
}

// Issue 14 item 21: on long routes through 10 % clutter (random512-10-0, every 200th problem:
// 9 problems, octile distances up to about 700 cells) ACO and PSO with their defaults solve
// every problem, within a stated factor of the optimum; PSO with the thesis's uniform
// initialisation (what PSO was before) fails most of them with no_path.
TEST(ScenCli, AcoAndPsoSolveLongRoutesWithinAFactorOfOptimal) {
  REQUIRE_DATASET("random512-10-0.map.scen");
  for (const auto& [algo, factor] : {std::pair{"aco", 1.15}, std::pair{"pso", 1.10}}) {
    const auto j = run_scen("random512-10-0.map.scen", algo, 200);
    EXPECT_EQ(j["problems"], 9) << algo;
    EXPECT_EQ(j["failures"], 0) << algo << j.dump();
    EXPECT_LE(j["length_over_optimal_max"].get<double>(), factor) << algo;
    EXPECT_GE(j["length_over_optimal_mean"].get<double>(), algo == std::string("aco") ? 1.0 : 0.9);
  }
  const std::string dir = make_temp_dir("scenpso");
  const auto r = run_cli({"scen", dataset("random512-10-0.map.scen"), "--algo", "pso", "--every",
                          "200", "--pso-init", "uniform", "--json", dir + "/u.json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(dir + "/u.json");
  const auto u = nlohmann::json::parse(in);
  EXPECT_GE(u["failures_by_status"]["no_path"]["count"].get<int>(), 5) << u.dump();
  std::filesystem::remove_all(dir);
}

TEST(ScenCli, MalformedFileAndOutsideProblemExitTwoWithTheLine) {
  REQUIRE_DATASET("arena.map");
  const std::string dir = make_temp_dir("scenbad");
  std::filesystem::copy_file(dataset("arena.map"), dir + "/arena.map");
  {
    std::ofstream(dir + "/bad.map.scen") << "version 1\n0\tarena.map\t49\t49\t19\t26\t19\t29\t3\n"
                                         << "0\tarena.map\t49\t49\t19\t26\t19\n";
    std::ofstream(dir + "/out.map.scen") << "version 1\n0\tarena.map\t49\t49\t19\t26\t19\t29\t3\n"
                                         << "0\tarena.map\t49\t49\t19\t26\t60\t29\t3\n";
    std::ofstream(dir + "/size.map.scen") << "version 1\n0\tarena.map\t50\t49\t19\t26\t19\t29\t3\n";
    std::ofstream(dir + "/nomap.map.scen") << "version 1\n0\tnone.map\t49\t49\t19\t26\t19\t29\t3\n";
  }
  auto r = run_cli({"scen", dir + "/bad.map.scen"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("bad.map.scen:3"), std::string::npos) << r.err;
  r = run_cli({"scen", dir + "/out.map.scen"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("out.map.scen:3"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("outside"), std::string::npos) << r.err;
  r = run_cli({"scen", dir + "/size.map.scen"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("size.map.scen:2"), std::string::npos) << r.err;
  r = run_cli({"scen", dir + "/nomap.map.scen"});
  EXPECT_EQ(r.exit_code, 2);
  r = run_cli({"scen", dir + "/arena.map", "--algo", "astar"});  // a .map is not a .scen
  EXPECT_EQ(r.exit_code, 2);
  r = run_cli({"scen", dir + "/out.map.scen", "--algo", "bfs"});
  EXPECT_EQ(r.exit_code, 2);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace swarmmap::test

// Issue 14 items 18 and 19 as a new user meets them: one option name for the cell size, one
// message for a missing file, one case style and one example in every --help, `swarmmap list`,
// the offset of a requested point from its cell's centre; progress only on a terminal, success
// said by `world --png`, and `plan` printing a summary instead of every cell.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>

#include "cli_harness.hpp"

namespace swarmmap::test {
namespace {

const std::vector<std::string> kCommands = {"run",  "serve", "study",  "probe",   "world",
                                            "plan", "scen",  "replay", "version", "list"};

TEST(CliConsistency, EveryCommandHelpEndsWithOneExampleOfItself) {
  for (const auto& c : kCommands) {
    const auto r = run_cli({c, "--help"});
    EXPECT_EQ(r.exit_code, 0) << c;
    EXPECT_NE(r.out.find("\nExample:\n  swarmmap " + c), std::string::npos) << c << r.out;
  }
}

// Option descriptions start in lower case in every command (proper names excepted).
TEST(CliConsistency, OptionHelpInOneCaseStyle) {
  const std::regex option_line(R"(^\s+-[^ ]*( [A-Z][A-Z_:.]*[^ ]*)?\s{2,}([A-Z][a-z]+))");
  const std::vector<std::string> names = {"Moving", "Kummerle", "Print", "Display"};
  for (const auto& c : kCommands) {
    const auto r = run_cli({c, "--help"});
    for (const auto& line : lines_of(r.out)) {
      std::smatch m;
      if (!std::regex_search(line, m, option_line)) continue;
      const std::string word = m[2];
      EXPECT_NE(std::find(names.begin(), names.end(), word), names.end()) << c << ": " << line;
    }
  }
  for (const char* s : {"thesis", "controllers", "explore", "slam"}) {
    const auto r = run_cli({"study", s, "--help"});
    EXPECT_EQ(r.out.find("Output directory"), std::string::npos) << s;
    EXPECT_NE(r.out.find("output directory"), std::string::npos) << s;
  }
}

TEST(CliConsistency, ListNamesWhatOtherCommandsTake) {
  auto r = run_cli({"list", "algorithms"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "dijkstra\nastar\njps\nthetastar\naco\npso\n");
  r = run_cli({"list", "profiles"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const std::string listed = "\n" + r.out;
  for (const std::string p : {"pololu-3pi-plus", "thesis-webots", "thesis-webots-sonar"}) {
    std::string want = "\n";
    want += p;
    want += '\n';
    EXPECT_NE(listed.find(want), std::string::npos) << r.out;
  }
  r = run_cli({"list", "worlds"});
  EXPECT_NE(r.out.find("worlds/thesis-map1.yaml\n"), std::string::npos) << r.out;
  r = run_cli({"list", "experiments"});
  EXPECT_EQ(lines_of(r.out).size(), 12u) << r.out;
  // Every listed experiment is one study thesis --only accepts: an unknown one is refused.
  r = run_cli({"list", "profile"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("lists: profiles, worlds, algorithms, experiments"), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("profiles"), std::string::npos) << r.err;
}

TEST(CliConsistency, CellSizeIsOneNameInWorldAndPlanWithCellKeptAsAlias) {
  if (!shared_present()) GTEST_SKIP() << "../shared absent";
  const std::string map = "../shared/datasets/movingai/arena.map";
  const auto a = run_cli({"world", map, "--cell-size", "0.5", "--info"});
  const auto b = run_cli({"world", map, "--cell", "0.5", "--info"});
  ASSERT_EQ(a.exit_code, 0) << a.err;
  EXPECT_EQ(a.out, b.out);
  const auto c = run_cli({"world", map, "--info"});
  EXPECT_NE(a.out, c.out);  // the cell size was taken (the default is 1 m)
  const auto p =
      run_cli({"plan", "random:10x10:0:1", "--from", "1,1", "--to", "3,3", "--cell", "0.5"});
  EXPECT_EQ(p.exit_code, 0) << p.err;
  EXPECT_NE(p.out.find("length_m 1.414214"), std::string::npos) << p.out;
}

TEST(CliConsistency, MissingFileIsOneMessageInEveryCommand) {
  const std::string dir = make_temp_dir("missing");
  const std::vector<std::vector<std::string>> cmds = {
      {"world", dir + "/none.yaml"},
      {"run", dir + "/none.yaml"},
      {"probe", dir + "/none.yaml", "--pose", "0,0,0"},
      {"plan", dir + "/none.map", "--from", "0,0", "--to", "1,1"},
      {"scen", dir + "/none.map.scen"},
      {"replay", dir + "/none.clf"},
      {"run", "scenarios/thesis/p1-laser-s1-5min.yaml", "--set",
       "robots.0.profile=" + dir + "/none.yaml", "--out", dir + "/r"},
  };
  for (const auto& c : cmds) {
    const auto r = run_cli(c);
    EXPECT_EQ(r.exit_code, 2) << c[0];
    EXPECT_NE(r.err.find("none."), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(": file does not exist"), std::string::npos) << c[0] << ": " << r.err;
  }
  std::filesystem::remove_all(dir);
}

TEST(CliConsistency, PlanReportsTheOffsetOfARequestedPointFromItsCellCentre) {
  const std::string dir = make_temp_dir("offset");
  const auto r = run_cli({"plan", "worlds/thesis-map1.yaml", "--from", "0.53,0.57", "--to",
                          "1.0,1.0", "--json", dir + "/p.json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(dir + "/p.json");
  const auto j = nlohmann::json::parse(in);
  const auto& w0 = j["waypoints_m"].front();
  const double expect = std::hypot(0.53 - w0[0].get<double>(), 0.57 - w0[1].get<double>());
  EXPECT_NEAR(j["from_offset_m"].get<double>(), expect, 1e-9);
  EXPECT_GT(expect, 0.0);
  EXPECT_LE(j["from_offset_m"].get<double>(), 0.1 * std::sqrt(0.5) + 1e-9);  // half a diagonal
  EXPECT_NE(r.out.find("from_offset_m "), std::string::npos) << r.out;
  const auto h = run_cli({"plan", "--help"});
  EXPECT_NE(h.out.find("metres (world files)"), std::string::npos) << h.out;
  std::filesystem::remove_all(dir);
}

TEST(CliProgress, PlanPrintsASummaryAndKeepsThePathInTheJson) {
  const std::string dir = make_temp_dir("plansum");
  const auto r = run_cli({"plan", "random:400x400:0:1", "--from", "0,0", "--to", "399,399",
                          "--json", dir + "/p.json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const auto& line : lines_of(r.out)) EXPECT_LT(line.size(), 120u) << line.substr(0, 200);
  EXPECT_NE(r.out.find("path 400 vertices, 0,0 .. 399,399"), std::string::npos) << r.out;
  std::ifstream in(dir + "/p.json");
  EXPECT_EQ(nlohmann::json::parse(in)["path"].size(), 400u);
  std::filesystem::remove_all(dir);
}

TEST(CliProgress, NoProgressInALogAndSuccessSaid) {
  if (!shared_present()) GTEST_SKIP() << "../shared absent";
  const std::string dir = make_temp_dir("progress");
  // stderr is a pipe here, as in a log: no percentages, no carriage returns.
  auto r = run_cli(
      {"run", "scenarios/thesis/p1-laser-s1-5min.yaml", "--duration", "20", "--out", dir + "/run"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err.find('%'), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find('\r'), std::string::npos);
  r = run_cli({"scen", "../shared/datasets/movingai/arena.map.scen", "--every", "10"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  r = run_cli({"world", "worlds/thesis-map1.yaml", "--png", dir + "/w.png"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "swarmmap: wrote " + dir + "/w.png\n");
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace swarmmap::test

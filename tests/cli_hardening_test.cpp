// Issue 14, items 8, 9, 15, 16, 17, 22, 23, 24 and 25: what a new user met at the command line,
// driven through the built swarmmap as they ran it. Every rejected input exits 2 with exactly one
// line on stderr, naming the source (file and line, or the flag) and holding no raw control byte.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_harness.hpp"

namespace swarmmap::test {
namespace {

// Exit 2, one stderr line holding every needle, no byte below 0x20 but the final newline, no
// DEL, and none of the avoid strings.
void expect_one_line_error(const CliResult& r, const std::vector<std::string>& needles,
                           const std::vector<std::string>& avoid = {}) {
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  for (std::size_t i = 0; i + 1 < r.err.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(r.err[i]);
    EXPECT_TRUE(c >= 0x20 && c != 0x7f) << "raw byte " << int(c) << " in: " << r.err;
  }
  for (const auto& n : needles) EXPECT_NE(r.err.find(n), std::string::npos) << n << "\n" << r.err;
  for (const auto& a : avoid) EXPECT_EQ(r.err.find(a), std::string::npos) << a << "\n" << r.err;
}

std::string write(const std::string& dir, const std::string& name, const std::string& text) {
  const std::string path = dir + "/" + name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

std::string map1_path() {
  return repo_root() + "/worlds/thesis-map1.yaml";
}
std::string scenario_head() {
  return "world: " + repo_root() + "/worlds/thesis-map1.yaml\n";  // line 1
}
const char* kRobots = "robots:\n  - {name: r0, profile: thesis-webots, start: section1}\n";

// A 4x3 ROS map (white free, black occupied) and its YAML with `extra` appended.
std::string ros_map(const std::string& dir, const std::string& yaml_body) {
  write(dir, "m.pgm", std::string("P5\n4 3\n255\n") + std::string(12, '\xff'));
  return write(dir, "m.yaml", "image: m.pgm\n" + yaml_body);
}

// --- item 8: an impossible start or goal -------------------------------------------------------

TEST(CliHardening, PlanImpossibleGoalOrStartExitsTwoWithTheReasonInTheJson) {
  const std::string dir = make_temp_dir("impossible");
  const auto run = [&](std::vector<std::string> args) {
    args.insert(args.begin(), "plan");
    args.push_back("--json");
    args.push_back(dir + "/p.json");
    std::filesystem::remove(dir + "/p.json");
    const auto r = run_cli(args);
    return std::make_pair(r, nlohmann::json::parse(slurp(dir + "/p.json"), nullptr, false));
  };
  {  // Goal 2 cells east of a 10x10 grid (x 0..9).
    const auto [r, j] = run({"random:10x10:0:1", "--from", "0,0", "--to", "11,3"});
    expect_one_line_error(r, {"--to '11,3': the goal is outside the grid by 2 cells in x and 0 "
                              "cells in y (the grid is 10x10 cells: x 0 .. 9, y 0 .. 9)"});
    EXPECT_EQ(j["status"], "invalid_goal");
    EXPECT_EQ(j["reason"],
              "outside the grid by 2 cells in x and 0 cells in y (the grid is 10x10 cells: x 0 .. "
              "9, y 0 .. 9)");
    EXPECT_NE(r.out.find("status invalid_goal\nreason outside the grid"), std::string::npos);
  }
  {  // Start west and south of it.
    const auto [r, j] = run({"random:10x10:0:1", "--from", "-1,-3", "--to", "3,3"});
    expect_one_line_error(r, {"--from '-1,-3': the start is outside the grid by 1 cells in x "
                              "and 3 cells in y"});
    EXPECT_EQ(j["status"], "invalid_start");
  }
  // Start and goal on walls of a Moving AI map (row 1 is a wall).
  write(dir, "m.map", "type octile\nheight 3\nwidth 5\nmap\n.....\n@@@@.\n.....\n");
  {
    const auto [r, j] = run({dir + "/m.map", "--from", "1,1", "--to", "0,2"});
    expect_one_line_error(r, {"--from '1,1': the start is blocked (an obstacle cell)"});
    EXPECT_EQ(j["status"], "invalid_start");
    EXPECT_EQ(j["reason"], "blocked (an obstacle cell)");
  }
  {  // Before: the search returned "approximate" towards a goal inside a wall, exit 0.
    const auto [r, j] = run({dir + "/m.map", "--from", "0,0", "--to", "2,1"});
    expect_one_line_error(r, {"--to '2,1': the goal is blocked (an obstacle cell)"});
    EXPECT_EQ(j["status"], "invalid_goal");
    EXPECT_TRUE(j["path"].empty());
  }
  {  // A world in metres: thesis map 1 rasterised at 0.1 m spans x -2.6 .. 2.6 m (the arena and
     // its walls, rounded out to whole cells): 3.5 is 0.9 m beyond it.
    const auto [r, j] =
        run({repo_root() + "/worlds/thesis-map1.yaml", "--from", "-1.5,-2.0", "--to", "3.5,0"});
    expect_one_line_error(r, {"--to '3.5,0': the goal is outside the grid by 0.900 m in x and "
                              "0.000 m in y (the grid spans x -2.600 .. 2.600 m, y -2.600 .. "
                              "2.600 m)"});
    EXPECT_EQ(j["status"], "invalid_goal");
  }
  std::filesystem::remove_all(dir);
}

// --- item 9: query time apart from set-up --------------------------------------------------------

TEST(CliHardening, PlanReportsQueryAndSetupTimesSeparately) {
  const std::string dir = make_temp_dir("plantime");
  const auto r = run_cli({"plan", "random:300x300:0.2:3", "--from", "0,0", "--to", "299,299",
                          "--algo", "jps", "--thesis-start-shift", "--json", dir + "/p.json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(slurp(dir + "/p.json"));
  ASSERT_TRUE(j.contains("time_us") && j.contains("setup_us"));
  EXPECT_GT(j["setup_us"].get<double>(), 0.0);  // a 300x300 map is generated and rasterised
  EXPECT_GT(j["time_us"].get<double>(), 0.0);
  EXPECT_FALSE(j.contains("reason"));  // only for an impossible start or goal
  EXPECT_NE(r.out.find("\nsetup_us "), std::string::npos) << r.out;
  std::filesystem::remove_all(dir);
}

// --- item 15: bad values are not accepted in silence ---------------------------------------------

TEST(CliHardening, BadOrIgnoredOptionValuesAreErrors) {
  const std::string dir = make_temp_dir("badvalues");
  const std::string yaml = ros_map(dir,
                                   "resolution: 0.1\norigin: [0, 0, 0]\nnegate: 0\n"
                                   "occupied_thresh: 0.65\nfree_thresh: 0.2\n");
  const std::string map1 = repo_root() + "/worlds/thesis-map1.yaml";
  for (const char* v : {"0", "-0.1", "nan", "inf"})
    expect_one_line_error(run_cli({"plan", map1, "--from", "0,0", "--to", "1,1", "--cell-size", v}),
                          {"--cell-size: '" + std::string(v) + "' is not a number > 0"});
  expect_one_line_error(run_cli({"plan", "random:20x20:0:1", "--from", "0,0", "--to", "5,5",
                                 "--algo", "jps", "--connectivity", "4"}),
                        {"--connectivity 4: jps moves 8-connected only"});
  expect_one_line_error(run_cli({"plan", "random:20x20:0:1", "--from", "0,0", "--to", "5,5",
                                 "--algo", "thetastar", "--corner-cutting"}),
                        {"--corner-cutting: thetastar never cuts corners"});
  expect_one_line_error(run_cli({"world", map1, "--cell", "0.5"}),
                        {"--cell-size: applies to Moving AI .map worlds only"});
  expect_one_line_error(run_cli({"world", yaml, "--size", "10x10"}),
                        {"--size: applies to bitmap worlds (.png, .pgm) only"});
  expect_one_line_error(
      run_cli({"plan", yaml, "--from", "0,0", "--to", "0.2,0.2", "--size", "4x3"}),
      {"--size '4x3': applies to bitmap worlds (.png, .pgm) only"});
  // The valid forms still run.
  EXPECT_EQ(run_cli({"world", yaml}).exit_code, 0);
  EXPECT_EQ(run_cli({"plan", "random:20x20:0:1", "--from", "0,0", "--to", "5,5", "--algo", "jps",
                     "--connectivity", "8"})
                .exit_code,
            0);
  std::filesystem::remove_all(dir);
}

// --- item 16: misspelt keys and names ------------------------------------------------------------

TEST(CliHardening, MisspeltRequiredKeysAreReportedAtTheirOwnLine) {
  const std::string dir = make_temp_dir("misspelt");
  const std::string yaml = ros_map(dir,
                                   "resolution: 0.1\norigin: [0, 0, 0]\nnegate: 0\n"
                                   "occupied_thresh: 0.65\nfree_tresh: 0.2\n");
  expect_one_line_error(run_cli({"world", yaml, "--info"}),
                        {"m.yaml:6: unknown key 'free_tresh' (did you mean 'free_thresh'?)"},
                        {"missing required key"});
  const std::string s =
      write(dir, "s.yaml",
            "wrld: " + repo_root() + "/worlds/thesis-map1.yaml\n" + "duration_s: 1\n" + kRobots);
  expect_one_line_error(run_cli({"run", s, "--out", dir + "/out", "--quiet"}),
                        {"s.yaml:1: unknown key 'wrld' (did you mean 'world'?)"});
  const std::string w =
      write(dir, "w.yaml", "arena: {size: [2, 2]}\ngoals:\n  home: {center: [0, 0], radus: 0.1}\n");
  expect_one_line_error(run_cli({"world", w, "--info"}),
                        {"w.yaml:3: unknown key 'radus'", "(did you mean 'radius'?)"});
  // A profile's required key, misspelt.
  std::string profile = slurp(repo_root() + "/profiles/thesis-webots.yaml");
  const std::size_t at = profile.find("  radius_m: 0.078");
  ASSERT_NE(at, std::string::npos);
  profile.replace(at, 17, "  radus_m: 0.078 ");
  // Its line in the profile (1-based), whatever lines come before it.
  const long line = 1 + std::count(profile.begin(), profile.begin() + static_cast<long>(at), '\n');
  const std::string p = write(dir, "p.yaml", profile);
  expect_one_line_error(run_cli({"probe", map1_path(), "--robot", p, "--pose", "0,0,0"}),
                        {"p.yaml:" + std::to_string(line) +
                         ": unknown key 'radus_m' in 'body' (did you mean 'radius_m'?)"});
  std::filesystem::remove_all(dir);
}

TEST(CliHardening, UnknownNamesListTheValidOnes) {
  expect_one_line_error(
      run_cli({"plan", "random:20x20:0:1", "--from", "0,0", "--to", "5,5", "--algo", "bfs"}),
      {"--algo: unknown algorithm 'bfs' (algorithms: dijkstra, astar, jps, thetastar, aco, pso)"});
  expect_one_line_error(
      run_cli({"plan", "random:20x20:0:1", "--from", "0,0", "--to", "5,5", "--algo", "astr"}),
      {"(did you mean 'astar'?)"});
  expect_one_line_error(
      run_cli({"study", "thesis", "--only", "nosuch"}),
      {"study thesis: no experiment named 'nosuch' (experiments: ", "p1-laser-s1"});
  expect_one_line_error(run_cli({"study", "foo"}),
                        {"swarmmap: error: study: unknown command 'foo' (commands: thesis, "
                         "controllers, explore, slam, team) (run 'swarmmap study --help' for usage)"},
                        {"A subcommand is required"});
  expect_one_line_error(run_cli({"study", "thesys"}), {"(did you mean 'thesis'?)"});
  expect_one_line_error(run_cli({"pln", "x"}), {"unknown command 'pln'", "(did you mean 'plan'?)"});
  // A behaviour kind from a registry.
  const std::string dir = make_temp_dir("kinds");
  const std::string s = write(
      dir, "s.yaml",
      scenario_head() + "duration_s: 1\n" + kRobots + "behaviour:\n  explorer: {kind: fronteir}\n");
  expect_one_line_error(
      run_cli({"run", s, "--out", dir + "/out", "--quiet"}),
      {"s.yaml:6:", "'fronteir' is not one of: thesis, frontier", "(did you mean 'frontier'?)"});
  std::filesystem::remove_all(dir);
}

// --- item 17: messages ---------------------------------------------------------------------------

TEST(CliHardening, MessagesNeverPrintMeaninglessBoundsOrRawBytes) {
  const std::string dir = make_temp_dir("messages");
  const std::string s = write(dir, "s.yaml", scenario_head() + "duration_s: 1\n" + kRobots);
  const auto r = run_cli({"run", s, "--duration", "-5", "--quiet", "--out", dir + "/out"});
  expect_one_line_error(r, {"--duration: '-5' is not a number >= 0"}, {"179769313486"});
  EXPECT_LT(r.err.size(), 200u) << r.err;
  // A YAML escape of a control character: the detail names it, escaped.
  const std::string b = write(dir, "b.yaml", std::string("name: \"a\\\x01\"\n") + kRobots);
  expect_one_line_error(run_cli({"run", b, "--quiet", "--out", dir + "/out"}),
                        {"b.yaml:1: YAML syntax error: unknown escape character: \\x01"});
  // Binary garbage as a scenario.
  std::string garbage = "\x1b[2J\x7f\r\x01\x02\x03: \x04\x05\n\x1b]0;title\x07\n";
  const std::string g = write(dir, "g.yaml", garbage);
  expect_one_line_error(run_cli({"run", g, "--quiet", "--out", dir + "/out"}), {"g.yaml"});
  // The same bytes in a Webots world.
  const std::string wbt =
      write(dir, "w.wbt", "#VRML_SIM R2023b utf8\nWorldInfo {\n  \x1b\x7f\n}\n");
  expect_one_line_error(run_cli({"world", wbt, "--info"}), {"w.wbt:3: ", "\\x1b"});
  std::filesystem::remove_all(dir);
}

// --- item 22: invalid UTF-8 ----------------------------------------------------------------------

TEST(CliHardening, InvalidUtf8InANameIsRejectedWhereItIsRead) {
  const std::string dir = make_temp_dir("utf8");
  const std::string w = write(dir, "w.yaml",
                              "name: \"ok\"\narena: {size: [2, 2]}\n"
                              "boxes:\n  - {name: caf\xe9, center: [0, 0], "
                              "size: [0.2, 0.2]}\n");
  expect_one_line_error(run_cli({"world", w, "--info"}),
                        {"w.yaml:4: boxes[0].name: text 'caf\\xe9' is not valid UTF-8 (byte 4)"});
  const std::string s =
      write(dir, "s.yaml",
            scenario_head() + "duration_s: 1\nrobots:\n" +
                "  - {name: \"caf\xe9\", profile: thesis-webots, start: section1}\n");
  const auto r = run_cli({"run", s, "--quiet", "--out", dir + "/out"});
  expect_one_line_error(r, {"s.yaml:4: robots[0].name: text 'caf\\xe9' is not valid UTF-8"});
  EXPECT_FALSE(std::filesystem::exists(dir + "/out"));
  // A Webots world's robot name.
  const std::string wbt =
      write(dir, "n.wbt", "#VRML_SIM R2023b utf8\nWorldInfo {\n  title \"caf\xe9\"\n}\n");
  expect_one_line_error(run_cli({"world", wbt, "--info"}), {"n.wbt:3: ", "not valid UTF-8"});
  std::filesystem::remove_all(dir);
}

// --- item 23: one error, one line ----------------------------------------------------------------

TEST(CliHardening, OneErrorIsOneEscapedShortLine) {
  const std::string dir = make_temp_dir("oneline");
  // A block scalar of 17 lines where a number belongs.
  std::string block = "seed: |\n";
  for (int i = 0; i < 17; ++i) block += "  line " + std::to_string(i) + " of a long text block\n";
  const std::string s = write(dir, "s.yaml", scenario_head() + block + kRobots);
  const auto r = run_cli({"run", s, "--quiet", "--out", dir + "/out"});
  // Cut at 60 characters (an escaped newline counts as one).
  expect_one_line_error(r, {"s.yaml:2: seed: expected an integer, got 'line 0 of a long text "
                            "block\\nline 1 of a long text block\\nline...'"});
  // A key crafted to move the cursor and clear the screen.
  const std::string k =
      write(dir, "k.yaml", scenario_head() + "duration_s: 1\n\"\\e[2J\\rseed\": 1\n" + kRobots);
  expect_one_line_error(run_cli({"run", k, "--quiet", "--out", dir + "/out"}),
                        {"k.yaml:3: unknown key '\\x1b[2J\\rseed'"});
  // CLI11's own errors: the usage hint on the same line, naming the command.
  expect_one_line_error(run_cli({"plan", "random:5x5:0:1", "--to", "1,1"}),
                        {"--from is required", "(run 'swarmmap plan --help' for usage)"});
  expect_one_line_error(run_cli({"world", "--nosuch", "x"}), {"(run 'swarmmap world --help'"});
  // A Webots string with newlines, quoted in an error.
  const std::string wbt = write(dir, "w.wbt",
                                "#VRML_SIM R2023b utf8\nWorldInfo {\n  coordinateSystem \"E\nN\nU"
                                "\"\n}\n");
  expect_one_line_error(run_cli({"world", wbt, "--info"}),
                        {"WorldInfo coordinateSystem 'E\\nN\\nU' is not supported"});
  std::filesystem::remove_all(dir);
}

// --- item 24: the right source -------------------------------------------------------------------

TEST(CliHardening, ErrorsNameTheFlagThatGaveTheValue) {
  const std::string dir = make_temp_dir("source");
  const std::string s = write(dir, "s.yaml", scenario_head() + "duration_s: 1\n" + kRobots);
  expect_one_line_error(
      run_cli({"run", s, "--set", "duration_s=1e9", "--quiet", "--out", dir + "/out"}),
      {"--set duration_s=1e9: duration_s: value 1000000000 is out of range [0, 10000000]"},
      {"s.yaml:"});
  expect_one_line_error(
      run_cli({"run", s, "--set", "outputs.mapz=true", "--quiet", "--out", dir + "/out"}),
      {"--set outputs.mapz=true: unknown key 'mapz' in 'outputs' (did you mean 'maps'?)"},
      {"s.yaml:"});
  expect_one_line_error(
      run_cli({"run", s, "--set", "robots.0.start_index=x", "--quiet", "--out", dir + "/out"}),
      {"--set robots.0.start_index=x: robots[0].start_index: expected an integer, got 'x'"});
  // The file's own fault is the file's, not the flag's.
  const std::string list = write(dir, "list.yaml", "- 1\n- 2\n");
  expect_one_line_error(run_cli({"run", list, "--duration", "5", "--quiet", "--out", dir + "/o"}),
                        {"list.yaml:1: expected a mapping of keys to values"}, {"--set"});
  // A flag's bad value names the flag, not the map.
  expect_one_line_error(run_cli({"world", map1_path(), "--cell", "nan"}),
                        {"--cell-size: 'nan' is not a number > 0"}, {"thesis-map1"});
  std::filesystem::remove_all(dir);
}

// --- item 25: duplicate keys, --duration nan -----------------------------------------------------

TEST(CliHardening, DuplicateKeysAreRejectedAtTheirSecondLine) {
  const std::string dir = make_temp_dir("dupkeys");
  const std::string s =
      write(dir, "s.yaml", scenario_head() + "duration_s: 10\n" + kRobots + "duration_s: 99999\n");
  expect_one_line_error(run_cli({"run", s, "--quiet", "--out", dir + "/out"}),
                        {"s.yaml:5: duplicate key 'duration_s' (first given at line 2)"});
  EXPECT_FALSE(std::filesystem::exists(dir + "/out"));
  const std::string w = write(dir, "w.yaml", "arena: {size: [2, 2], size: [3, 3]}\n");
  expect_one_line_error(run_cli({"world", w, "--info"}), {"w.yaml:1: duplicate key 'size'"});
  const std::string m = ros_map(dir,
                                "resolution: 0.1\norigin: [0, 0, 0]\nnegate: 0\n"
                                "occupied_thresh: 0.65\nfree_thresh: 0.2\nresolution: 5\n");
  expect_one_line_error(run_cli({"world", m, "--info"}),
                        {"m.yaml:7: duplicate key 'resolution' (first given at line 2)"});
  std::string profile = slurp(repo_root() + "/profiles/thesis-webots.yaml");
  const std::string p = write(dir, "p.yaml", profile + "control_step_s: 0.01\n");
  expect_one_line_error(run_cli({"probe", map1_path(), "--robot", p, "--pose", "0,0,0"}),
                        {"p.yaml:", "duplicate key 'control_step_s' (first given at line 3)"});
  std::filesystem::remove_all(dir);
}

TEST(CliHardening, NonFiniteDurationIsRejected) {
  const std::string dir = make_temp_dir("nanduration");
  const std::string s = write(dir, "s.yaml", scenario_head() + "duration_s: 1\n" + kRobots);
  for (const char* v : {"nan", "inf", "-inf", "1e400"})
    expect_one_line_error(run_cli({"run", s, "--duration", v, "--quiet", "--out", dir + "/out"}),
                          {"--duration: '" + std::string(v) + "' is not a number >= 0"});
  expect_one_line_error(
      run_cli({"run", s, "--set", "duration_s=.nan", "--quiet", "--out", dir + "/out"}),
      {"--set duration_s=.nan: duration_s: expected a finite number"});
  EXPECT_FALSE(std::filesystem::exists(dir + "/out"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace swarmmap::test

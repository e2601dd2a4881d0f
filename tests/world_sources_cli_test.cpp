// Issue 14, items 1, 2, 3 and 5, driven through the built swarmmap as a user would:
//  1 bitmap and Moving AI worlds in `probe` (--size, --resolution, --cell) and in scenarios
//    (`world: {file, size_m | resolution_m, boundary, cell_m}`), a stretched size warned, and
//    the resolved scenario rerunning identically from another directory;
//  2 a Webots world's E-puck PROTO placed as a start, run with the e-puck profile;
//  3 Stage .world files as worlds;
//  5 goals outside the world or in an obstacle refused at their line, start overlaps naming the
//    other robot and its line, and a Webots world without an arena taking any free pose.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_harness.hpp"

namespace swarmmap::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string write(const std::string& dir, const std::string& name, const std::string& text) {
  const std::string path = dir + "/" + name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

void expect_one_line_error(const CliResult& r, const std::vector<std::string>& needles) {
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  for (const auto& n : needles) EXPECT_NE(r.err.find(n), std::string::npos) << n << "\n" << r.err;
}

// A 10 x 10 picture, white but its west column (dark): with 0.1 m pixels on a 1 x 1 m size, the
// wall covers x in [-0.5, -0.4].
std::string west_wall_pgm(const std::string& dir) {
  std::string px;
  for (int row = 0; row < 10; ++row)
    for (int x = 0; x < 10; ++x) px += x == 0 ? '\0' : '\xff';
  return write(dir, "w.pgm", "P5\n10 10\n255\n" + px);
}

// The thesis robot's front laser ds_0 (one ray) is 0.08 m ahead of the centre; facing west from
// (0, 0) it hits the wall's east face.
double front_distance(const CliResult& r) {
  const json j = json::parse(r.out);
  return j["sensors"][0]["distance_m"].get<double>();
}

// --- item 1 -------------------------------------------------------------------------------------

TEST(WorldSources, ProbeTakesABitmapSizeOrResolutionAndAMovingAiCell) {
  const std::string d = make_temp_dir("probe-grid");
  const std::string pgm = west_wall_pgm(d);
  const std::vector<std::string> base{"probe",         pgm,      "--robot",
                                      "thesis-webots", "--pose", "0,0,3.14159265358979"};
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> a = base;
    a.insert(a.end(), extra.begin(), extra.end());
    return run_cli(a);
  };
  expect_one_line_error(with({}), {"w.pgm: a bitmap world needs its size in metres"});
  auto r = with({"--size", "1x1"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NEAR(front_distance(r), 0.4 - 0.08, 1e-9);
  r = with({"--resolution", "0.1"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NEAR(front_distance(r), 0.4 - 0.08, 1e-9);
  // Stretched across, as Stage does: the wall now covers x in [-1, -0.8]; a warning says so.
  r = with({"--size", "2x1"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NEAR(front_distance(r), 0.8 - 0.08, 1e-9);
  EXPECT_NE(r.err.find("stretches the 10 x 10 pixel image horizontally by 2"), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("2x2 or 1x1"), std::string::npos) << r.err;
  expect_one_line_error(with({"--size", "1x1", "--resolution", "0.1"}), {"not both"});
  expect_one_line_error(with({"--cell", "0.5"}), {"--cell-size: applies to Moving AI .map worlds"});

  // A Moving AI map, 4 x 4 cells, its west column blocked; 0.25 m cells: the map spans
  // [0, 1] x [0, 1], the wall x in [0, 0.25]; from (0.6, 0.5) facing west: 0.35 - 0.08.
  const std::string map =
      write(d, "m.map", "type octile\nheight 4\nwidth 4\nmap\n@...\n@...\n@...\n@...\n");
  r = run_cli({"probe", map, "--cell", "0.25", "--robot", "thesis-webots", "--pose",
               "0.6,0.5,3.14159265358979"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NEAR(front_distance(r), 0.35 - 0.08, 1e-9);
  expect_one_line_error(run_cli({"probe", map, "--size", "1x1", "--pose", "0.6,0.5,0"}),
                        {"--size: applies to bitmap worlds"});
}

TEST(WorldSources, ScenarioWorldKeysRunAndTheResolvedFileRerunsIdentically) {
  const std::string d = make_temp_dir("scenario-grid");
  west_wall_pgm(d);
  write(d, "m.map", "type octile\nheight 4\nwidth 4\nmap\n@...\n@...\n@...\n@...\n");
  const std::string robot =
      "robots:\n  - {name: r0, profile: pololu-3pi-plus, start: [0.1, 0.0, 3.1]}\n";
  const std::string bmp = write(d, "b.yaml",
                                "world: {file: w.pgm, size_m: [1, 1], boundary: true}\n"
                                "duration_s: 2\n" +
                                    robot);
  auto r = run_cli({"run", bmp, "--out", d + "/b1", "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string resolved = slurp(d + "/b1/scenario.resolved.yaml");
  EXPECT_NE(resolved.find("file: " + fs::absolute(d).lexically_normal().string() + "/w.pgm"),
            std::string::npos)
      << resolved;
  EXPECT_NE(resolved.find("size_m: [1, 1]"), std::string::npos) << resolved;
  EXPECT_NE(resolved.find("boundary: true"), std::string::npos) << resolved;
  EXPECT_EQ(resolved.find("resolution_m"), std::string::npos) << resolved;
  // The resolved file, run from another directory, gives the same run.
  const std::string other = make_temp_dir("scenario-grid-elsewhere");
  fs::copy_file(d + "/b1/scenario.resolved.yaml", other + "/again.yaml");
  r = run_cli_in(other, {"run", "again.yaml", "--out", "b2", "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_identical_runs(d + "/b1", other + "/b2", {"trajectory.csv", "events.jsonl"});

  // resolution_m instead of size_m; a Moving AI map with cell_m; each key only for its kind.
  r = run_cli(
      {"run",
       write(d, "r.yaml", "world: {file: w.pgm, resolution_m: 0.1}\nduration_s: 1\n" + robot),
       "--out", d + "/r1", "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(slurp(d + "/r1/scenario.resolved.yaml").find("resolution_m: 0.1"), std::string::npos);
  const std::string mrobot =
      "robots:\n  - {name: r0, profile: pololu-3pi-plus, start: [0.6, 0.5, 0]}\n";
  r = run_cli({"run",
               write(d, "m.yaml", "world: {file: m.map, cell_m: 0.25}\nduration_s: 1\n" + mrobot),
               "--out", d + "/m1", "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(slurp(d + "/m1/scenario.resolved.yaml").find("cell_m: 0.25"), std::string::npos);
  expect_one_line_error(
      run_cli({"run", write(d, "x.yaml", "world:\n  file: m.map\n  size_m: [1, 1]\n" + mrobot),
               "--out", d + "/x1", "--quiet"}),
      {"x.yaml:3: world.size_m: applies to bitmap (.png, .pgm) worlds only"});
  expect_one_line_error(run_cli({"run", write(d, "y.yaml", "world: {file: w.pgm}\n" + robot),
                                 "--out", d + "/y1", "--quiet"}),
                        {"y.yaml:1: world: a bitmap world needs size_m"});
  EXPECT_FALSE(fs::exists(d + "/x1"));
}

// --- item 2 -------------------------------------------------------------------------------------

// An ENU world with an E-puck in a square of walls (no arena), facing +y.
const char* kEpuckWorld =
    "#VRML_SIM R2023b utf8\n"
    "EXTERNPROTO \"webots://projects/robots/gctronic/e-puck/protos/E-puck.proto\"\n"
    "WorldInfo {}\n"
    "E-puck {\n  translation 0.1 0.2 0\n  rotation 0 0 1 1.5708\n  name \"scout\"\n}\n"
    "Wall {\n  translation 0 1 0\n  size 2 0.1 0.2\n}\n"
    "Wall {\n  translation 0 -1 0\n  size 2 0.1 0.2\n}\n";

TEST(WorldSources, AWebotsEpuckIsAStartAndRunsWithTheEpuckProfile) {
  const std::string d = make_temp_dir("epuck");
  const std::string wbt = write(d, "e.wbt", kEpuckWorld);
  auto r = run_cli({"world", wbt, "--info"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  ASSERT_TRUE(j["starts"].contains("scout")) << r.out;
  EXPECT_DOUBLE_EQ(j["starts"]["scout"][0]["x"].get<double>(), 0.1);
  EXPECT_DOUBLE_EQ(j["starts"]["scout"][0]["y"].get<double>(), 0.2);
  EXPECT_NEAR(j["starts"]["scout"][0]["yaw"].get<double>(), 1.5708, 1e-9);
  EXPECT_EQ(r.err.find("not understood"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("e.wbt:4: "), std::string::npos) << r.err;
  r = run_cli({"run",
               write(d, "s.yaml",
                     "world: e.wbt\nduration_s: 2\nrobots:\n  - {name: r0, profile: e-puck, "
                     "start: scout}\n"),
               "--out", d + "/run", "--quiet"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

// The e-puck profile's ps2 looks right (-90 deg) from (0, -0.031): a wall whose face is 2 cm
// beyond reads the PROTO's table value at 0.02 m, 383.84, with its 1.472 % noise.
TEST(WorldSources, TheEpuckProfileReadsItsLookupTable) {
  const std::string d = make_temp_dir("epuck-probe");
  const std::string world =
      write(d, "w.yaml",
            "walls:\n  - {name: south, center: [0, -0.101], yaw: 0, length: 1, thickness: 0.1}\n");
  const auto r = run_cli(
      {"probe", world, "--robot", "e-puck", "--pose", "0,0,0", "--samples", "4000", "--seed", "3"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  ASSERT_EQ(j["sensors"].size(), 8u);
  const json& ps2 = j["sensors"][2];
  EXPECT_EQ(ps2["name"], "ps2");
  EXPECT_EQ(ps2["type"], "infra-red");
  EXPECT_NEAR(ps2["distance_m"].get<double>(), 0.02, 1e-9);
  // sigma 383.84 x 0.01472 = 5.65; the mean of 4000 is within 0.4 of the table at 4.5 sigma.
  EXPECT_NEAR(ps2["mean"].get<double>(), 383.84, 0.4);
  EXPECT_NEAR(ps2["std"].get<double>(), 383.84 * 0.01472, 0.6);
}

// --- item 3 -------------------------------------------------------------------------------------

TEST(WorldSources, StageWorldFilesAreWorlds) {
  const std::string d = make_temp_dir("stage");
  west_wall_pgm(d);
  const std::string w = write(d, "s.world",
                              "include \"pioneer.inc\"\ninclude \"map.inc\"\n"
                              "window( size [ 700 700 ] scale 40 )\nresolution 0.02\n"
                              "floorplan( name \"room\" bitmap \"w.pgm\" size [1 1 0.5] "
                              "pose [ 0 0 0 0 ] )\n"
                              "pioneer2dx( name \"r0\" pose [ 0.1 0 0 180 ] )\n");
  auto r = run_cli({"world", w, "--info"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  ASSERT_TRUE(j["starts"].contains("r0"));
  EXPECT_NEAR(std::abs(j["starts"]["r0"][0]["yaw"].get<double>()), 3.14159265358979, 1e-9);
  EXPECT_DOUBLE_EQ(j["source_grid"]["resolution_m"].get<double>(), 0.1);
  EXPECT_FALSE(j["arena"].is_null());  // floorplan's boundary 1
  EXPECT_NE(r.err.find("s.world:3: window"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("s.world:4: resolution"), std::string::npos) << r.err;
  // The robot's pose, probed: 0.5 - 0.045 - ... facing west from x = 0.1: wall face at -0.4.
  r = run_cli({"run",
               write(d, "s.yaml",
                     "world: s.world\nduration_s: 1\nrobots:\n  - {name: a, profile: "
                     "pololu-3pi-plus, start: r0}\n"),
               "--out", d + "/run", "--quiet"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  expect_one_line_error(run_cli({"world", write(d, "bad.world", "floorplan(\n  size [1 1\n")}),
                        {"bad.world:3: tuple of 'size' opened at line 2"});
}

// --- item 5 -------------------------------------------------------------------------------------

std::string map1_scenario(const std::string& d, const std::string& name, const std::string& robots,
                          const std::string& goal = "") {
  return write(d, name,
               "world: " + repo_root() +
                   "/worlds/thesis-map1.yaml\n"  // 1
                   "duration_s: 1\n"             // 2
                   + robots + goal);
}

TEST(WorldSources, GoalsOutsideTheWorldOrInAnObstacleAreRefusedAtTheirLine) {
  const std::string d = make_temp_dir("goals");
  const std::string robot = "robots:\n  - {name: r0, start: section1}\n";  // 3-4
  auto r = run_cli(
      {"run",
       map1_scenario(d, "far.yaml", robot, "behaviour:\n  goal: {center: [70, 0], radius: 0.3}\n"),
       "--out", d + "/o1", "--quiet"});
  expect_one_line_error(r, {"far.yaml:6: behaviour.goal {center: [70, 0], radius: 0.3} lies "
                            "outside the world: 67.2",
                            "beyond the arena"});
  EXPECT_FALSE(fs::exists(d + "/o1"));
  // BOX_0: 0.3 m at (-0.63, -1.33); a 0.1 m disc inside it has no room for a body.
  r = run_cli({"run",
               map1_scenario(d, "box.yaml", robot,
                             "behaviour:\n  goal: {center: [-0.63, -1.33], radius: 0.1}\n"),
               "--out", d + "/o2", "--quiet"});
  expect_one_line_error(r, {"box.yaml:6: ", "cannot be reached", "inside 'BOX_0'"});
  // A wide disc round the box reaches out of it: accepted.
  r = run_cli({"run",
               map1_scenario(d, "wide.yaml", robot,
                             "behaviour:\n  goal: {center: [-0.63, -1.33], radius: 0.6}\n"),
               "--out", d + "/o3", "--quiet"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

TEST(WorldSources, StartOverlapsNameTheOtherRobotAndTheLine) {
  const std::string d = make_temp_dir("overlap");
  const auto r = run_cli({"run",
                          map1_scenario(d, "o.yaml",
                                        "robots:\n"                                           // 3
                                        "  - {name: alpha, start: section1}\n"                // 4
                                        "  - {name: beta, start: [0, 2, 0]}\n"                // 5
                                        "  - {name: gamma, start: [-2.25, -2.11749, 0]}\n"),  // 6
                          "--out", d + "/o", "--quiet"});
  // section1 is (-2.31867, -2.11749): 0.069 m from gamma; two thesis bodies need 2 x 0.078.
  expect_one_line_error(r, {"o.yaml:6: robot 'gamma': start (-2.25, -2.11749) overlaps robot "
                            "'alpha' (start at line 4): centres 0.069 m apart, the two bodies "
                            "need 0.156 m"});
}

TEST(WorldSources, AWebotsWorldWithoutAnArenaTakesAnyFreePose) {
  const std::string d = make_temp_dir("no-arena");
  const std::string wbt = write(d, "e.wbt", kEpuckWorld);
  // 3 m east of every wall: outside their bounding box, overlapping nothing.
  auto r = run_cli({"probe", wbt, "--robot", "e-puck", "--pose", "4,0,0"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  // On a wall it is still refused.
  r = run_cli({"probe", wbt, "--robot", "e-puck", "--pose", "0,1,0"});
  EXPECT_EQ(r.exit_code, 2);  // (after the note on the PROTO)
  EXPECT_NE(r.err.find("swarmmap: error: --pose 0,1,0: robot pose (0, 1) with body radius 0.037 m "
                       "overlaps obstacle"),
            std::string::npos)
      << r.err;
  // A grid world keeps its picture as its extent.
  const std::string pgm = west_wall_pgm(d);
  r = run_cli({"probe", pgm, "--size", "1x1", "--robot", "e-puck", "--pose", "4,0,0"});
  expect_one_line_error(r, {"robot pose (4, 0) is outside the world"});
}

}  // namespace
}  // namespace swarmmap::test

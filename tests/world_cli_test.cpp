// `swarmmap world` as a user runs it: --info JSON for the thesis worlds, --png output, and exit
// status 2 with "file:line" on bad files and flags.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_harness.hpp"

namespace swarmmap::test {
namespace {

using nlohmann::json;

std::string write(const std::string& dir, const std::string& name, const std::string& text) {
  const std::string p = dir + "/" + name;
  std::ofstream(p) << text;
  return p;
}

TEST(WorldCli, InfoOfThesisMap1) {
  const auto r = run_cli({"world", "worlds/thesis-map1.yaml", "--info"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  for (const char* key : {"bounds", "arena", "walls", "boxes", "robots", "free_area_m2", "sections",
                          "starts", "goals"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["name"], "thesis-map1");
  EXPECT_EQ(j["arena"]["size"], json::array({5.0, 5.0}));
  EXPECT_DOUBLE_EQ(j["arena"]["wall_thickness"].get<double>(), 0.1);
  EXPECT_EQ(j["bounds"]["min"], json::array({-2.6, -2.6}));
  EXPECT_EQ(j["bounds"]["max"], json::array({2.6, 2.6}));
  ASSERT_EQ(j["walls"].size(), 10u);
  EXPECT_EQ(j["walls"][1]["name"], "wall(1)");
  EXPECT_DOUBLE_EQ(j["walls"][1]["length"].get<double>(), 4.0);
  EXPECT_DOUBLE_EQ(j["walls"][1]["center"][0].get<double>(), -2.13);
  ASSERT_EQ(j["boxes"].size(), 3u);
  EXPECT_DOUBLE_EQ(j["boxes"][0]["length"].get<double>(), 0.3);
  EXPECT_TRUE(j["robots"].empty());
  ASSERT_EQ(j["sections"].size(), 9u);
  EXPECT_EQ(j["sections"][0]["name"], "1");
  EXPECT_EQ(j["starts"]["team"].size(), 3u);
  EXPECT_DOUBLE_EQ(j["starts"]["section1"][0]["x"].get<double>(), -2.31867);
  EXPECT_DOUBLE_EQ(j["goals"][0]["radius"].get<double>(), 0.6);
  // 25 m^2 minus ten walls (19.2 m x 0.08 m = 1.536 m^2) and three boxes (0.27 m^2), less what
  // walls share with each other and the boundary: a little more than 23.194.
  const double free = j["free_area_m2"].get<double>();
  EXPECT_GT(free, 23.194);
  EXPECT_LT(free, 23.25);
  EXPECT_TRUE(r.err.empty()) << r.err;
}

TEST(WorldCli, InfoOfTheThesisWebotsWorld) {
  if (!shared_present()) GTEST_SKIP();
  const auto r = run_cli({"world", "../shared/thesis/RobotDiferencial.wbt", "--info"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["walls"].size(), 10u);
  EXPECT_EQ(j["boxes"].size(), 3u);
  ASSERT_EQ(j["robots"].size(), 3u);
  for (const auto& robot : j["robots"]) {
    ASSERT_EQ(robot["sensors"].size(), 6u);
    EXPECT_NEAR(robot["pose"]["yaw"].get<double>(), 1.5708, 0.002);
    EXPECT_EQ(robot["sensors"][3]["type"], "laser");
    EXPECT_NEAR(std::abs(robot["sensors"][3]["angle_deg"].get<double>()), 180.0, 0.2);
    EXPECT_NEAR(robot["sensors"][1]["angle_deg"].get<double>(), -45.0, 0.2);
  }
  // The world-controller Robot is skipped with a warning naming its line.
  EXPECT_NE(r.err.find("RobotDiferencial.wbt:1113:"), std::string::npos) << r.err;
}

TEST(WorldCli, WebotsWorldConvertsToYaml) {
  if (!shared_present()) GTEST_SKIP();
  const std::string dir = make_temp_dir("worldyaml");
  const std::string out = dir + "/thesis.yaml";
  auto r = run_cli({"world", "../shared/thesis/RobotDiferencial.wbt", "--yaml", out});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_cli({"world", out, "--info"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["walls"].size(), 10u);
  EXPECT_EQ(j["boxes"].size(), 3u);
  EXPECT_EQ(j["arena"]["size"], json::array({5.0, 5.0}));
  // The robots stay as starts: one per robot and "robots" for all three.
  EXPECT_EQ(j["starts"]["robots"].size(), 3u);
  EXPECT_NEAR(j["starts"]["ROBOT_1"][0]["x"].get<double>(), -2.31867, 1e-12);
  std::filesystem::remove_all(dir);
}

TEST(WorldCli, PngIsWritten) {
  const std::string dir = make_temp_dir("worldpng");
  const std::string out = dir + "/map1.png";
  const auto r = run_cli({"world", "worlds/thesis-map1.yaml", "--png", out});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(out, std::ios::binary);
  char magic[8] = {};
  in.read(magic, 8);
  EXPECT_EQ(std::string(magic + 1, 3), "PNG");
  EXPECT_GT(std::filesystem::file_size(out), 10000u);
  EXPECT_FALSE(std::filesystem::exists(out + ".tmp"));
  std::filesystem::remove_all(dir);
}

TEST(WorldCli, BitmapNeedsItsSize) {
  if (!shared_present()) GTEST_SKIP();
  auto r = run_cli({"world", "../shared/datasets/stage/cave.png", "--info"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("cave.png: a bitmap world needs its size"), std::string::npos) << r.err;
  r = run_cli({"world", "../shared/datasets/stage/cave.png", "--size", "16", "--info"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--size '16'"), std::string::npos) << r.err;
  r = run_cli({"world", "../shared/datasets/stage/cave.png", "--size", "16x16", "--info"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["source_grid"]["width"], 500);
  EXPECT_LT(j["boxes"].size(), 500u);
  EXPECT_EQ(j["arena"], nullptr);
}

TEST(WorldCli, MovingAiMapWithCellSize) {
  if (!shared_present()) GTEST_SKIP();
  const auto r =
      run_cli({"world", "../shared/datasets/movingai/arena.map", "--cell", "0.5", "--info"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["source_grid"]["width"], 49);
  EXPECT_DOUBLE_EQ(j["source_grid"]["resolution_m"].get<double>(), 0.5);
  EXPECT_EQ(j["boxes"].size(), 44u);  // 347 blocked cells merged
  EXPECT_DOUBLE_EQ(j["free_area_m2"].get<double>(), (49 * 49 - 347) * 0.25);
  EXPECT_EQ(j["bounds"]["max"], json::array({24.5, 24.5}));
}

TEST(WorldCli, BadFilesExitTwoWithFileAndLine) {
  const std::string dir = make_temp_dir("worldbad");
  struct Case {
    std::string name, text, where;
  };
  const std::vector<Case> cases = {
      {"a.yaml", "name: a\nwalls:\n  - {center: [0, 0], lenght: 1}\n",
       "a.yaml:3: unknown key 'lenght'"},
      {"b.yaml", "name: b\nboxes:\n  - {center: [0, 0], size: -1}\n", "b.yaml:3:"},
      {"c.wbt", "#VRML_SIM R2023a utf8\nSolid {\n  translation 0 0\n}\n", "c.wbt:3:"},
      {"d.wbt", "#VRML_SIM R2023a utf8\nSolid {\n", "d.wbt:3:"},
      {"e.yaml",
       "image: none.pgm\nresolution: 0.1\norigin: [0, 0, 0]\noccupied_thresh: 0.6\nfree_thresh: "
       "0.2\n",
       "e.yaml:1: image: image file"},
      {"f.pgm", "P5\n2 2\n255\nab", "f.pgm:4: pixel data ends"},
      {"g.map", "type octile\nheight 2\nwidth 3\nmap\n...\n..\n", "g.map:6:"},
  };
  for (const auto& c : cases) {
    const std::string p = write(dir, c.name, c.text);
    const auto r = c.name == "f.pgm" ? run_cli({"world", p, "--size", "1x1", "--info"})
                                     : run_cli({"world", p, "--info"});
    EXPECT_EQ(r.exit_code, 2) << c.name;
    EXPECT_NE(r.err.find(c.where), std::string::npos) << c.name << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << c.name;
    // One line.
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
  auto r = run_cli({"world", dir + "/missing.yaml"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("missing.yaml: file does not exist"), std::string::npos) << r.err;
  // An output that cannot be written is an I/O failure (exit 74 with the system's reason), not
  // bad input.
  r = run_cli({"world", "worlds/thesis-map1.yaml", "--png", dir + "/no/such/dir/x.png"});
  EXPECT_EQ(r.exit_code, 74) << r.err;
  EXPECT_NE(r.err.find("x.png: cannot create the temporary file"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("(ENOENT)"), std::string::npos) << r.err;
  r = run_cli({"world", "worlds/thesis-map1.yaml", "--cell", "-1"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace swarmmap::test

// swarmmap study explore: a tiny study (thesis map 1, one seed, 20 s runs) writes its csv with
// the documented columns and numbers that agree with each other and with coverage.csv, the same
// files for --jobs 1 and 2; bad options and bad scenario keys are one line and exit 2, leaving
// no study.md or study.csv behind. Also the scenario key world_bitmap that Stage worlds need.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "cli_harness.hpp"

namespace swarmmap::test {
namespace {

namespace fs = std::filesystem;

const char* kHeader =
    "explorer,profile,world,seed,time_limit_s,estimator,t50_s,t90_s,explored_fraction,"
    "map_accuracy,false_free_cells,false_occupied_cells,occupied_precision,occupied_recall,"
    "collisions,ate_rmse_m,position_error_m_max,distance_m,sim_time_s,end_reason,end_detail";

std::vector<std::string> tiny_study(const std::string& out, const std::string& jobs) {
  return {"study",
          "explore",
          "--out",
          out,
          "--worlds",
          "thesis-map1",
          "--time-limit-lidar",
          "20",
          "--time-limit-ranging",
          "20",
          "--jobs",
          jobs,
          "--quiet"};
}

TEST(StudyExplore, TinyStudyWritesConsistentNumbersAndTheSameFilesForAnyJobs) {
  const std::string a = make_temp_dir("explore1"), b = make_temp_dir("explore2");
  auto r = run_cli(tiny_study(a, "1"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("study explore: 6 runs"), std::string::npos) << r.out;
  r = run_cli(tiny_study(b, "2"));
  ASSERT_EQ(r.exit_code, 0) << r.err;

  const auto csv = lines_of(slurp(a + "/study.csv"));
  ASSERT_EQ(csv.size(), 1u + 2 * 3);  // two explorers x three profiles, one seed
  EXPECT_EQ(csv[0], kHeader);
  // coverage.csv: the last sample of each run is its final explored fraction.
  std::map<std::string, std::string> last_coverage;
  const auto cov = lines_of(slurp(a + "/coverage.csv"));
  ASSERT_GT(cov.size(), 6u);
  EXPECT_EQ(cov[0], "explorer,profile,world,seed,t_s,explored_fraction");
  for (std::size_t i = 1; i < cov.size(); ++i) {
    const auto f = csv_fields(cov[i]);
    ASSERT_EQ(f.size(), 6u) << cov[i];
    const double t = std::stod(f[4]), x = std::stod(f[5]);
    EXPECT_GE(t, 0.0);
    EXPECT_LE(t, 20.0 + 0.011);  // the last step may end past the limit by part of a step
    EXPECT_GE(x, 0.0);
    EXPECT_LE(x, 1.0);
    last_coverage[f[0] + "/" + f[1]] = f[5];
  }
  std::map<std::string, int> profiles;
  for (std::size_t i = 1; i < csv.size(); ++i) {
    const auto f = csv_fields(csv[i]);
    ASSERT_EQ(f.size(), 21u) << csv[i];
    EXPECT_TRUE(f[0] == "thesis-p2" || f[0] == "frontier") << csv[i];
    ++profiles[f[1]];
    EXPECT_EQ(f[2], "thesis-map1");
    EXPECT_EQ(f[3], "1");
    EXPECT_EQ(f[4], "20");
    // Every profile has a compass; the 3pi+ profiles have a gyro too, the thesis robot does not.
    EXPECT_EQ(f[5], f[1] == "thesis-webots" ? "EKF (odometry + compass)"
                                            : "EKF (odometry + gyro + compass)");
    const double explored = std::stod(f[8]), accuracy = std::stod(f[9]);
    EXPECT_GE(explored, 0.0);
    EXPECT_LE(explored, 1.0);
    // The robot maps from its first step: some reachable free cells are known within 20 s.
    EXPECT_GT(explored, 0.0) << csv[i];
    EXPECT_GE(accuracy, 0.0);
    EXPECT_LE(accuracy, 1.0);
    // t90 only with t50, and never before it.
    if (!f[7].empty()) {
      ASSERT_FALSE(f[6].empty()) << csv[i];
      EXPECT_GE(std::stod(f[7]), std::stod(f[6])) << csv[i];
    }
    EXPECT_GE(std::stoll(f[10]), 0);  // false free cells
    EXPECT_GE(std::stoll(f[14]), 0);  // collisions
    EXPECT_GE(std::stod(f[15]), 0.0);
    EXPECT_GE(std::stod(f[16]), std::stod(f[15]) - 1e-4);  // max error >= RMS error
    const double sim = std::stod(f[18]);
    EXPECT_GT(sim, 0.0);
    EXPECT_LE(sim, 20.0 + 0.011);
    EXPECT_TRUE(f[19] == "explored" || f[19] == "time_up" || f[19] == "stuck") << csv[i];
    if (f[19] == "time_up") {
      EXPECT_NEAR(sim, 20.0, 0.011) << csv[i];
    }
    EXPECT_FALSE(f[20].empty());
    EXPECT_EQ(last_coverage[f[0] + "/" + f[1]], f[8]) << csv[i];
  }
  EXPECT_EQ(profiles["thesis-webots"], 2);
  EXPECT_EQ(profiles["pololu-3pi-plus"], 2);
  EXPECT_EQ(profiles["pololu-3pi-plus-lidar"], 2);

  const auto summary = lines_of(slurp(a + "/summary.csv"));
  ASSERT_EQ(summary.size(), 1u + 6);
  EXPECT_EQ(
      summary[0].rfind("explorer,profile,world,runs,time_limit_s,median_t50_s,median_t90_s", 0),
      0u);
  const std::string md = slurp(a + "/study.md");
  EXPECT_NE(md.find("## Frontier against the thesis explorer: time to 90 %"), std::string::npos);
  EXPECT_NE(md.find("| thesis-map1 |"), std::string::npos);
  EXPECT_NE(md.find("plots/coverage_thesis-map1.png"), std::string::npos);
  // simple_rooms has no stated size: it is left out, and study.md says so.
  EXPECT_EQ(md.find("simple_rooms"), std::string::npos) << "only thesis-map1 was asked for";

  // Deterministic: the same files byte for byte whatever the number of jobs.
  for (const char* f :
       {"study.csv", "summary.csv", "coverage.csv", "study.md", "plots/coverage_thesis-map1.png"}) {
    ASSERT_TRUE(fs::exists(a + "/" + f)) << f;
    EXPECT_EQ(slurp(a + "/" + f), slurp(b + "/" + f)) << f;
  }
  fs::remove_all(a);
  fs::remove_all(b);
}

void expect_bad_study(const std::vector<std::string>& extra, const std::string& needle) {
  const std::string out = make_temp_dir("explore_bad");
  std::vector<std::string> args{"study",   "explore",
                                "--out",   out,
                                "--quiet", "--time-limit-lidar",
                                "2",       "--time-limit-ranging",
                                "2"};
  args.insert(args.end(), extra.begin(), extra.end());
  const auto r = run_cli(args);
  EXPECT_EQ(r.exit_code, 2) << needle << "\n" << r.err;
  EXPECT_NE(r.err.find(needle), std::string::npos) << r.err;
  EXPECT_EQ(r.err.rfind("swarmmap: error: ", 0), 0u) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  // Nothing half-written.
  EXPECT_FALSE(fs::exists(out + "/study.md"));
  EXPECT_FALSE(fs::exists(out + "/study.csv"));
  fs::remove_all(out);
}

TEST(StudyExplore, BadOptionsAreOneLineAndExit2) {
  expect_bad_study({"--worlds", "thesis-map9"}, "no world named 'thesis-map9'");
  expect_bad_study({"--profiles", "roomba"}, "no profile named 'roomba'");
  expect_bad_study({"--explorers", "wander"}, "no explorer named 'wander'");
  expect_bad_study({"--seeds", "0"}, "--seeds");
  expect_bad_study({"--jobs", "0"}, "--jobs");
  expect_bad_study({"--time-limit-lidar", "-3"}, "--time-limit-lidar");
  expect_bad_study({"--bitmap-size", "cave"}, "expected NAME=WxH");
  expect_bad_study({"--bitmap-size", "thesis-map1=5x5"}, "no bitmap world named 'thesis-map1'");
  expect_bad_study({"--bitmap-size", "cave=16"}, "expected WIDTHxHEIGHT");
  expect_bad_study({"--worlds", "thesis-map1", "--set", "behaviour.explorer.bogus=1"},
                   "unknown key 'bogus'");
  // A run that fails while the study runs (an unknown start is found when the run is assembled)
  // stops the study with nothing written either.
  expect_bad_study({"--worlds", "thesis-map1", "--profiles", "pololu-3pi-plus", "--explorers",
                    "thesis-p2", "--set", "robots.0.start=nowhere"},
                   "no start 'nowhere'");
  if (shared_present()) {
    expect_bad_study({"--worlds", "simple_rooms"},
                     "world 'simple_rooms' has no size: ../shared/datasets/stage/simple_rooms.png");
    expect_bad_study({"--worlds", "cave", "--stage-dir", "/no/such/dir"}, "/no/such/dir/cave.png");
  }
}

// --full takes the Stage worlds: the cave at the 16 m the dataset README states, simple_rooms only
// with a size given (the README states none), otherwise left out with a note.
TEST(StudyExplore, FullGridTakesTheCaveAndLeavesOutSimpleRoomsWithoutASize) {
  if (!shared_present()) GTEST_SKIP() << "../shared is not present";
  const std::string out = make_temp_dir("explore_full");
  auto r =
      run_cli({"study", "explore", "--full", "--profiles", "pololu-3pi-plus", "--explorers",
               "thesis-p2", "--seeds", "1", "--time-limit-ranging", "2", "--out", out, "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto csv = lines_of(slurp(out + "/study.csv"));
  ASSERT_EQ(csv.size(), 1u + 6);  // maps 1-5 and the cave
  EXPECT_EQ(csv_fields(csv.back())[2], "cave");
  std::string md = slurp(out + "/study.md");
  EXPECT_NE(md.find("**cave**: ../shared/datasets/stage/cave.png, 16 m x 16 m"), std::string::npos)
      << md;
  EXPECT_NE(md.find("give --bitmap-size simple_rooms=12x9 (**left out**: no size given)"),
            std::string::npos)
      << md;
  EXPECT_TRUE(fs::exists(out + "/plots/coverage_cave.png"));
  r = run_cli({"study", "explore", "--worlds", "simple_rooms", "--bitmap-size", "simple_rooms=12x9",
               "--profiles", "pololu-3pi-plus", "--explorers", "thesis-p2", "--time-limit-ranging",
               "2", "--out", out, "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  csv = lines_of(slurp(out + "/study.csv"));
  ASSERT_EQ(csv.size(), 2u);
  EXPECT_EQ(csv_fields(csv[1])[2], "simple_rooms");
  EXPECT_GT(std::stod(csv_fields(csv[1])[8]), 0.0);  // it maps from the corridor start
  fs::remove_all(out);
}

// A scenario on a Stage bitmap gives its size with world_bitmap; without it, or with it on a
// world that is no bitmap, or with a bad size, the run is refused naming file, line and key.
TEST(StudyExplore, ScenarioWorldBitmapKeyIsReadStrictly) {
  if (!shared_present()) GTEST_SKIP() << "../shared is not present";
  const std::string dir = make_temp_dir("bitmap");
  const std::string cave = repo_root() + "/../shared/datasets/stage/cave.png";
  const std::string robot =
      "robots:\n  - {name: r0, profile: pololu-3pi-plus, start: [-6.675, -5.85, 0.785]}\n";
  const auto run = [&](const std::string& text) {
    std::ofstream(dir + "/s.yaml") << text;
    return run_cli({"run", dir + "/s.yaml", "--out", dir + "/out", "--duration", "1", "--quiet"});
  };
  auto r = run("world: " + cave + "\n" + robot);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("s.yaml:1: world: a bitmap world needs its size in metres"),
            std::string::npos)
      << r.err;
  r = run("world: " + cave + "\nworld_bitmap: {size_m: [16, 0]}\n" + robot);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("s.yaml:2: world_bitmap.size_m"), std::string::npos) << r.err;
  r = run("world: " + cave + "\nworld_bitmap: {size_m: [16, 16], walls: true}\n" + robot);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("unknown key 'walls'"), std::string::npos) << r.err;
  r = run("world: " + repo_root() + "/worlds/thesis-map1.yaml\nworld_bitmap: {size_m: [5, 5]}\n" +
          "robots:\n  - {name: r0, profile: pololu-3pi-plus, start: section1}\n");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("s.yaml:2: world_bitmap: world_bitmap applies to .png/.pgm worlds only"),
            std::string::npos)
      << r.err;
  // With its size and the boundary the cave is closed: the resolved file keeps both.
  r = run("world: " + cave + "\nworld_bitmap: {size_m: [16, 16], boundary: true}\n" + robot);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string resolved = slurp(dir + "/out/scenario.resolved.yaml");
  EXPECT_NE(resolved.find("size_m: [16, 16]"), std::string::npos) << resolved;
  EXPECT_NE(resolved.find("boundary: true"), std::string::npos) << resolved;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace swarmmap::test

// Issue 14, item 30 (derived sizes) and item 31 (outputs that scale), driven through the built
// swarmmap: a step count or an output map too big for the machine is refused with one line,
// exit 2, file and line, before a run directory exists (docs/limits.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "cli_harness.hpp"

namespace swarmmap::test {
namespace {

std::string write(const std::string& dir, const std::string& name, const std::string& text) {
  const std::string path = dir + "/" + name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

void expect_refused(const CliResult& r, const std::vector<std::string>& needles) {
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  for (const auto& n : needles) EXPECT_NE(r.err.find(n), std::string::npos) << n << "\n" << r.err;
}

const std::string kRobot = "robots:\n  - {name: r0, profile: thesis-webots, start: section1}\n";

TEST(CliLimits, TinyOrDenormalTimeStepIsRefusedAtItsLine) {
  const std::string dir = make_temp_dir("limits-dt");
  for (const char* dt : {"1e-300", "1e-9"}) {
    const std::string scen =
        write(dir, "s.yaml",
              "world: " + repo_root() + "/worlds/thesis-map1.yaml\nduration_s: 300\ndt_s: " + dt +
                  "\n" + kRobot);  // dt_s is line 3
    const auto r = run_cli({"run", scen, "--out", dir + "/run"});
    // 300 s / 1e-9 s = 3e+11 steps against the limit of 1e9.
    expect_refused(r, {"s.yaml:3:", "dt_s", "more than the limit of 1e+09"});
    EXPECT_FALSE(std::filesystem::exists(dir + "/run")) << dt;
  }
  // The same through --set names the flag.
  const std::string ok =
      write(dir, "ok.yaml", "world: " + repo_root() + "/worlds/thesis-map1.yaml\n" + kRobot);
  expect_refused(run_cli({"run", ok, "--set", "dt_s=1e-300", "--out", dir + "/run"}),
                 {"--set dt_s=1e-300", "3e+302 steps"});
}

TEST(CliLimits, OutputMapCellTooFineForTheArenaIsRefusedBeforeTheRun) {
  const std::string dir = make_temp_dir("limits-cell");
  write(dir, "big.yaml",
        "name: big\narena: {center: [0, 0], size: [170.0, 170.0], wall_thickness: 0.1, "
        "wall_height: 0.1}\nstarts:\n  s: [0, 0, 0]\n");
  const std::string scen = write(dir, "cell.yaml",
                                 "world: big.yaml\nduration_s: 1\nrobots:\n  - {profile: "
                                 "thesis-webots, start: s}\noutputs:\n  map_cell_m: 0.001\n");
  const auto r = run_cli({"run", scen, "--out", dir + "/run"});
  // (170.2 m / 1 mm)^2 = 2.9e10 cells against 2^28.
  expect_refused(r, {"cell.yaml:6:", "outputs.map_cell_m 0.001", "2.9e+10 map cells"});
  EXPECT_FALSE(std::filesystem::exists(dir + "/run"));
  // The same arena at the default 5 cm cell runs (3404 x 3404 cells).
  const std::string fine = write(dir, "fine.yaml",
                                 "world: big.yaml\nduration_s: 0.3\nrobots:\n  - {profile: "
                                 "thesis-webots, start: s}\noutputs: {plots: false}\n");
  const auto ok = run_cli({"run", fine, "--out", dir + "/ok", "--quiet"});
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  const std::string pgm = slurp(dir + "/ok/map_r0.pgm");
  EXPECT_EQ(pgm.rfind("P5\n3404 3404\n255\n", 0), 0u) << pgm.substr(0, 20);
}

TEST(CliLimits, TrajectorySamplesAreBoundedAndBigTeamsWriteNoPerRobotMaps) {
  const std::string dir = make_temp_dir("limits-traj");
  // 3 s at 3 ms = 1000 steps, sampled every 10 = 100 samples; a bound of 1000 samples is not
  // reached; two robots with robot_files_up_to 1: no map_r0/map_r1, metrics still written.
  const std::string head = "world: " + repo_root() +
                           "/worlds/thesis-map1.yaml\nduration_s: 3\nrobots:\n  - {name: a, "
                           "profile: thesis-webots, start: section1}\n  - {name: b, profile: "
                           "thesis-webots, start: section6}\n";
  const std::string scen = write(
      dir, "t.yaml", head + "outputs: {robot_files_up_to: 1, trajectory_max_samples: 1000}\n");
  const auto r = run_cli({"run", scen, "--out", dir + "/run", "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/run/map_a.pgm"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/run/plots/trajectory_a.png"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/run/metrics.json"));
  // Both robots' 100 samples (steps 0, 10, ..., 990) and the header.
  const auto every10 = lines_of(slurp(dir + "/run/trajectory.csv"));
  EXPECT_EQ(every10.size(), 1u + 2u * 100u);
  // Sampled every step, 1000 steps of 2 robots would be 2000 samples; bounded to 1000, the
  // run samples every ceil(2000 / 1000) = 2 steps: 500 per robot, exactly the bound.
  const std::string scen1 = write(
      dir, "t1.yaml",
      head + "outputs: {trajectory_every_steps: 1, trajectory_max_samples: 1000, plots: false}\n");
  const auto r1 = run_cli({"run", scen1, "--out", dir + "/run1", "--quiet"});
  ASSERT_EQ(r1.exit_code, 0) << r1.err;
  const auto every2 = lines_of(slurp(dir + "/run1/trajectory.csv"));
  EXPECT_EQ(every2.size(), 1u + 2u * 500u);
}

// plan on a grid larger than its planners can hold (random:20000x20000, the old documented
// maximum random:65536x65536, both bad_alloc before) is one line and exit 2, and writes nothing.
TEST(CliLimits, PlanOnAGridBeyondTheCellLimitIsRefused) {
  const std::string dir = make_temp_dir("limits-plan");
  for (const char* map : {"random:20000x20000:0.1:1", "random:65536x65536:0.1:1"}) {
    const auto r = run_cli({"plan", map, "--from", "1,1", "--to", "5,5", "--json", dir + "/p.json",
                            "--png", dir + "/p.png"});
    expect_refused(r, {"MAP: random map", "more than the limit of 268435456"});
    EXPECT_FALSE(std::filesystem::exists(dir + "/p.json")) << map;
  }
  // A map within the limit still plans.
  const auto ok = run_cli({"plan", "random:64x64:0:1", "--from", "1,1", "--to", "5,5"});
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
}

}  // namespace
}  // namespace swarmmap::test

// Bad input to `swarmmap run` in the sections issue 10 added (behaviour.mapping,
// behaviour.estimation with the EKF's keys, behaviour.explorer's frontier keys, a robot's
// motion_model, a profile's gyro and motion_model blocks, the world): each value is rejected with
// exit 2 and ONE line naming the file, the line and the key, and no run directory is left.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "cli_harness.hpp"

namespace swarmmap::test {
namespace {

// Runs `swarmmap run` on `yaml` (written to DIR/bad.yaml) with --out DIR/out; expects exit 2, one
// stderr line holding "bad.yaml:<line>: " and `key_and_what`, and no DIR/out.
void expect_rejected(const std::string& yaml, int line, const std::string& key_and_what) {
  const std::string dir = make_temp_dir("badin");
  std::ofstream(dir + "/bad.yaml") << yaml;
  const auto r = run_cli({"run", dir + "/bad.yaml", "--out", dir + "/out", "--quiet"});
  EXPECT_EQ(r.exit_code, 2) << yaml;
  const std::string at = "bad.yaml:" + std::to_string(line) + ": ";
  EXPECT_NE(r.err.find(at), std::string::npos) << "want: " << at << "\ngot: " << r.err;
  EXPECT_NE(r.err.find(key_and_what), std::string::npos)
      << "want: " << key_and_what << "\ngot: " << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/out")) << "a run directory was left: " << yaml;
}

std::string head(const std::string& profile = "pololu-3pi-plus-lidar") {
  return "world: " + repo_root() + "/worlds/thesis-map1.yaml\nduration_s: 1\nrobots:\n" +
         "  - {name: r0, profile: " + profile + ", start: section1}\n";
}
// behaviour: on line 5, its block on line 6.
std::string behaviour(const std::string& block) {
  return head() + "behaviour:\n  " + block + "\n";
}

TEST(BadInput, MappingKindKeysAndCellSize) {
  expect_rejected(behaviour("mapping: {kind: voxel}"), 6,
                  "behaviour.mapping.kind: 'voxel' is not one of: points, occupancy_grid");
  expect_rejected(behaviour("mapping: {kind: occupancy_grid, grid_cel_m: 0.02}"), 6,
                  "unknown key 'grid_cel_m' in 'behaviour.mapping'");
  for (const char* v : {"0", "-0.025", "1.5"})
    expect_rejected(
        behaviour(std::string("mapping: {kind: occupancy_grid, grid_cell_m: ") + v + "}"), 6,
        "behaviour.mapping.grid_cell_m: grid_cell_m must be > 0 and <= 1 m");
  expect_rejected(behaviour("mapping: {kind: occupancy_grid, grid_cell_m: abc}"), 6,
                  "behaviour.mapping.grid_cell_m: expected a number");
  expect_rejected(behaviour("mapping: {kind: occupancy_grid, grid_cell_m: .nan}"), 6,
                  "behaviour.mapping.grid_cell_m: expected a finite number");
  expect_rejected(behaviour("mapping: {cell_m: 0}"), 6,
                  "behaviour.mapping.cell_m: value 0 is out of range");
  expect_rejected(behaviour("mapping: {kind: occupancy_grid, footprint_free: maybe}"), 6,
                  "behaviour.mapping.footprint_free: expected a boolean");
  expect_rejected(behaviour("mapping: {every_steps: 0}"), 6,
                  "behaviour.mapping.every_steps: value 0 is out of range");
  expect_rejected(behaviour("mapping: {sensors: front9}"), 6,
                  "behaviour.mapping.sensors: 'front9' is not one of");
}

TEST(BadInput, EstimationKindAndEkfKeys) {
  expect_rejected(behaviour("estimation: {kind: ukf}"), 6,
                  "behaviour.estimation.kind: 'ukf' is not one of: thesis, wheel_odometry, ekf");
  expect_rejected(behaviour("estimation: {kind: ekf, ekf_gyro_sigma: 1}"), 6,
                  "unknown key 'ekf_gyro_sigma' in 'behaviour.estimation'");
  expect_rejected(behaviour("estimation: {kind: ekf, ekf_wheel_travel_variance_m2_per_m: -1}"), 6,
                  "behaviour.estimation.ekf_wheel_travel_variance_m2_per_m: value -1 is out of "
                  "range [0, 1]");
  expect_rejected(behaviour("estimation: {kind: ekf, ekf_compass_sigma_rad: 5}"), 6,
                  "behaviour.estimation.ekf_compass_sigma_rad: value 5 is out of range [0, 3.2]");
  expect_rejected(behaviour("estimation: {kind: ekf, ekf_compass_sigma_rad: x}"), 6,
                  "behaviour.estimation.ekf_compass_sigma_rad: expected a number");
  // An EKF setting on another kind would be ignored without a word.
  expect_rejected(behaviour("estimation: {kind: wheel_odometry, ekf_compass_sigma_rad: 0.1}"), 6,
                  "behaviour.estimation.ekf_compass_sigma_rad: applies to kind ekf only (kind is "
                  "'wheel_odometry')");
  expect_rejected(behaviour("estimation: {ekf_wheel_travel_variance_m2_per_m: 1e-6}"), 6,
                  "behaviour.estimation.ekf_wheel_travel_variance_m2_per_m: applies to kind ekf "
                  "only (kind is 'thesis')");
  expect_rejected(behaviour("estimation: {dead_reckoning: sometimes}"), 6,
                  "behaviour.estimation.dead_reckoning: 'sometimes' is not one of");
}

TEST(BadInput, ExplorerKindAndFrontierKeys) {
  const std::string grid = "\n  mapping: {kind: occupancy_grid}";
  expect_rejected(behaviour("explorer: {kind: random_walk}"), 6,
                  "behaviour.explorer.kind: 'random_walk' is not one of: thesis, frontier");
  expect_rejected(behaviour("explorer: {kind: frontier, robot_radius: 0.1}" + grid), 6,
                  "unknown key 'robot_radius' in 'behaviour.explorer'");
  expect_rejected(behaviour("explorer: {kind: frontier, prototype: 2}" + grid), 6,
                  "unknown key 'prototype' in 'behaviour.explorer'");
  expect_rejected(behaviour("explorer: {kind: frontier, robot_radius_m: 0}" + grid), 6,
                  "behaviour.explorer.robot_radius_m: value 0 is out of range");
  expect_rejected(behaviour("explorer: {kind: frontier, blacklist_time_s: -1}" + grid), 6,
                  "behaviour.explorer.blacklist_time_s: value -1 is out of range");
  expect_rejected(behaviour("explorer: {kind: frontier, max_goal_attempts: 0}" + grid), 6,
                  "behaviour.explorer.max_goal_attempts: value 0 is out of range");
  expect_rejected(behaviour("explorer: {kind: frontier, max_goal_attempts: 1.5}" + grid), 6,
                  "behaviour.explorer.max_goal_attempts");
  expect_rejected(behaviour("explorer: {kind: frontier, min_gain: -0.01}" + grid), 6,
                  "behaviour.explorer.min_gain: value -0.01 is out of range");
  expect_rejected(behaviour("explorer: {kind: frontier, min_gain: lots}" + grid), 6,
                  "behaviour.explorer.min_gain");
  expect_rejected(behaviour("explorer: {kind: frontier, gain: fun}" + grid), 6,
                  "behaviour.explorer.gain: 'fun' is not one of: unknown_area, frontier_length");
  expect_rejected(
      behaviour("explorer: {kind: frontier, robot_radius_m: 0.2, inflation_radius_m: 0.1}" + grid),
      6, "behaviour.explorer: frontier explorer: inflation_radius_m must be >= robot_radius_m");
  expect_rejected(behaviour("explorer: {kind: frontier}"), 6,
                  "behaviour.explorer: explorer kind 'frontier' needs behaviour.mapping.kind: "
                  "occupancy_grid");
}

TEST(BadInput, RobotMotionModelKeys) {
  const auto robot = [](const std::string& mm) {
    return "world: " + repo_root() + "/worlds/thesis-map1.yaml\nduration_s: 1\nrobots:\n" +
           "  - {name: r0, profile: thesis-webots, start: section1, motion_model: " + mm + "}\n";
  };
  expect_rejected(robot("{enabeld: true}"), 4, "unknown key 'enabeld' in 'robots[0].motion_model'");
  expect_rejected(robot("{enabled: maybe}"), 4,
                  "robots[0].motion_model.enabled: expected a boolean");
  expect_rejected(robot("{axle_scale: -1}"), 4,
                  "robots[0].motion_model.axle_scale: value -1 is out of range [0.5, 2]");
  expect_rejected(robot("{wheel_diameter_ratio: 0}"), 4,
                  "robots[0].motion_model.wheel_diameter_ratio: value 0 is out of range");
  expect_rejected(robot("{slip_variance_m2_per_m: -1}"), 4,
                  "robots[0].motion_model.slip_variance_m2_per_m: value -1 is out of range");
}

// A copy of the pololu-3pi-plus profile with one text replaced; the error names the profile's
// own file and line after the scenario's.
TEST(BadInput, ProfileGyroAndMotionModelKeys) {
  const std::string profile = slurp(repo_root() + "/profiles/pololu-3pi-plus.yaml");
  ASSERT_FALSE(profile.empty());
  const auto with = [&](const std::string& from, const std::string& to) {
    std::string p = profile;
    const auto at = p.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) p.replace(at, from.size(), to);
    const std::string path = make_temp_dir("badprof") + "/p.yaml";
    std::ofstream(path) << p;
    return path;
  };
  struct Case {
    const char* from;
    const char* to;
    const char* what;  ///< after the profile's "p.yaml:<line>: "
  };
  for (const Case& c :
       {Case{"bias_sigma_rad_s: 1.745e-3", "bias_sigma_rad_s: -1",
             ":23: gyro.bias_sigma_rad_s: value -1 is out of range"},
        Case{"bias_sigma_rad_s: 1.745e-3", "bias_sigmaa: 1",
             ":23: unknown key 'bias_sigmaa' in 'gyro'"},
        Case{"noise_density_rad_s_sqrt_hz: 1.2217e-4", "noise_density_rad_s_sqrt_hz: -3",
             ":22: gyro.noise_density_rad_s_sqrt_hz: value -3 is out of range"},
        Case{"range_rad_s: 17.453", "range_rad_s: abc", ":26: gyro.range_rad_s: expected a number"},
        Case{"\nmotion_model:", "\nmotion_modle:", ":28: unknown key 'motion_modle'"},
        Case{"axle_scale: 1.02", "axle_scale: 9",
             ":31: motion_model.axle_scale: value 9 is out of range"}}) {
    const std::string path = with(c.from, c.to);
    expect_rejected(head(path), 4, "robot 'r0': profile '" + path + "': " + path);
    expect_rejected(head(path), 4, path + c.what);
  }
}

TEST(BadInput, WorldAndStartsNameTheScenarioLine) {
  const std::string robots = "robots:\n  - {name: r0, profile: thesis-webots, start: section1}\n";
  // A Stage bitmap has no size in metres in a scenario.
  expect_rejected("duration_s: 1\nworld: /somewhere/cave.png\n" + robots, 2,
                  "world: a bitmap world needs its size in metres");
  expect_rejected("duration_s: 1\nworld: /somewhere/ROOMS.PGM\n" + robots, 2,
                  "world: a bitmap world needs its size in metres");
  // Starts the world does not have: the robot's start line, and no directory half-written
  // (these are found while assembling the run).
  const std::string world = "world: " + repo_root() + "/worlds/thesis-map1.yaml\nduration_s: 1\n";
  expect_rejected(world + "robots:\n  - {name: r0, profile: thesis-webots, start: nowhere}\n", 4,
                  "robot 'r0': world '");
  expect_rejected(
      world + "robots:\n  - {name: r0, profile: thesis-webots, start: team, start_index: 9}\n", 4,
      "robot 'r0': start 'team' has 3 poses, start_index 9 is out of range");
  expect_rejected(world + "robots:\n  - {name: r0, profile: thesis-webots, start: [40, 0, 0]}\n", 4,
                  "robot 'r0': robot pose (40, 0) is outside the arena");
  expect_rejected(world + robots + "behaviour:\n  mission: [{phase: follow}]\n  goal: kitchen\n", 7,
                  "behaviour.goal: world '");
}

}  // namespace
}  // namespace swarmmap::test

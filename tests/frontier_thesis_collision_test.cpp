// `swarmmap run` of the study's frontier scenario on the thesis robot
// (scenarios/study-explore/frontier-thesis-webots.yaml: six single-ray lasers, one of them at the
// back, motion model and EKF on) on thesis map 2 with seed 3, the first 100 s: the run in which
// `study explore --full` counted the thesis robot's contacts. When a new frontier goal lay behind
// the robot, the LQR follower met the route with a reversing arc (its control point leads the
// axle) and backed the body into a wall the rear laser did not see (contact at 94 s, 156 deg off
// the heading). The scenario turns on the spot instead (`rotate_in_place_rad: 1.6`).
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "cli_harness.hpp"

namespace swarmmap::test {
namespace {

struct ThesisRun {
  int collisions = 0;   ///< metrics.json: contact episodes
  int from_behind = 0;  ///< events.jsonl `collision` more than 90 deg off the true heading
  int goals = 0;        ///< events.jsonl `exploration_goal`
  double explored = 0.0;
};

ThesisRun thesis_run(const std::string& tag, const std::vector<std::string>& extra) {
  std::vector<std::string> args{
      "run",        "scenarios/study-explore/frontier-thesis-webots.yaml",
      "--set",      "world=../../worlds/thesis-map2.yaml",
      "--seed",     "3",
      "--set",      "behaviour.mission=[{phase: explore, duration_s: 100}]",
      "--duration", "100"};
  args.insert(args.end(), extra.begin(), extra.end());
  const std::string out = run_into_temp(tag, args);
  ThesisRun t;
  const auto m = read_metrics(out);
  t.collisions = m["robots"][0]["collisions"].get<int>();
  t.explored = m["robots"][0]["map"]["explored_fraction"].get<double>();
  // The true pose at each trajectory sample (0.1 s apart), to tell where on the body a contact
  // was.
  std::vector<std::vector<std::string>> traj;
  const auto lines = lines_of(slurp(out + "/trajectory.csv"));
  for (std::size_t i = 1; i < lines.size(); ++i) traj.push_back(csv_fields(lines[i]));
  for (const auto& e : read_events(out)) {
    t.goals += e["kind"] == "exploration_goal";
    if (e["kind"] != "collision") continue;
    const double ts = e["t_s"].get<double>();
    const std::vector<std::string>* before = nullptr;
    for (const auto& row : traj)
      if (std::stod(row[0]) <= ts) before = &row;
    if (!before) continue;
    const double x = std::stod((*before)[2]), y = std::stod((*before)[3]),
                 yaw = std::stod((*before)[4]);
    const double b = std::remainder(
        std::atan2(e["y_m"].get<double>() - y, e["x_m"].get<double>() - x) - yaw, 2 * M_PI);
    t.from_behind += std::abs(b) > M_PI / 2;
  }
  return t;
}

TEST(FrontierThesisRun, TurningOnTheSpotTheThesisRobotNoLongerBacksIntoWalls) {
  const ThesisRun shipped = thesis_run("thesis_frontier_shipped", {});
  EXPECT_EQ(shipped.collisions, 0);
  EXPECT_EQ(shipped.from_behind, 0);
  EXPECT_GE(shipped.goals, 5);
  EXPECT_GT(shipped.explored, 0.5);
  // Without the turn on the spot, and with the explorer as it was (enclosed_test 0: the
  // enclosed-unknown test changes the goals, and this seed's route then passes clear even
  // without the turn): the reversing arc into the wall behind, and a second episode (a box
  // grazed at 70 s).
  const ThesisRun before = thesis_run(
      "thesis_frontier_reversing", {"--set", "behaviour.navigation.rotate_in_place_rad=0", "--set",
                                    "behaviour.explorer.enclosed_test=0"});
  EXPECT_GE(before.collisions, 1);
  EXPECT_GE(before.from_behind, 1);
}

}  // namespace
}  // namespace swarmmap::test

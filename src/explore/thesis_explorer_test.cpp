#include "explore/thesis_explorer.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "explore/explore_test_robot.hpp"

namespace swarmmap::explore {
namespace {

using testing::KinematicRobot;
using testing::thesis_robot;

TEST(ThesisExplorer, ConvertsValuesToCentimetresFromTheCentre) {
  const ThesisExplorer ex(thesis_robot(), {}, Rng(1));
  SensorFrame f;
  f.distance_values = {100, 7.5, 0, 200, 250, 50};
  const RingReadingsCm d = ex.readings_cm(f);
  EXPECT_DOUBLE_EQ(d[0], 108.0);  // value + 8 cm ring radius
  EXPECT_DOUBLE_EQ(d[1], 15.5);
  EXPECT_DOUBLE_EQ(d[2], 8.0);
  EXPECT_DOUBLE_EQ(d[3], 208.0);
  EXPECT_DOUBLE_EQ(d[4], 208.0);  // clamped to the table's end
  EXPECT_DOUBLE_EQ(d[5], 58.0);
}

TEST(ThesisExplorer, NeedsSixSensors) {
  RobotDescription d = thesis_robot();
  d.distance_sensors.resize(5);
  EXPECT_THROW(ThesisExplorer(d, {}, Rng(1)), Error);
}

TEST(ThesisExplorer, StartScanTurnsEightTimes45DegThenRampsUp) {
  KinematicRobot robot(kPi / 2);  // facing north
  ThesisExplorer ex(thesis_robot(), {}, Rng(1));
  int targets_seen = 0, last_target = -1;
  int steps = 0;
  WheelCommand cmd;
  for (; steps < 200000; ++steps) {
    cmd = ex.step(robot.frame, robot.yaw);
    if (ex.phase() == ExplorerPhase::StartScan && ex.target_heading_45() != last_target) {
      last_target = ex.target_heading_45();
      ++targets_seen;
    }
    if (ex.last().driving) break;
    // While scanning, the wheels turn opposite and never beyond the 0.2 rad/s clamp.
    EXPECT_LE(std::abs(cmd.left_rad_s), 0.2 + 1e-12);
    EXPECT_DOUBLE_EQ(cmd.left_rad_s, -cmd.right_rad_s);
    robot.apply(cmd);
  }
  EXPECT_EQ(targets_seen, 8);  // 3, 4, 5, 6, 7, 0, 1, back to 2 (north)
  EXPECT_EQ(ex.target_heading_45(), 2);
  EXPECT_LT(std::abs(angle_diff(robot.yaw, kPi / 2)), 0.003);
  // A full turn at 0.2 rad/s per wheel: 2 pi b / (2 r 0.2) = 67.2 s of 3 ms steps, plus the
  // short PID tail of each turn.
  EXPECT_GT(steps * 0.003, 67.0);
  EXPECT_LT(steps * 0.003, 69.0);
  // The ramp: 8 rad/s x c, c = 0.01, 0.06, 0.11, ... capped at 1.
  EXPECT_DOUBLE_EQ(cmd.left_rad_s, 0.08);
  EXPECT_DOUBLE_EQ(cmd.right_rad_s, 0.08);
  robot.apply(cmd);
  double c = 0.01;
  for (int i = 0; i < 30; ++i) {
    c = std::min(1.0, c + 0.05);
    cmd = ex.step(robot.frame, robot.yaw);
    EXPECT_NEAR(cmd.left_rad_s, 8.0 * c, 1e-12);
    robot.apply(cmd);
  }
  EXPECT_DOUBLE_EQ(cmd.left_rad_s, 8.0);
}

// Skips the start scan and drives until the given readings appear; returns the node's decision.
TurnDecision drive_into(ThesisExplorer& ex, KinematicRobot& robot, std::vector<double> readings) {
  for (int i = 0; i < 10; ++i) robot.apply(ex.step(robot.frame, robot.yaw));  // driving now
  EXPECT_EQ(ex.phase(), ExplorerPhase::Driving);
  robot.frame.distance_values = std::move(readings);
  for (int i = 0; i < 1000 && !ex.last().node; ++i) robot.apply(ex.step(robot.frame, robot.yaw));
  EXPECT_TRUE(ex.last().node);
  return ex.last().decision.value_or(TurnDecision{});
}

ThesisExplorerConfig no_scan(ThesisPrototype p) {
  ThesisExplorerConfig c;
  c.prototype = p;
  c.start_scan_turns = 0;
  return c;
}

TEST(ThesisExplorer, EmergencyBrakeThenTurnLeftAway) {
  KinematicRobot robot(0.0);
  ThesisExplorer ex(thesis_robot(), no_scan(ThesisPrototype::Two), Rng(1));
  // Values (cm from the sensor): ds1 at 7 -> 15 cm from the centre, below the 15.5 cm brake;
  // the front is the most open, so only the brake stops the segment.
  bool braked = false;
  for (int i = 0; i < 10; ++i) robot.apply(ex.step(robot.frame, robot.yaw));
  robot.frame.distance_values = {150, 7, 60, 100, 60, 90};
  robot.apply(ex.step(robot.frame, robot.yaw));
  braked = ex.last().emergency_brake;
  EXPECT_TRUE(braked);
  EXPECT_EQ(ex.phase(), ExplorerPhase::Stopping);
  for (int i = 0; i < 1000 && !ex.last().node; ++i) robot.apply(ex.step(robot.frame, robot.yaw));
  ASSERT_TRUE(ex.last().decision);
  EXPECT_EQ(ex.last().decision->reason, TurnReason::BrakeFrontRight);
  EXPECT_EQ(ex.target_heading_45(), 1);  // 0 + 45 deg
  EXPECT_EQ(ex.nodes(), 1);
  // The turn ends within 3 mrad of 45 deg (clear readings now), then a new segment starts.
  robot.frame.distance_values.assign(6, 200.0);
  for (int i = 0; i < 10000 && !ex.last().driving; ++i)
    robot.apply(ex.step(robot.frame, robot.yaw));
  EXPECT_LT(std::abs(angle_diff(robot.yaw, kPi / 4)), 0.003 + 1e-4);
}

TEST(ThesisExplorer, Prototype1IgnoresTheBrakeAndTurnsOnTheSides) {
  KinematicRobot robot(0.0);
  ThesisExplorer ex(thesis_robot(), no_scan(ThesisPrototype::One), Rng(1));
  for (int i = 0; i < 10; ++i) robot.apply(ex.step(robot.frame, robot.yaw));
  // ds1 this close would brake prototype 2; prototype 1 keeps driving (front most open).
  robot.frame.distance_values = {150, 5, 60, 100, 60, 90};
  robot.apply(ex.step(robot.frame, robot.yaw));
  EXPECT_TRUE(ex.last().driving);
  // Now the right side opens beyond the front inside ds0_min: stop, turn right (-45 deg).
  const TurnDecision t = drive_into(ex, robot, {80, 5, 150, 100, 60, 90});
  EXPECT_EQ(t.steps_45, -1);
  EXPECT_EQ(ex.target_heading_45(), 7);
}

TEST(ThesisExplorer, DeadEndTurns180) {
  KinematicRobot robot(kPi / 2);
  ThesisExplorer ex(thesis_robot(), no_scan(ThesisPrototype::Two), Rng(1));
  // End of a corridor: the front is still the most open sensor, so only the brake stops the
  // robot (front 15 cm); sides 20 and 22 cm, rear open: 180 deg (braked on ds0 alone).
  const TurnDecision t = drive_into(ex, robot, {7, 22, 12, 192, 14, 22});
  EXPECT_TRUE(ex.last().decision && ex.last().decision->reason == TurnReason::RearOpen);
  robot.frame.distance_values.assign(6, 200.0);
  EXPECT_EQ(t.steps_45, 4);
  EXPECT_EQ(ex.target_heading_45(), 6);  // north -> south
  for (int i = 0; i < 20000 && !ex.last().driving; ++i)
    robot.apply(ex.step(robot.frame, robot.yaw));
  EXPECT_LT(std::abs(angle_diff(robot.yaw, -kPi / 2)), 0.0031);
}

TEST(ThesisExplorer, SameSeedSameCommands) {
  auto run = [](std::uint64_t seed) {
    ThesisExplorerConfig c = no_scan(ThesisPrototype::One);
    KinematicRobot robot(0.0);
    ThesisExplorer ex(thesis_robot(), c, Rng::stream(seed, "robot/0/explorer"));
    std::vector<int> targets;
    for (int n = 0; n < 20; ++n) {
      // Front 28 cm <= ds0_min 30 (corridor), sides equal at 88 cm: random every time.
      drive_into(ex, robot, {20, 50, 80, 60, 80, 50});
      targets.push_back(ex.target_heading_45());
      robot.frame.distance_values.assign(6, 200.0);
      for (int i = 0; i < 20000 && !ex.last().driving; ++i)
        robot.apply(ex.step(robot.frame, robot.yaw));
    }
    return targets;
  };
  EXPECT_EQ(run(7), run(7));
  EXPECT_NE(run(7), run(8));
}

}  // namespace
}  // namespace swarmmap::explore

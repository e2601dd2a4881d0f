#include "sim/simulator.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/angle.hpp"
#include "core/error.hpp"
#include "sim/robot_profile.hpp"
#include "sim/sim_test_fixtures.hpp"
#include "sim/thesis_map1_fixture.hpp"

namespace swarmmap::sim {
namespace {

TEST(Simulator, ThesisRobotAtTheSection1StartReadsTheCorridor) {
  const world::World w = thesis_map1_world();
  Simulator sim(w, {0.003, 1});
  const Pose2 start{-2.31867, -2.11749, kPi / 2};
  sim.add_robot(profile("thesis-webots"), start);
  const auto& v = sim.frame(0).distance_values;
  ASSERT_EQ(v.size(), 6u);
  const double c = std::sqrt(0.5) * 0.08;  // ring offset at 45 deg
  // ds_0 looks north up the 0.33 m corridor: nothing within 2 m.
  EXPECT_EQ(v[0], 200.0);
  // ds_1 (-45 deg, world north-east) to wall(1)'s west face x = -2.17.
  EXPECT_NEAR(v[1], 100 * (-2.17 - (start.x() + c)) * std::sqrt(2.0), 1e-3);
  // ds_2 (right, world east) to x = -2.17: 6.867 cm.
  EXPECT_NEAR(v[2], 100 * (-2.17 - (start.x() + 0.08)), 1e-3);
  EXPECT_NEAR(v[2], 6.867, 1e-3);
  // ds_3 (back, south) to the arena face y = -2.5: 30.251 cm.
  EXPECT_NEAR(v[3], 100 * (start.y() - 0.08 + 2.5), 1e-6);
  // ds_4 (left, west) to x = -2.5: 10.133 cm, rounded by its resolution 1.
  EXPECT_EQ(v[4], 10.0);
  EXPECT_NEAR(*sim.distance_readings(0)[4].distance_m, start.x() - 0.08 + 2.5, 1e-9);
  // ds_5 (+45 deg, north-west) to x = -2.5.
  EXPECT_NEAR(v[5], 100 * (start.x() - c + 2.5) * std::sqrt(2.0), 1e-6);
  // Compass and GPS.
  const auto& k = sim.frame(0).compass;
  EXPECT_NEAR(std::atan2(k[0], k[1]), kPi / 2, 1e-12);
  EXPECT_NEAR(sim.gps(0)->x, start.x(), 1e-12);
}

TEST(Simulator, WheelsFollowTheCommandWithinTheAccelerationLimit) {
  const world::World w = square_arena(2);
  Simulator sim(w, {0.003, 1});
  RobotDescription d = profile("thesis-webots");
  sim.add_robot(d, {0, 0, 0});
  sim.set_command(0, {30, -4});  // left beyond the 10 rad/s limit
  sim.step();
  EXPECT_DOUBLE_EQ(sim.wheel_speeds(0)[0], 3.0);  // 1000 rad/s2 x 3 ms
  EXPECT_DOUBLE_EQ(sim.wheel_speeds(0)[1], -3.0);
  for (int i = 0; i < 10; ++i) sim.step();
  EXPECT_DOUBLE_EQ(sim.wheel_speeds(0)[0], 10.0);
  EXPECT_DOUBLE_EQ(sim.wheel_speeds(0)[1], -4.0);
}

TEST(Simulator, StraightDriveMatchesKinematics) {
  const world::World w = square_arena(2);
  Simulator sim(w, {0.003, 1});
  sim.add_robot(profile("thesis-webots"), {-1, 0.5, 0});
  sim.set_command(0, {8, 8});
  for (int i = 0; i < 1000; ++i) sim.step();
  // Wheel angle by the trapezoid rule over the 3-step ramp 0 -> 3 -> 6 -> 8 rad/s.
  const double angle = 0.003 * (1.5 + 4.5 + 7.0) + 8 * 0.003 * (1000 - 3);
  EXPECT_NEAR(sim.wheel_angles(0)[0], angle, 1e-9);
  EXPECT_NEAR(sim.frame(0).wheel_angle_rad[1], angle, 1e-9);  // exact Webots encoder
  // Box2D integrates the imposed velocity (float precision): D = r * angle.
  const Pose2 p = sim.true_pose(0);
  EXPECT_NEAR(p.x() - (-1.0), 0.035 * angle, 1e-4);
  EXPECT_NEAR(p.y(), 0.5, 1e-5);
  EXPECT_NEAR(p.yaw, 0.0, 1e-5);
}

TEST(Simulator, TurnInPlaceMatchesTheAxle) {
  const world::World w = square_arena(2);
  Simulator sim(w, {0.003, 1});
  sim.add_robot(profile("thesis-webots"), {0, 0, 0});
  sim.set_command(0, {-2, 2});
  for (int i = 0; i < 100; ++i) sim.step();
  // yaw = r (wr - wl) / axle x time, ramp 0 -> 2 in the first step (1000 rad/s2 x 3 ms = 3).
  const double wheel = 2 * 0.003 * 99 + 0.003 * 1.0;  // first step: trapezoid 0 -> 2
  const double yaw = 0.035 * 2 * wheel / 0.14;
  EXPECT_NEAR(sim.true_pose(0).yaw, yaw, 2e-3);
  const auto& c = sim.frame(0).compass;
  EXPECT_NEAR(std::atan2(c[0], c[1]), sim.true_pose(0).yaw, 1e-12);
  EXPECT_NEAR(sim.true_pose(0).position.norm(), 0.0, 1e-5);
}

TEST(Simulator, RobotDrivenIntoAWallStopsCollidesAndKeepsCounting) {
  const world::World w = square_arena(1);
  Simulator sim(w, {0.003, 1});
  sim.add_robot(profile("thesis-webots"), {0, 0, 0});
  sim.set_command(0, {8, 8});
  std::vector<CollisionEvent> events;
  const int n = 1667;  // 5.001 s; the wall is reached after about 3.3 s
  for (int i = 0; i < n; ++i) {
    sim.step();
    for (const auto& e : sim.collisions_this_step()) events.push_back(e);
  }
  // Stopped at the east face x = 1 minus the body radius (Box2D skin 1 mm).
  const Pose2 p = sim.true_pose(0);
  EXPECT_NEAR(p.x(), 1.0 - 0.078, 3e-3);
  EXPECT_NEAR(p.y(), 0.0, 1e-3);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].kind, ContactKind::Wall);
  EXPECT_TRUE(events[0].arena);
  EXPECT_EQ(events[0].other, 1);  // east side
  EXPECT_NEAR(events[0].point.x, 1.0, 3e-3);
  EXPECT_NEAR(events[0].point.y, 0.0, 1e-3);
  EXPECT_NEAR(events[0].time_s, (1.0 - 0.078) / 0.28, 0.02);
  // The wheels kept turning: the encoders count 8 rad/s for the whole run.
  const double angle = 0.003 * (1.5 + 4.5 + 7.0) + 8 * 0.003 * (n - 3);
  EXPECT_NEAR(sim.frame(0).wheel_angle_rad[0], angle, 1e-9);
  EXPECT_GT(0.035 * angle, 1.39);  // dead reckoning believes 1.4 m, the robot moved 0.92 m
  // The ring (0.08 m) sticks out 2 mm beyond the collision disc (0.078 m): ds_0 is inside
  // the wall and reads 0.
  EXPECT_EQ(sim.frame(0).distance_values[0], 0.0);
}

TEST(Simulator, RobotsCollideWithEachOther) {
  const world::World w = square_arena(2);
  Simulator sim(w, {0.003, 1});
  const RobotDescription d = profile("thesis-webots");
  sim.add_robot(d, {-0.5, 0, 0});
  sim.add_robot(d, {0.5, 0, kPi});
  sim.set_command(0, {8, 8});
  sim.set_command(1, {8, 8});
  std::vector<CollisionEvent> events;
  for (int i = 0; i < 1000; ++i) {
    sim.step();
    for (const auto& e : sim.collisions_this_step()) events.push_back(e);
  }
  ASSERT_EQ(events.size(), 2u);
  for (const auto& e : events) {
    EXPECT_EQ(e.kind, ContactKind::Robot);
    EXPECT_EQ(e.other, 1 - e.robot);
    EXPECT_NEAR(e.point.x, 0.0, 2e-3);
  }
  // Head-on at equal speeds: they stay pressed together at the middle.
  EXPECT_NEAR(sim.true_pose(0).x(), -0.078, 3e-3);
  EXPECT_NEAR(sim.true_pose(1).x(), 0.078, 3e-3);
  // ds_0 (ring 0.08 m) is inside the other robot's disc (0.078 m): 0. ds_2 looks south from
  // (-0.078, -0.08) to the arena face y = -2: 192 cm.
  EXPECT_EQ(sim.frame(0).distance_values[0], 0.0);
  EXPECT_NEAR(sim.frame(0).distance_values[2], 192.0, 0.3);
}

TEST(Simulator, BumpersPressOnTheSideOfTheContact) {
  const world::World w = square_arena(1);
  Simulator sim(w, {0.01, 1});
  const RobotDescription d = profile("pololu-3pi-plus");
  sim.add_robot(d, {0, 0, 0});                 // head-on into the east wall
  sim.add_robot(d, {-0.6, 0.5, deg2rad(60)});  // the north wall comes on its left
  sim.set_command(0, {20, 20});
  sim.set_command(1, {20, 20});
  // At its first touch the wall is 30 deg to the left of robot 1's heading: left bumper only.
  int first_touch = -1;
  for (int i = 0; i < 400; ++i) {
    sim.step();
    const auto& b = sim.frame(1).bumper;
    if (first_touch < 0 && (b[0] || b[1])) {
      first_touch = i;
      EXPECT_TRUE(b[0]);
      EXPECT_FALSE(b[1]);
    }
  }
  EXPECT_GT(first_touch, 0);
  EXPECT_TRUE(sim.frame(0).bumper[0]);
  EXPECT_TRUE(sim.frame(0).bumper[1]);
  sim.set_command(0, {-20, -20});
  for (int i = 0; i < 50; ++i) sim.step();
  EXPECT_FALSE(sim.frame(0).bumper[0]);
  EXPECT_FALSE(sim.frame(0).bumper[1]);
}

TEST(Simulator, LidarScanOfASquareRoom) {
  const world::World w = square_arena(2);
  Simulator sim(w, {0.01, 1});
  RobotDescription d = profile("pololu-3pi-plus-lidar");
  d.lidars[0].range_noise_m = 0;
  d.lidars[0].range_noise_rel = 0;
  sim.add_robot(d, {0, 0, 0.3});
  int fresh_at = -1;
  for (int i = 1; i <= 20 && fresh_at < 0; ++i) {
    sim.step();
    if (sim.frame(0).lidar_fresh[0]) fresh_at = i;
  }
  EXPECT_EQ(fresh_at, 19);  // last point at 1449 / (1450 x 5.5) s = 0.1817 s
  const LidarScan& s = sim.frame(0).lidar_scans[0];
  ASSERT_EQ(s.ranges_m.size(), 1450u);
  for (std::size_t k = 0; k < s.ranges_m.size(); k += 7) {
    const double a = 0.3 + s.angle_min_rad + k * s.angle_increment_rad;  // world angle
    const double expected = 2.0 / std::max(std::abs(std::cos(a)), std::abs(std::sin(a)));
    EXPECT_NEAR(s.ranges_m[k], expected, 1e-5) << k;
  }
}

TEST(Simulator, SameScriptTwiceGivesTheSameStateHash) {
  const world::World w = thesis_map1_world();
  auto run = [&](std::uint64_t seed) {
    Simulator sim(w, {0.01, seed});
    const RobotDescription d = profile("pololu-3pi-plus-lidar");
    sim.add_robot(d, {-2.31867, -2.11749, kPi / 2});
    sim.add_robot(d, {-1.36439, 0.61080, kPi / 2});
    sim.add_robot(d, {1.25592, 0.73700, kPi / 2});
    for (int i = 0; i < 1500; ++i) {
      for (int r = 0; r < 3; ++r) {
        const double s = std::sin(0.01 * i + r);
        sim.set_command(r, {40 + 30 * s, 40 - 30 * s});
      }
      sim.step();
    }
    return std::make_pair(sim.state_hash(), sim.frame(1).distance_values);
  };
  const auto a = run(7), b = run(7), c = run(8);
  EXPECT_EQ(a.first, b.first);
  EXPECT_EQ(a.second, b.second);
  EXPECT_NE(a.first, c.first);
}

TEST(Simulator, SkippingContactFreeBox2dStepsChangesNothing) {
  const world::World w = thesis_map1_world();
  auto run = [&](bool skip) {
    SimulatorConfig c{0.003, 5};
    c.skip_contact_free_steps = skip;
    Simulator sim(w, c);
    const RobotDescription d = profile("thesis-webots");
    sim.add_robot(d, {-1.40, -1.90, kPi / 2});
    sim.add_robot(d, {1.25592, 0.73700, kPi / 2});
    int contacts = 0;
    for (int i = 0; i < 6000; ++i) {
      for (int r = 0; r < 2; ++r) {
        const bool turn = (i / 400 + r) % 3 == 0;
        sim.set_command(r, turn ? WheelCommand{-3, 3} : WheelCommand{8, 8});
      }
      sim.step();
      contacts += static_cast<int>(sim.collisions_this_step().size());
    }
    return std::make_tuple(sim.state_hash(), sim.true_pose(0), sim.true_pose(1), contacts);
  };
  const auto a = run(true), b = run(false);
  EXPECT_EQ(std::get<1>(a), std::get<1>(b));
  EXPECT_EQ(std::get<2>(a), std::get<2>(b));
  EXPECT_EQ(std::get<3>(a), std::get<3>(b));
  EXPECT_GT(std::get<3>(a), 0);  // the run does hit walls, so both paths are exercised
  EXPECT_EQ(std::get<0>(a), std::get<0>(b));
}

TEST(Simulator, SamplingPeriodHoldsReadingsBetweenSamples) {
  const world::World w = square_arena(1);
  Simulator sim(w, {0.01, 3});
  RobotDescription d = profile("pololu-3pi-plus");  // ToF every 33 ms = 3 steps of 10 ms
  sim.add_robot(d, {0, 0, 0});
  sim.set_command(0, {50, 50});
  std::vector<double> seen;
  for (int i = 0; i < 9; ++i) {
    sim.step();
    seen.push_back(sim.frame(0).distance_values[0]);
  }
  // Sampled at steps 3, 6, 9 only: steps 1-2 hold the step-0 value, 3-5 equal, 6-8 equal.
  EXPECT_EQ(seen[0], seen[1]);
  EXPECT_EQ(seen[2], seen[3]);
  EXPECT_EQ(seen[3], seen[4]);
  EXPECT_NE(seen[1], seen[2]);
  EXPECT_EQ(seen[5], seen[6]);
  EXPECT_EQ(seen[6], seen[7]);
}

TEST(Simulator, PlacementErrors) {
  const world::World w = thesis_map1_world();
  Simulator sim(w, {0.003, 1});
  const RobotDescription d = profile("thesis-webots");
  try {
    sim.add_robot(d, {-2.13, -0.5, 0});  // on wall(1)
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("wall(1)"), std::string::npos) << e.what();
  }
  try {
    sim.add_robot(d, {3.0, 0, 0});
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("outside the arena"), std::string::npos) << e.what();
  }
  EXPECT_THROW(sim.add_robot(d, {-2.45, -2.0, 0}), Error);        // 5 cm from the west face
  EXPECT_THROW(sim.add_robot(d, {-0.632595, -1.325, 0}), Error);  // inside box(0)
  sim.add_robot(d, {-1.0, -2.0, 0});
  EXPECT_THROW(sim.add_robot(d, {-0.9, -2.0, 0}), Error);  // overlaps robot 0
  EXPECT_THROW(sim.add_robot(d, {std::nan(""), 0, 0}), Error);
  EXPECT_EQ(sim.robot_count(), 1);
  EXPECT_THROW(Simulator(w, {0.0, 1}), Error);
}

}  // namespace
}  // namespace swarmmap::sim

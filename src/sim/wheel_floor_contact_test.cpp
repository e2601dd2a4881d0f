#include "sim/wheel_floor_contact.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/angle.hpp"
#include "core/error.hpp"
#include "sim/robot_profile.hpp"
#include "sim/sim_test_fixtures.hpp"
#include "sim/simulator.hpp"

namespace swarmmap::sim {
namespace {

// The 3pi+ wheels with only the error under test.
MotionModelSpec only(double ed, double axle_scale, double slip) {
  MotionModelSpec m;
  m.enabled = true;
  m.wheel_diameter_ratio = ed;
  m.axle_scale = axle_scale;
  m.slip_variance_m2_per_m = slip;
  return m;
}

TEST(WheelFloorContact, RigidContactIsTheKinematicTwistBitForBit) {
  DiffDrive d;
  d.wheel_radius_m = 0.016;
  d.axle_m = 0.096;
  d.max_accel_rad_s2 = 250;
  d.max_speed_rad_s = 93.75;
  RigidContact rigid;
  for (int i = 0; i < 50; ++i) {
    d.advance({30.0 + i, -12.5}, 0.01);
    const BodyTwist t = rigid.twist(d, {}, 0.01);
    EXPECT_EQ(t.linear_m_s, d.wheel_radius_m * (d.step_mean_rad_s[0] + d.step_mean_rad_s[1]) / 2);
    EXPECT_EQ(t.angular_rad_s,
              d.wheel_radius_m * (d.step_mean_rad_s[1] - d.step_mean_rad_s[0]) / d.axle_m);
  }
}

TEST(WheelFloorContact, ModelOffLeavesTheSimulationBitIdenticalWhateverItsParameters) {
  // Off, the model's parameters must not touch anything: same state hash as a description
  // that never had them (the thesis profile, as every existing scenario runs it).
  auto run = [](const RobotDescription& d) {
    Simulator sim(square_arena(2), {0.003, 7});
    sim.add_robot(d, {-1, 0.2, 0.3});
    for (int i = 0; i < 2000; ++i) {
      sim.set_command(0, {i < 1000 ? 8.0 : -3.0, 6.0});
      sim.step();
    }
    return sim.state_hash();
  };
  RobotDescription plain = profile("thesis-webots");
  RobotDescription tuned = plain;
  tuned.motion = only(1.05, 1.2, 1e-3);
  tuned.motion.enabled = false;
  EXPECT_EQ(run(plain), run(tuned));
  tuned.motion.enabled = true;
  EXPECT_NE(run(plain), run(tuned));
}

TEST(WheelFloorContact, DiametersKeepTheirMeanAndTheirRatio) {
  const SlipContact c(0.016, 0.096, only(1.01, 1.0, 0.0), Rng(1));
  EXPECT_NEAR(c.radius_m(1) / c.radius_m(0), 1.01, 1e-15);
  EXPECT_NEAR((c.radius_m(0) + c.radius_m(1)) / 2, 0.016, 1e-15);
}

// Measured variance of a wheel's per-step travel about its mean, at a steady wheel speed.
struct SlipStats {
  double mean_error_m, variance_m2, expected_m2;
};
SlipStats slip_at(double wheel_rad_s, double accel_rad_s2) {
  const MotionModelSpec m = only(1.0, 1.0, 1e-6);
  SlipContact c(0.016, 0.096, m, Rng(42));
  DiffDrive d;
  d.wheel_radius_m = 0.016;
  d.axle_m = 0.096;
  d.max_speed_rad_s = 1e9;
  const double dt = 0.01;
  const int n = 40000;
  double sum = 0, sum2 = 0, expected = 0;
  for (int i = 0; i < n; ++i) {
    // A steady speed, or a saw-tooth between +-0.5 s of the ramp so the accel stays constant.
    if (accel_rad_s2 > 0) {
      d.max_accel_rad_s2 = accel_rad_s2;
      const bool up = (i / 50) % 2 == 0;
      d.advance({up ? 1e9 : -1e9, 0}, dt);
    } else {
      d.speed_rad_s = {wheel_rad_s, 0};
      d.advance({wheel_rad_s, 0}, dt);
    }
    c.twist(d, {}, dt);
    const double nominal = 0.016 * d.step_mean_rad_s[0] * dt;
    const double e = c.last_travel_m()[0] - nominal;
    sum += e;
    sum2 += e * e;
    const double a = 2 * 0.016 * (d.speed_rad_s[0] - d.step_mean_rad_s[0]) / dt;
    expected += c.slip_variance_m2(nominal, 0.016 * d.speed_rad_s[0], a);
  }
  return {sum / n, sum2 / n - (sum / n) * (sum / n), expected / n};
}

TEST(WheelFloorContact, SlipVarianceGrowsWithSpeedAsConfigured) {
  // k0 = 1e-6 m^2/m, v_s = 1 m/s: a step of 10 ms at v has variance k0 v dt (1 + v).
  const SlipStats slow = slip_at(6.25, 0);  // 0.1 m/s: 1e-6 x 1e-3 x 1.1 = 1.10e-9 m^2
  const SlipStats fast = slip_at(62.5, 0);  // 1.0 m/s: 1e-6 x 1e-2 x 2.0 = 2.00e-8 m^2
  EXPECT_NEAR(slow.expected_m2, 1.10e-9, 1e-15);
  EXPECT_NEAR(fast.expected_m2, 2.00e-8, 1e-14);
  // 40000 draws: the sample variance is within 1.5 % (1 sigma 0.7 %).
  EXPECT_NEAR(slow.variance_m2 / slow.expected_m2, 1.0, 0.03);
  EXPECT_NEAR(fast.variance_m2 / fast.expected_m2, 1.0, 0.03);
  // Zero-mean: within 4 sigma of the mean of 40000 draws.
  EXPECT_LT(std::abs(slow.mean_error_m), 4 * std::sqrt(slow.expected_m2 / 40000));
  EXPECT_LT(std::abs(fast.mean_error_m), 4 * std::sqrt(fast.expected_m2 / 40000));
  // Per metre rolled the variance grows by (1 + v / v_s): 1.1 at 0.1 m/s, 2.0 at 1 m/s.
  EXPECT_NEAR((fast.variance_m2 / 1e-2) / (slow.variance_m2 / 1e-3), 2.0 / 1.1, 0.08);
}

TEST(WheelFloorContact, SlipVarianceGrowsWithAcceleration) {
  // 250 rad/s^2 on r = 0.016: 4 m/s^2, twice a_s = 2 m/s^2: per metre three times the
  // variance at rest speed, plus the speed term.
  const SlipStats ramp = slip_at(0, 250);
  EXPECT_NEAR(ramp.variance_m2 / ramp.expected_m2, 1.0, 0.03);
  // The saw-tooth 0 -> 2 m/s -> 0 has mean speed 1 m/s, as the steady run, so both roll the
  // same distance. Per metre the variance is k0 (1 + v + |a| / a_s) weighted by v: steady
  // (1 + 1) = 2, saw-tooth 1 + 2 + E[v^2] / E[v] = 3 + 4/3: a ratio of 13/6.
  const SlipStats steady = slip_at(62.5, 0);
  EXPECT_NEAR(ramp.variance_m2 / steady.variance_m2, 13.0 / 6.0, 0.1);
}

TEST(WheelFloorContact, UnequalDiametersCurveAStraightCommandAsTheGeometryPredicts) {
  // Ed = 1.01, no slip, equal wheel speeds: the right wheel rolls 1 % further, so the body
  // turns left on an arc of curvature k = 2 (Ed - 1) / ((Ed + 1) b) = 0.10365 / m.
  RobotDescription d = profile("pololu-3pi-plus");
  d.motion = only(1.01, 1.0, 0.0);
  Simulator sim(square_arena(3), {0.01, 1});
  sim.add_robot(d, {-1.5, -2, 0});
  sim.set_command(0, {15.625, 15.625});  // 0.25 m/s
  Pose2 last = sim.true_pose(0);
  double path = 0;
  for (int i = 0; i < 800; ++i) {  // 8 s, about 2 m
    sim.step();
    path += distance(sim.true_pose(0).position, last.position);
    last = sim.true_pose(0);
  }
  const double k = 2 * 0.01 / (2.01 * 0.096);
  EXPECT_NEAR(k, 0.103648, 1e-6);
  // Heading = k s; the chord from the start matches an arc of that radius.
  EXPECT_NEAR(last.yaw, k * path, 2e-4);
  const double chord = distance(last.position, {-1.5, -2});
  EXPECT_NEAR(chord, 2 / k * std::sin(k * path / 2), 1e-3);
  EXPECT_GT(last.y(), -2 + 0.15);  // it curved left, k s^2 / 2 = 0.2 m over 2 m
}

TEST(WheelFloorContact, TrueAxleScalesTheTurnInPlace) {
  // axle_scale 1.05: wheels that would turn the believed axle by 90 deg turn the robot by
  // 90 / 1.05 deg (Borenstein's Eb).
  RobotDescription d = profile("pololu-3pi-plus");
  d.motion = only(1.0, 1.05, 0.0);
  Simulator sim(square_arena(1), {0.01, 1});
  sim.add_robot(d, {0, 0, 0});
  sim.set_command(0, {-10, 10});
  for (int i = 0; i < 50; ++i) sim.step();  // about 1.6 rad
  sim.set_command(0, {0, 0});
  for (int i = 0; i < 20; ++i) sim.step();
  const auto a = sim.wheel_angles(0);
  const double believed = 0.016 * (a[1] - a[0]) / 0.096;
  EXPECT_NEAR(sim.true_pose(0).yaw, believed / 1.05, 2e-4);
  EXPECT_NEAR(sim.true_pose(0).position.norm(), 0.0, 1e-4);
}

TEST(WheelFloorContact, PinnedOnAWallTheWheelsKeepCountingWhileTheBodyStays) {
  // The 3pi+ with its realistic wheels (slip on) driven into the east face of a 2 m arena.
  const RobotDescription d = profile("pololu-3pi-plus");
  ASSERT_TRUE(d.motion.enabled);
  Simulator sim(square_arena(1), {0.01, 3});
  sim.add_robot(d, {0.5, 0, 0});
  sim.set_command(0, {12.5, 12.5});          // 0.2 m/s
  for (int i = 0; i < 300; ++i) sim.step();  // 3 s: the wall is 0.45 m away
  const Pose2 pinned = sim.true_pose(0);
  EXPECT_NEAR(pinned.x(), 1.0 - 0.0485, 3e-3);
  const auto before = sim.frame(0).wheel_angle_rad;
  for (int i = 0; i < 200; ++i) sim.step();  // 2 s more, pushing
  const auto after = sim.frame(0).wheel_angle_rad;
  const double q = kTwoPi / 358.3;  // encoder count
  for (int w = 0; w < 2; ++w) EXPECT_NEAR(after[w] - before[w], 12.5 * 2.0, 2 * q);
  EXPECT_LT(distance(sim.true_pose(0).position, pinned.position), 2e-3);
}

TEST(WheelFloorContact, RunsAreDeterministicAndSeedsDiffer) {
  const RobotDescription d = profile("pololu-3pi-plus");
  auto run = [&](std::uint64_t seed) {
    Simulator sim(square_arena(2), {0.01, seed});
    sim.add_robot(d, {0, 0, 0});
    sim.set_command(0, {20, 24});
    for (int i = 0; i < 500; ++i) sim.step();
    return std::make_pair(sim.state_hash(), sim.true_pose(0));
  };
  const auto a = run(5), b = run(5), c = run(6);
  EXPECT_EQ(a.first, b.first);
  EXPECT_EQ(a.second.x(), b.second.x());
  EXPECT_NE(a.first, c.first);
  EXPECT_NE(a.second.x(), c.second.x());
}

TEST(WheelFloorContact, ProfileKeysAreReadStrictly) {
  const std::string head =
      "body: {radius_m: 0.05}\n"
      "wheels: {radius_m: 0.016, axle_m: 0.096, max_speed_rad_s: 90, max_accel_rad_s2: 250}\n";
  const RobotProfile p = parse_robot_profile(
      head + "motion_model: {enabled: true, wheel_diameter_ratio: 1.004}\n", "x.yaml");
  EXPECT_TRUE(p.description.motion.enabled);
  EXPECT_EQ(p.description.motion.wheel_diameter_ratio, 1.004);
  EXPECT_EQ(p.description.motion.axle_scale, 1.02);  // the default
  EXPECT_FALSE(parse_robot_profile(head, "x.yaml").description.motion.enabled);
  auto fails = [&](const std::string& tail, const std::string& what) {
    try {
      parse_robot_profile(head + tail, "x.yaml");
      ADD_FAILURE() << "accepted: " << tail;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("x.yaml:3"), std::string::npos) << e.what();
    }
  };
  fails("motion_model: {wheel_diameter_ratio: 3}\n", "wheel_diameter_ratio");
  fails("motion_model: {slip_variance_m2_per_m: -1}\n", "slip_variance_m2_per_m");
  fails("motion_model: {slip: 1}\n", "slip");
  fails("gyro: {noise_density_rad_s_sqrt_hz: -0.1}\n", "noise_density_rad_s_sqrt_hz");
  fails("gyro: {bias: 0.1}\n", "bias");
}

}  // namespace
}  // namespace swarmmap::sim

#include "sim/friction_contact.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/error.hpp"
#include "sim/robot_profile.hpp"
#include "sim/sim_test_fixtures.hpp"
#include "sim/simulator.hpp"

namespace swarmmap::sim {
namespace {

constexpr double kDt = 0.003;

// The thesis robot with the friction model on and no acceleration limit on the servo's target
// (Webots' acceleration -1): what the thesis-webots-friction profile says.
RobotDescription friction_robot() {
  RobotDescription d = profile("thesis-webots");
  d.friction.enabled = true;
  d.max_wheel_accel_rad_s2 = 1e7;
  return d;
}

TEST(FrictionContact, ParametersFollowFromTheWbtsGeometryAtDensity1000) {
  const FrictionContactSpec s;  // the defaults are the .wbt's values
  const FrictionParameters p = friction_parameters(s, 0.035, 0.14);
  const double pi = std::numbers::pi;
  EXPECT_NEAR(p.body_mass_kg, 1000 * pi * 0.075 * 0.075 * 0.019, 1e-12);  // 0.3358 kg
  EXPECT_NEAR(p.body_mass_kg, 0.33576, 1e-5);
  EXPECT_NEAR(p.wheel_mass_kg, 0.038485, 1e-6);
  EXPECT_NEAR(p.caster_mass_kg, 0.0041888, 1e-7);
  EXPECT_NEAR(p.total_mass_kg, 0.421104, 1e-6);
  // The loads add up to the weight. Six contact points (two per wheel, one per caster ball)
  // share it equally: a wheel carries a third of the whole robot, a caster a sixth.
  EXPECT_NEAR(2 * p.wheel_load_n + 2 * p.caster_load_n, p.total_mass_kg * 9.81, 1e-12);
  EXPECT_NEAR(p.wheel_load_n, 0.421104 * 9.81 / 3, 1e-5);   // 1.377 N
  EXPECT_NEAR(p.caster_load_n, 0.421104 * 9.81 / 6, 1e-5);  // 0.689 N
  // mu N r: the most torque the floor takes from one wheel (issue 15: "about 0.07 N m" with
  // the whole weight on the wheels; 0.048 N m with the casters' share).
  EXPECT_NEAR(p.traction_limit_n * 0.035, 0.04819, 1e-4);
  EXPECT_NEAR(p.sliding_deceleration_m_s2(), 2 * p.wheel_load_n / (0.421104 + 2 * 0.4 * 0.0041888),
              1e-5);
  EXPECT_NEAR(p.sliding_deceleration_m_s2(), 6.488, 1e-3);
  // One contact point per wheel would be the four-support split: a quarter of the weight each.
  FrictionContactSpec one = s;
  one.wheel_contact_points = 1;
  EXPECT_NEAR(friction_parameters(one, 0.035, 0.14).wheel_load_n, 0.421104 * 9.81 / 4, 1e-5);
}

// Drives straight at `speed` (rad/s) until steady, then commands 0.
struct StopRun {
  double slide_m;         // body travel after the stop command
  double wheel_turn_rad;  // wheel angle after the stop command
  double start_slip_m;    // wheel rim travel minus body travel during the start
  double v_m_s;           // body speed before the stop
};
StopRun stop_from(double speed) {
  const RobotDescription d = friction_robot();
  Simulator sim(square_arena(2.5), {kDt, 1});
  sim.add_robot(d, {-2.0, 0.0, 0.0});
  sim.set_command(0, {speed, speed});
  for (int i = 0; i < 500; ++i) sim.step();  // 1.5 s
  StopRun out{};
  const double travelled = sim.true_pose(0).x() + 2.0;
  out.start_slip_m = d.wheel_radius_m * sim.wheel_angles(0)[0] - travelled;
  out.v_m_s = d.wheel_radius_m * speed;
  const double x0 = sim.true_pose(0).x();
  const double a0 = sim.wheel_angles(0)[0];
  sim.set_command(0, {0.0, 0.0});
  for (int i = 0; i < 300; ++i) sim.step();
  out.slide_m = sim.true_pose(0).x() - x0;
  out.wheel_turn_rad = sim.wheel_angles(0)[0] - a0;
  return out;
}

TEST(FrictionContact, TheRobotSlidesOnLockedWheelsAtAStopByVSquaredOverTwoA) {
  const FrictionParameters p = friction_parameters({}, 0.035, 0.14);
  const double a = p.sliding_deceleration_m_s2();  // 5.6 m/s^2: mu g times the wheels' share
  for (double speed : {10.0, 5.0, 2.0}) {
    const StopRun r = stop_from(speed);
    const double v = r.v_m_s;
    // The wheels lock within the step (10 N m servo), the encoders stop with them...
    EXPECT_EQ(r.wheel_turn_rad, 0.0) << speed;
    // ...and the body slides v^2 / (2 a), less at most one step's travel (the position takes
    // the new, lower velocity each step). 10.8 mm from 0.35 m/s.
    EXPECT_LE(r.slide_m, v * v / (2 * a) + 1e-9) << speed;
    EXPECT_GE(r.slide_m, v * v / (2 * a) - v * kDt) << speed;
    // The start slips by as much: the wheels spin up at once and the body follows at a.
    EXPECT_NEAR(r.start_slip_m, v * v / (2 * a), v * kDt) << speed;
  }
}

TEST(FrictionContact, AtOdesThirtyTwoMillisecondStepASlowStopDoesNotSlide) {
  // ODE resolves the contact once per basicTimeStep h: the friction impulse can take up to
  // mu N h per wheel, so a body slower than a h (0.21 m/s at 32 ms) stops within the step it
  // locks in, and a faster one slides h times the velocities it is left with, step by step:
  // h sum_k max(v0 - k a h, 0), not v0^2 / (2 a).
  constexpr double h = 0.032;
  const RobotDescription d = friction_robot();
  const double a = friction_parameters(d.friction, 0.035, 0.14).sliding_deceleration_m_s2();
  for (double speed : {8.0, 5.0, 2.0}) {
    Simulator sim(square_arena(2.5), {h, 1});
    sim.add_robot(d, {-2.0, 0.0, 0.0});
    sim.set_command(0, {speed, speed});
    for (int i = 0; i < 60; ++i) sim.step();
    const double x0 = sim.true_pose(0).x();
    const double a0 = sim.wheel_angles(0)[0];
    sim.set_command(0, {0.0, 0.0});
    for (int i = 0; i < 30; ++i) sim.step();
    const double v0 = 0.035 * speed;
    double expected = 0.0;
    for (double v = v0 - a * h; v > 0; v -= a * h) expected += v * h;
    EXPECT_EQ(sim.wheel_angles(0)[0] - a0, 0.0) << speed;
    EXPECT_NEAR(sim.true_pose(0).x() - x0, expected, 1e-6) << speed;  // Box2D keeps floats
  }
  // 8 rad/s (0.28 m/s): one step of 0.072 m/s, 2.3 mm, against 6.0 mm in continuous time.
  const double v0 = 0.28;
  EXPECT_NEAR((v0 - a * h) * h, 0.00232, 1e-5);
  EXPECT_LT(0.035 * 5.0, a * h);  // from 5 rad/s it stops without sliding
}

// Slide (m, along the heading) after a stop from `speed` rad/s at ODE's 32 ms step, driving at
// heading `yaw` from (-1.5, -1.5).
double slide_at_heading(const RobotDescription& d, double speed, double yaw) {
  constexpr double h = 0.032;
  Simulator sim(square_arena(2.5), {h, 1});
  sim.add_robot(d, {-1.5, -1.5, yaw});
  sim.set_command(0, {speed, speed});
  for (int i = 0; i < 60; ++i) sim.step();
  const Pose2 p0 = sim.true_pose(0);
  sim.set_command(0, {0.0, 0.0});
  for (int i = 0; i < 30; ++i) sim.step();
  const Pose2 p1 = sim.true_pose(0);
  return (p1.x() - p0.x()) * std::cos(yaw) + (p1.y() - p0.y()) * std::sin(yaw);
}

TEST(FrictionContact, OdesFrictionPyramidOnTheWorldAxesStopsADiagonalSlideSooner) {
  // Webots sets dContactApprox1 on every contact (WbSimulationCluster::fillSurfaceParameters)
  // and no fdir1, so ODE bounds the friction by mu N along dPlaneSpace's tangents of the floor's
  // normal, the world's x and y, separately (joints/contact.cpp): along a heading psi the
  // wheels can take mu N / max(|cos psi|, |sin psi|). On a diagonal that is sqrt(2) times the
  // axis-aligned bound: from 8 rad/s (0.28 m/s, 0.198 m/s on each axis) the body stops within
  // the 32 ms step it locks in (0.209 m/s per step on each axis) instead of sliding 2.3 mm.
  constexpr double h = 0.032;
  const RobotDescription d = friction_robot();
  const double a = friction_parameters(d.friction, 0.035, 0.14).sliding_deceleration_m_s2();
  auto expected = [&](double v0, double yaw) {
    const double ae = a / std::max(std::abs(std::cos(yaw)), std::abs(std::sin(yaw)));
    double x = 0.0;
    for (double v = v0 - ae * h; v > 0; v -= ae * h) x += v * h;
    return x;
  };
  const double pi = std::numbers::pi;
  for (double yaw : {0.0, pi / 2, pi / 6, pi / 4, 3 * pi / 4, -pi / 4}) {
    EXPECT_NEAR(slide_at_heading(d, 8.0, yaw), expected(0.28, yaw), 2e-6) << yaw;
  }
  EXPECT_NEAR(slide_at_heading(d, 8.0, 0.0), 0.00232, 1e-5);  // along an axis: 2.3 mm
  EXPECT_NEAR(slide_at_heading(d, 8.0, pi / 4), 0.0, 2e-6);   // on the diagonal: none
  EXPECT_GT(slide_at_heading(d, 8.0, pi / 6), 0.0005);        // 30 deg: in between
  EXPECT_LT(slide_at_heading(d, 8.0, pi / 6), 0.0020);
  // The isotropic bound (the friction circle): the axis-aligned slide at every heading.
  RobotDescription circle = d;
  circle.friction.world_axis_pyramid = false;
  EXPECT_NEAR(slide_at_heading(circle, 8.0, pi / 4), 0.00232, 1e-5);
}

TEST(FrictionContact, GentleAccelerationRollsWithoutSlip) {
  // Below the friction bound (r * 40 rad/s^2 = 1.4 m/s^2 < 5.6 m/s^2) the wheels stick: the
  // body moves r times the wheel angle, as with the rigid model.
  RobotDescription d = friction_robot();
  d.max_wheel_accel_rad_s2 = 40;
  Simulator sim(square_arena(2.5), {kDt, 1});
  sim.add_robot(d, {-2.0, 0.0, 0.0});
  sim.set_command(0, {8.0, 8.0});
  for (int i = 0; i < 400; ++i) sim.step();
  sim.set_command(0, {0.0, 0.0});
  for (int i = 0; i < 400; ++i) sim.step();
  const double rolled = d.wheel_radius_m * sim.wheel_angles(0)[0];
  EXPECT_GT(rolled, 0.3);
  // Box2D keeps positions in float: a few micrometres over 2 m.
  EXPECT_NEAR(sim.true_pose(0).x() + 2.0, rolled, 1e-5);
}

TEST(FrictionContact, PinnedAgainstAWallTheWheelsSpinAndTheEncodersCount) {
  const RobotDescription d = friction_robot();
  Simulator sim(square_arena(1.0), {kDt, 1});
  sim.add_robot(d, {0.5, 0.0, 0.0});  // facing the east wall, inner face at x = 1
  sim.set_command(0, {6.0, 6.0});
  for (int i = 0; i < 1000; ++i) sim.step();  // 3 s: 0.63 m of rolling, 0.42 m to the wall
  const double x0 = sim.true_pose(0).x();
  EXPECT_NEAR(x0, 1.0 - d.body_radius_m, 0.01);  // at the wall
  const auto a0 = sim.wheel_angles(0);
  for (int i = 0; i < 1000; ++i) sim.step();  // pinned for 3 s
  // The body does not move (Box2D's contact holds it) while both wheels turn at the command.
  EXPECT_NEAR(sim.true_pose(0).x(), x0, 1e-3);
  for (int w = 0; w < 2; ++w) EXPECT_NEAR(sim.wheel_angles(0)[w] - a0[w], 6.0 * 1000 * kDt, 1e-9);
}

TEST(FrictionContact, ASaturatedMotorAcceleratesWheelAndBodyTogether) {
  // With a motor weaker than the floor (tau < mu N r), the wheels do not slip and the motor's
  // torque accelerates the wheel and its half of the body: w' = tau / (I_w + r^2 M / 2).
  FrictionContactSpec s;
  s.max_torque_nm = 0.01;
  FrictionContact c(0.035, 0.14, s);
  const FrictionParameters& p = c.parameters();
  DiffDrive wheels;
  wheels.wheel_radius_m = 0.035;
  wheels.axle_m = 0.14;
  BodyVelocity body;
  double v = 0.0;
  for (int i = 0; i < 50; ++i) {        // 50 steps: 5.3 rad/s, below the target all along
    wheels.speed_rad_s = {10.0, 10.0};  // the servo's target, far above what 0.01 N m reaches
    const BodyTwist t = c.twist(wheels, body, kDt);
    v = t.linear_m_s;
    body.linear_m_s = {v, 0.0};
    body.yaw_rate_rad_s = t.angular_rad_s;
    EXPECT_TRUE(c.last_torque_limited()[0]);
    EXPECT_FALSE(c.last_slipping()[0]);
  }
  const double alpha = 0.01 / (p.wheel_inertia_kg_m2 + 0.035 * 0.035 * p.translation_mass_kg / 2);
  EXPECT_NEAR(wheels.speed_rad_s[0], alpha * 50 * kDt, 1e-9);
  EXPECT_NEAR(v, 0.035 * wheels.speed_rad_s[0], 1e-12);
  EXPECT_NEAR(body.yaw_rate_rad_s, 0.0, 1e-12);
}

TEST(FrictionContact, SpinningOnTheSpotStartsAndStopsAtTheFrictionTorque) {
  // Turning in place: the yaw acceleration is bounded by 2 mu N b / I_z, and the body overshoots
  // the locked wheels' heading by w^2 / (2 alpha) at the stop.
  const RobotDescription d = friction_robot();
  const FrictionParameters p = friction_parameters(d.friction, 0.035, 0.14);
  const double alpha = 2 * p.traction_limit_n * 0.07 / p.yaw_inertia_kg_m2;
  Simulator sim(square_arena(2.5), {kDt, 1});
  sim.add_robot(d, {0.0, 0.0, 0.0});
  sim.set_command(0, {-4.0, 4.0});
  for (int i = 0; i < 100; ++i) sim.step();
  const double w = 0.035 * 8.0 / 0.14;  // 2 rad/s
  sim.set_command(0, {0.0, 0.0});
  const double yaw0 = sim.true_pose(0).yaw;
  for (int i = 0; i < 200; ++i) sim.step();
  const double over = sim.true_pose(0).yaw - yaw0;
  EXPECT_LE(over, w * w / (2 * alpha) + 1e-9);
  EXPECT_GE(over, w * w / (2 * alpha) - w * kDt);
  EXPECT_NEAR(sim.true_pose(0).x(), 0.0, 1e-9);
}

TEST(FrictionContact, ProfileKeyIsReadStrictlyAndTheShippedProfileIsTheWbt) {
  const std::string head =
      "body: {radius_m: 0.078}\n"
      "wheels: {radius_m: 0.035, axle_m: 0.14, max_speed_rad_s: 10, max_accel_rad_s2: 1e7}\n";
  const RobotProfile p =
      parse_robot_profile(head + "friction_contact: {coulomb_friction: 0.5}\n", "x.yaml");
  EXPECT_TRUE(p.description.friction.enabled);
  EXPECT_EQ(p.description.friction.coulomb_friction, 0.5);
  EXPECT_EQ(p.description.friction.max_torque_nm, 10.0);  // the default
  auto fails = [&](const std::string& tail, const std::string& what) {
    try {
      parse_robot_profile(head + tail, "x.yaml");
      ADD_FAILURE() << "accepted: " << tail;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  fails("friction_contact: {mu: 1}\n", "mu");
  fails("friction_contact: {casters: 3}\n", "casters");
  fails("motion_model: {enabled: true}\nfriction_contact: {}\n", "enable one");
  // The shipped friction profile: the defaults, which are the .wbt's values.
  const RobotDescription d = profile("thesis-webots-friction");
  EXPECT_TRUE(d.friction.enabled);
  EXPECT_FALSE(d.motion.enabled);
  EXPECT_EQ(d.friction.coulomb_friction, 1.0);
  EXPECT_EQ(d.friction.body_cylinder_radius_m, 0.075);
  EXPECT_EQ(d.max_wheel_accel_rad_s2, 1e7);
  EXPECT_EQ(d.friction.wheel_contact_points, 2);
  EXPECT_FALSE(profile("thesis-webots").friction.enabled);
  fails("friction_contact: {wheel_contact_points: 0}\n", "wheel_contact_points");
  EXPECT_TRUE(d.friction.world_axis_pyramid);  // ODE's pyramid, as Webots sets it
  EXPECT_FALSE(
      parse_robot_profile(head + "friction_contact: {world_axis_pyramid: false}\n", "x.yaml")
          .description.friction.world_axis_pyramid);
  fails("friction_contact: {world_axis_pyramid: 2}\n", "world_axis_pyramid");
  // The friction profiles run at the .wbt's real step, the one ODE resolves the contact at.
  for (const char* name : {"thesis-webots-friction", "thesis-webots-p1-friction",
                           "thesis-webots-sonar-friction", "thesis-webots-p1-sonar-friction"}) {
    const RobotProfile f =
        load_robot_profile(std::string(SWARMMAP_ROOT) + "/profiles/" + name + ".yaml");
    EXPECT_DOUBLE_EQ(f.control_step_s, 0.032) << name;
    EXPECT_TRUE(f.description.friction.enabled) << name;
  }
}

}  // namespace
}  // namespace swarmmap::sim

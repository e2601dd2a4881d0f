#include "sim/robot_profile.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/angle.hpp"
#include "core/error.hpp"
#include "sim/webots_step.hpp"

namespace swarmmap::sim {
namespace {

std::string profile_path(const std::string& name) {
  return std::string(SWARMMAP_ROOT) + "/profiles/" + name + ".yaml";
}

// The message of the Error a text raises, or "" when it parses.
std::string error_of(const std::string& text) {
  try {
    parse_robot_profile(text, "bad.yaml");
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

const char* kMinimal = R"(body: {radius_m: 0.05}
wheels: {radius_m: 0.02, axle_m: 0.1, max_speed_rad_s: 20, max_accel_rad_s2: 100}
)";

TEST(RobotProfile, ThesisWebotsIsTheWbtRobot) {
  const RobotProfile p = load_robot_profile(profile_path("thesis-webots"));
  const RobotDescription& d = p.description;
  EXPECT_EQ(d.name, "thesis-webots");
  EXPECT_DOUBLE_EQ(p.control_step_s, 0.003);
  EXPECT_DOUBLE_EQ(d.body_radius_m, 0.078);
  EXPECT_DOUBLE_EQ(d.wheel_radius_m, 0.035);
  EXPECT_DOUBLE_EQ(d.axle_length_m, 0.14);
  EXPECT_DOUBLE_EQ(d.odometry_axle_m, 0.1497);
  EXPECT_DOUBLE_EQ(d.max_wheel_speed_rad_s, 10.0);
  ASSERT_EQ(d.distance_sensors.size(), 6u);
  const double angles[] = {0, -45, -90, 180, 90, 45};
  for (int k = 0; k < 6; ++k) {
    const DistanceSensorSpec& s = d.distance_sensors[k];
    EXPECT_EQ(s.name, "ds_" + std::to_string(k));
    EXPECT_EQ(s.type, DistanceSensorType::Laser);
    EXPECT_NEAR(s.mount.yaw, wrap_angle(deg2rad(angles[k])), 1e-12);
    EXPECT_NEAR(s.mount.position.norm(), 0.08, 1e-12);
    EXPECT_NEAR(s.mount.position.angle(), s.mount.yaw, 1e-12);
    EXPECT_DOUBLE_EQ(s.height_m, 0.085);
    ASSERT_EQ(s.lookup_table.size(), 2u);
    EXPECT_EQ(s.lookup_table[1], (LookupRow{2, 200, 0}));
    EXPECT_EQ(s.resolution, k == 4 ? 1.0 : -1.0);
  }
  EXPECT_TRUE(d.compass.present);
  EXPECT_TRUE(d.gps.present);
  EXPECT_FALSE(d.bumper.present);
}

TEST(RobotProfile, PrototypeOneIsOnTheFigure27RingAndThe60DegreeBaseIsNamed) {
  // Chapter 9.1 reads P1's sensors "como se ilustra en la Figura 27" (l.882): 45 deg apart.
  const RobotDescription d = load_robot_profile(profile_path("thesis-webots-p1-sonar")).description;
  const RobotDescription d60 =
      load_robot_profile(profile_path("thesis-webots-p1-60-sonar")).description;
  ASSERT_EQ(d.distance_sensors.size(), 6u);
  ASSERT_EQ(d60.distance_sensors.size(), 6u);
  const double angles45[] = {0, -45, -90, 180, 90, 45};
  const double angles60[] = {0, -60, -120, 180, 120, 60};
  for (int k = 0; k < 6; ++k) {
    EXPECT_NEAR(d.distance_sensors[k].mount.yaw, wrap_angle(deg2rad(angles45[k])), 1e-12);
    EXPECT_NEAR(d60.distance_sensors[k].mount.yaw, wrap_angle(deg2rad(angles60[k])), 1e-12);
  }
  const RobotDescription laser = load_robot_profile(profile_path("thesis-webots-p1")).description;
  EXPECT_NEAR(laser.distance_sensors[2].mount.yaw, deg2rad(-90), 1e-12);
  EXPECT_NEAR(laser.distance_sensors[4].mount.yaw, deg2rad(90), 1e-12);
}

TEST(RobotProfile, TheThesisSonarIsTheWbtSensorWithTypeSonar) {
  // One ray, table [0 0 0; 2 200 0], no noise; the HC-SR04 model is its own profile.
  for (const char* n : {"thesis-webots-sonar", "thesis-webots-p1-sonar"}) {
    const RobotDescription d = load_robot_profile(profile_path(n)).description;
    for (const auto& s : d.distance_sensors) {
      EXPECT_EQ(s.type, DistanceSensorType::Sonar) << n;
      EXPECT_EQ(s.number_of_rays, 1) << n;
      ASSERT_EQ(s.lookup_table.size(), 2u) << n;
      EXPECT_EQ(s.lookup_table[1].distance_m, 2.0);
      EXPECT_EQ(s.lookup_table[1].value, 200.0);
      for (const auto& r : s.lookup_table) EXPECT_EQ(r.noise, 0.0) << n;
    }
  }
  const RobotDescription h =
      load_robot_profile(profile_path("thesis-webots-sonar-hcsr04")).description;
  EXPECT_EQ(h.distance_sensors[0].number_of_rays, 5);
  EXPECT_DOUBLE_EQ(h.distance_sensors[0].lookup_table.back().noise, 0.005);
}

TEST(RobotProfile, WebotsStepRunsWholeBasicSteps) {
  // step(3) on Webots' default 32 ms basicTimeStep: one controller step per 32 ms.
  EXPECT_DOUBLE_EQ(webots_control_period_ms(3, 32), 32.0);
  EXPECT_DOUBLE_EQ(webots_control_period_ms(32, 32), 32.0);
  EXPECT_DOUBLE_EQ(webots_control_period_ms(33, 32), 64.0);
  EXPECT_DOUBLE_EQ(webots_control_period_ms(64, 16), 64.0);
  EXPECT_DOUBLE_EQ(webots_control_period_ms(3, 3), 3.0);
  EXPECT_DOUBLE_EQ(webots_control_period_ms(0.3 * 10, 1.5 * 2), 3.0);  // a multiple up to rounding
  const RobotProfile p = load_robot_profile(profile_path("thesis-webots-32ms"));
  EXPECT_DOUBLE_EQ(p.control_step_s, 0.032);
  EXPECT_DOUBLE_EQ(p.webots_basic_time_step_ms, 32.0);
  EXPECT_DOUBLE_EQ(p.webots_controller_step_ms, 3.0);
  // basic_time_step_ms defaults to Webots' 32; both keys together are an error.
  const std::string body = std::string(kMinimal);
  EXPECT_DOUBLE_EQ(
      parse_robot_profile("webots_step: {controller_step_ms: 40}\n" + body, "w").control_step_s,
      0.064);
  EXPECT_THROW(parse_robot_profile(
                   "control_step_s: 0.003\nwebots_step: {controller_step_ms: 3}\n" + body, "w"),
               Error);
}

TEST(RobotProfile, Pololu3piPlusStandardEdition) {
  const RobotDescription d = load_robot_profile_named(profile_path("pololu-3pi-plus")).description;
  EXPECT_DOUBLE_EQ(d.body_radius_m, 0.0485);
  EXPECT_DOUBLE_EQ(d.wheel_radius_m, 0.016);
  EXPECT_DOUBLE_EQ(d.encoders.counts_per_wheel_turn, 358.3);
  EXPECT_NEAR(d.max_wheel_speed_rad_s * d.wheel_radius_m, 1.5, 1e-12);  // 1.5 m/s
  EXPECT_TRUE(d.bumper.present);
  EXPECT_TRUE(d.lidars.empty());
  ASSERT_EQ(d.distance_sensors.size(), 6u);
  EXPECT_NEAR(d.distance_sensors[0].max_range_m(), 2.0, 1e-12);
  EXPECT_NEAR(d.distance_sensors[0].aperture_rad, deg2rad(25), 1e-4);
  const RobotDescription l = load_robot_profile(profile_path("pololu-3pi-plus-lidar")).description;
  ASSERT_EQ(l.lidars.size(), 1u);
  EXPECT_DOUBLE_EQ(l.lidars[0].max_range_m, 12.0);
  EXPECT_DOUBLE_EQ(l.lidars[0].rate_hz, 5.5);
  EXPECT_EQ(l.lidars[0].points_per_scan, 1450);
}

TEST(RobotProfile, EveryShippedProfileLoads) {
  for (const char* n :
       {"thesis-webots", "thesis-webots-sonar", "thesis-webots-p1", "thesis-webots-p1-sonar",
        "thesis-webots-p1-60", "thesis-webots-p1-60-sonar", "thesis-webots-sonar-hcsr04",
        "thesis-webots-p1-sonar-hcsr04", "thesis-webots-32ms", "thesis-webots-sonar-32ms",
        "thesis-webots-p1-32ms", "thesis-webots-p1-sonar-32ms", "pololu-3pi-plus",
        "pololu-3pi-plus-lidar"}) {
    const RobotProfile p = load_robot_profile(profile_path(n));
    EXPECT_EQ(p.description.name, n);
    EXPECT_EQ(p.description.distance_sensors.size(), 6u) << n;
  }
}

TEST(RobotProfile, FindProfileByNameFromTheRepository) {
  // Tests run from the repository root (CMake WORKING_DIRECTORY).
  const std::string p = find_profile("thesis-webots");
  EXPECT_NE(p.find("profiles/thesis-webots.yaml"), std::string::npos);
  EXPECT_THROW(find_profile("no-such-robot"), Error);
  EXPECT_THROW(find_profile("/nonexistent/dir/robot.yaml"), Error);
}

TEST(RobotProfile, MinimalProfileTakesDefaults) {
  const RobotProfile p = parse_robot_profile(kMinimal, "mini.yaml");
  EXPECT_EQ(p.description.name, "mini");
  EXPECT_EQ(p.control_step_s, 0.0);
  EXPECT_DOUBLE_EQ(p.description.odometry_axle_m, 0.1);
  EXPECT_TRUE(p.description.distance_sensors.empty());
}

TEST(RobotProfile, UnknownKeyNamesFileAndLine) {
  const std::string e = error_of(std::string(kMinimal) + "colour: red\n");
  EXPECT_NE(e.find("bad.yaml:3"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown key 'colour'"), std::string::npos) << e;
}

TEST(RobotProfile, MisspeltNestedKeyIsAnError) {
  const std::string e = error_of(R"(body: {radius_m: 0.05, mas_kg: 1}
wheels: {radius_m: 0.02, axle_m: 0.1, max_speed_rad_s: 20, max_accel_rad_s2: 100}
)");
  EXPECT_NE(e.find("bad.yaml:1"), std::string::npos) << e;
  EXPECT_NE(e.find("mas_kg"), std::string::npos) << e;
}

TEST(RobotProfile, BrokenValuesAreErrorsWithLines) {
  // Missing wheels.
  EXPECT_NE(error_of("body: {radius_m: 0.05}\n").find("missing required key 'wheels'"),
            std::string::npos);
  // Out of range.
  EXPECT_NE(error_of(R"(body: {radius_m: -1}
wheels: {radius_m: 0.02, axle_m: 0.1, max_speed_rad_s: 20, max_accel_rad_s2: 100}
)")
                .find("bad.yaml:1"),
            std::string::npos);
  // A laser with several rays.
  const std::string laser = error_of(std::string(kMinimal) + R"(distance_sensors:
  - {name: a, angle_deg: 0, type: laser, number_of_rays: 3}
)");
  EXPECT_NE(laser.find("bad.yaml:4"), std::string::npos) << laser;
  EXPECT_NE(laser.find("exactly one ray"), std::string::npos) << laser;
  // Distances not increasing.
  const std::string table = error_of(std::string(kMinimal) + R"(distance_sensors:
  - name: a
    angle_deg: 0
    lookup_table: [[0, 0, 0], [1, 100, 0], [0.5, 50, 0]]
)");
  EXPECT_NE(table.find("bad.yaml:6"), std::string::npos) << table;
  EXPECT_NE(table.find("increase"), std::string::npos) << table;
  // Unknown type.
  EXPECT_NE(error_of(std::string(kMinimal) + "distance_sensors:\n  - {name: a, angle_deg: 0, "
                                             "type: radar}\n")
                .find("not one of"),
            std::string::npos);
  // Duplicate sensor names, and a sensor without a mount.
  EXPECT_NE(error_of(std::string(kMinimal) + "distance_sensors:\n  - {name: a, angle_deg: 0}\n"
                                             "  - {name: a, angle_deg: 10}\n")
                .find("duplicate"),
            std::string::npos);
  EXPECT_NE(
      error_of(std::string(kMinimal) + "distance_sensors:\n  - {name: a}\n").find("angle_deg"),
      std::string::npos);
  // Not YAML at all.
  EXPECT_NE(error_of("body: [1, 2\n").find("bad.yaml"), std::string::npos);
}

TEST(RobotProfile, MissingFileIsAnErrorNamingIt) {
  try {
    load_robot_profile("/nonexistent/robot.yaml");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), "/nonexistent/robot.yaml");
  }
}

}  // namespace
}  // namespace swarmmap::sim

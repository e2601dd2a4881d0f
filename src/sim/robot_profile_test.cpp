#include "sim/robot_profile.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/angle.hpp"
#include "core/error.hpp"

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

TEST(RobotProfile, PrototypeOneSensorsAre60DegreesApart) {
  const RobotDescription d = load_robot_profile(profile_path("thesis-webots-p1-sonar")).description;
  ASSERT_EQ(d.distance_sensors.size(), 6u);
  const double angles[] = {0, -60, -120, 180, 120, 60};
  for (int k = 0; k < 6; ++k) {
    EXPECT_NEAR(d.distance_sensors[k].mount.yaw, wrap_angle(deg2rad(angles[k])), 1e-12);
    EXPECT_EQ(d.distance_sensors[k].type, DistanceSensorType::Sonar);
    EXPECT_EQ(d.distance_sensors[k].number_of_rays, 5);
  }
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
  for (const char* n : {"thesis-webots", "thesis-webots-sonar", "thesis-webots-p1",
                        "thesis-webots-p1-sonar", "pololu-3pi-plus", "pololu-3pi-plus-lidar"}) {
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

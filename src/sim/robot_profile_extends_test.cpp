// `extends:` in robot profiles: a profile that names a base gives only what differs, and reads
// exactly as the full copy it replaces.
#include <gtest/gtest.h>

#include <string>

#include "core/error.hpp"
#include "sim/robot_profile.hpp"
#include "world/scratch_dir.hpp"

namespace swarmmap::sim {
namespace {

using world::ScratchDir;

const char* kBase = R"(name: base
control_step_s: 0.003
point_correction_m: 0.04
body: {radius_m: 0.078, mass_kg: 0.34}
wheels: {radius_m: 0.035, axle_m: 0.14, odometry_axle_m: 0.1497, max_speed_rad_s: 10,
         max_accel_rad_s2: 1000}
encoders: {noise_rad: 0, resolution_rad: 0.001}
bumper: {present: true, arc_deg: 120}
distance_sensor_defaults: {ring_radius_m: 0.08, height_m: 0.085, type: laser,
                           lookup_table: [[0, 0, 0], [2, 200, 0]], aperture: 0.01}
distance_sensors:
  - {name: ds_0, angle_deg: 0}
  - {name: ds_1, angle_deg: -45, resolution: 1}
)";

std::string error_of(const std::string& path) {
  try {
    load_robot_profile(path);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(RobotProfileExtends, ReadsAsTheFullCopy) {
  ScratchDir dir("profile-extends");
  dir.write("base.yaml", kBase);
  const std::string overlay = dir.write("sonar.yaml", R"(extends: base
name: sonar
webots_step: {basic_time_step_ms: 32, controller_step_ms: 3}
wheels: {axle_m: 0.15}
encoders: {counts_per_wheel_turn: 360}
distance_sensor_defaults: {type: sonar}
)");
  // What the overlay means, written out in full: the base's list over the merged defaults; the
  // odometry axle keeps the base's given value; counts replace the base's resolution.
  const std::string full = dir.write("full.yaml", R"(name: sonar
webots_step: {basic_time_step_ms: 32, controller_step_ms: 3}
point_correction_m: 0.04
body: {radius_m: 0.078, mass_kg: 0.34}
wheels: {radius_m: 0.035, axle_m: 0.15, odometry_axle_m: 0.15, max_speed_rad_s: 10,
         max_accel_rad_s2: 1000}
encoders: {noise_rad: 0, counts_per_wheel_turn: 360}
bumper: {present: true, arc_deg: 120}
distance_sensor_defaults: {ring_radius_m: 0.08, height_m: 0.085, type: sonar,
                           lookup_table: [[0, 0, 0], [2, 200, 0]], aperture: 0.01}
distance_sensors:
  - {name: ds_0, angle_deg: 0}
  - {name: ds_1, angle_deg: -45, resolution: 1}
)");
  const RobotProfile a = load_robot_profile(overlay), b = load_robot_profile(full);
  EXPECT_EQ(a.description, b.description);
  EXPECT_EQ(a.control_step_s, b.control_step_s);
  EXPECT_DOUBLE_EQ(a.control_step_s, 0.032);
  EXPECT_EQ(a.webots_basic_time_step_ms, 32.0);
  ASSERT_EQ(a.description.distance_sensors.size(), 2u);
  EXPECT_EQ(a.description.distance_sensors[1].type, DistanceSensorType::Sonar);
  EXPECT_EQ(a.description.distance_sensors[1].resolution, 1.0);
  EXPECT_EQ(a.description.odometry_axle_m, 0.15);  // the given axle, not the base's belief
  EXPECT_EQ(a.path, overlay);
}

TEST(RobotProfileExtends, ANewListReplacesTheBasesAndAStepReplacesTheOther) {
  ScratchDir dir("profile-extends");
  dir.write("base.yaml", kBase);
  const RobotProfile p = load_robot_profile(dir.write("p.yaml", R"(extends: base.yaml
control_step_s: 0.01
distance_sensors: [{name: front, angle_deg: 0}]
lidars: [{name: lidar}]
)"));
  EXPECT_EQ(p.description.name, "p");  // the file's own name, not the base's
  EXPECT_DOUBLE_EQ(p.control_step_s, 0.01);
  ASSERT_EQ(p.description.distance_sensors.size(), 1u);
  EXPECT_EQ(p.description.distance_sensors[0].type, DistanceSensorType::Laser);  // base defaults
  EXPECT_NEAR(p.description.distance_sensors[0].mount.position.x, 0.08, 1e-12);
  EXPECT_EQ(p.description.lidars.size(), 1u);
  EXPECT_DOUBLE_EQ(p.description.body_radius_m, 0.078);
}

TEST(RobotProfileExtends, ShippedVariantsDifferFromTheirBaseOnlyInWhatTheyName) {
  const auto load = [](const std::string& n) {
    return load_robot_profile(std::string(SWARMMAP_ROOT) + "/profiles/" + n + ".yaml");
  };
  RobotProfile base = load("thesis-webots"), p1 = load("thesis-webots-p1");
  RobotProfile slow = load("thesis-webots-32ms");
  EXPECT_DOUBLE_EQ(slow.control_step_s, 0.032);
  p1.description.name = slow.description.name = base.description.name;
  EXPECT_EQ(p1.description, base.description);
  EXPECT_EQ(slow.description, base.description);
  RobotProfile sonar = load("thesis-webots-sonar");
  ASSERT_EQ(sonar.description.distance_sensors.size(), 6u);
  for (std::size_t k = 0; k < 6; ++k) {
    const DistanceSensorSpec& s = sonar.description.distance_sensors[k];
    EXPECT_EQ(s.type, DistanceSensorType::Sonar);
    DistanceSensorSpec as_laser = s;
    as_laser.type = DistanceSensorType::Laser;
    EXPECT_EQ(as_laser, base.description.distance_sensors[k]) << k;
  }
}

TEST(RobotProfileExtends, BadBasesAreErrorsAtTheirLine) {
  ScratchDir dir("profile-extends");
  const std::string self = dir.write("loop.yaml", "name: loop\nextends: loop\n");
  EXPECT_NE(error_of(self).find("loop.yaml:2"), std::string::npos) << error_of(self);
  EXPECT_NE(error_of(self).find("extends itself"), std::string::npos) << error_of(self);
  dir.write("a.yaml", "extends: b\n");
  const std::string b = dir.write("b.yaml", "extends: a\n");
  EXPECT_NE(error_of(b).find("extends itself"), std::string::npos) << error_of(b);
  const std::string missing = dir.write("m.yaml", "# a comment\nextends: no-such-robot\n");
  EXPECT_NE(error_of(missing).find("m.yaml:2"), std::string::npos) << error_of(missing);
  EXPECT_NE(error_of(missing).find("no-such-robot"), std::string::npos) << error_of(missing);
  const std::string no_path = dir.write("n.yaml", "extends: ./gone.yaml\n");
  EXPECT_NE(error_of(no_path).find("n.yaml:1"), std::string::npos) << error_of(no_path);
  // An error inside the base names the base.
  dir.write("broken.yaml", "body: {radius_m: -1}\nwheels: {}\n");
  const std::string over_broken = dir.write("o.yaml", "extends: broken\n");
  EXPECT_NE(error_of(over_broken).find("broken.yaml:1"), std::string::npos)
      << error_of(over_broken);
  // Without a base the required keys stay required, and defaults need a list.
  const std::string bare = dir.write("bare.yaml", "name: bare\n");
  EXPECT_NE(error_of(bare).find("body"), std::string::npos) << error_of(bare);
  const std::string defaults_only =
      dir.write("d.yaml", std::string(kBase).substr(0, std::string(kBase).find("distance_sensors:")));
  EXPECT_NE(error_of(defaults_only).find("without distance_sensors"), std::string::npos)
      << error_of(defaults_only);
  // The base's unknown key is still an error, and so is one of the extending file.
  dir.write("base.yaml", kBase);
  const std::string typo = dir.write("t.yaml", "extends: base\nwheels: {axel_m: 0.2}\n");
  EXPECT_NE(error_of(typo).find("t.yaml:2"), std::string::npos) << error_of(typo);
}

}  // namespace
}  // namespace swarmmap::sim

#include "world/wbt_world.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "core/error.hpp"
#include "world/polygon_ops.hpp"
#include "world/scratch_dir.hpp"

namespace swarmmap::world {
namespace {

using ::testing::HasSubstr;

World parse(const std::string& text, std::vector<std::string>& warnings) {
  return read_wbt_world(wbt::parse_wbt(text, "t.wbt"), warnings);
}

void expect_error_line(const std::string& text, int line, const std::string& part) {
  std::vector<std::string> warnings;
  try {
    parse(text, warnings);
    ADD_FAILURE() << "expected an Error containing '" << part << "'";
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), "t.wbt");
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_THAT(e.what(), HasSubstr(part));
  }
}

TEST(WbtWorld, ThesisWorldLoads) {
  if (!shared_present()) GTEST_SKIP() << "../shared missing";
  std::vector<std::string> warnings;
  const World w = load_wbt_world(repo_path("../shared/thesis/RobotDiferencial.wbt"), warnings);
  ASSERT_TRUE(w.arena);
  EXPECT_DOUBLE_EQ(w.arena->size_x, 5.0);
  EXPECT_DOUBLE_EQ(w.arena->size_y, 5.0);
  EXPECT_DOUBLE_EQ(w.arena->wall_thickness, 0.1);
  EXPECT_DOUBLE_EQ(w.arena->wall_height, 0.1);  // the PROTO default
  const YAML::Node maps = YAML::LoadFile(repo_path("../shared/thesis/maps.yaml"));
  ASSERT_EQ(w.walls.size(), 10u);
  for (const auto& wall : w.walls) {
    // "wall(k)": the same length as wall k of maps.yaml, thickness 0.08, height 0.1.
    const int k = wall.name[5] - '0';
    EXPECT_NEAR(wall.length, maps["maps"]["map1"]["walls"][k][3].as<double>(), 1e-12) << wall.name;
    EXPECT_NEAR(wall.thickness, 0.08, 1e-12);
    EXPECT_NEAR(wall.surface.height_m, 0.1, 1e-12);
  }
  EXPECT_EQ(w.walls[0].name, "wall(5)");
  EXPECT_NEAR(w.walls[0].center.x, 1.59, 1e-12);
  EXPECT_NEAR(w.walls[0].center.y, 1.93, 1e-12);
  EXPECT_NEAR(w.walls[0].yaw, -1.5707953071795862, 1e-12);
  ASSERT_EQ(w.boxes.size(), 3u);
  EXPECT_EQ(w.boxes[0].name, "BOX_0");
  EXPECT_NEAR(w.boxes[0].center.x, 0.737397, 1e-12);
  EXPECT_NEAR(w.boxes[0].yaw, 1.5708, 1e-12);
  for (const auto& b : w.boxes) {
    EXPECT_NEAR(b.length, 0.3, 1e-12);
    EXPECT_NEAR(b.thickness, 0.3, 1e-12);
    EXPECT_NEAR(b.surface.height_m, 0.3, 1e-12);
  }
  EXPECT_TRUE(w.discs.empty());     // the checkpoint cylinder is a visual Transform
  EXPECT_TRUE(w.polygons.empty());  // the green plates have no boundingObject

  ASSERT_EQ(w.robots.size(), 3u);
  const auto team = maps["starts"]["team"];
  for (std::size_t i = 0; i < 3; ++i) {
    const auto& r = w.robots[i];
    SCOPED_TRACE(r.name);
    EXPECT_NEAR(r.pose.x(), team[i][0].as<double>(), 1e-5);
    EXPECT_NEAR(r.pose.y(), team[i][1].as<double>(), 1e-5);
    // rotation pi (3.14) about z of a robot whose forward is -y: facing +y.
    EXPECT_NEAR(r.pose.yaw, 3.14 - kPi / 2, 1e-12);
    const auto& d = r.description;
    EXPECT_NEAR(d.wheel_radius_m, 0.035, 1e-12);
    EXPECT_NEAR(d.axle_length_m, 0.14, 1e-9);
    EXPECT_NEAR(d.body_radius_m, 0.078, 1e-12);
    EXPECT_TRUE(d.compass.present);
    EXPECT_TRUE(d.gps.present);
    ASSERT_EQ(d.distance_sensors.size(), 6u);
    const double expected_deg[] = {0, -45, -90, 180, 90, 45};
    for (int k = 0; k < 6; ++k) {
      const auto& s = d.distance_sensors[k];
      EXPECT_EQ(s.name, "ds_" + std::to_string(k));
      EXPECT_EQ(s.type, DistanceSensorType::Laser);
      EXPECT_NEAR(std::abs(angle_diff(s.mount.yaw, deg2rad(expected_deg[k]))), 0.0, deg2rad(0.2))
          << s.name;
      // On the ring of radius 0.08 m, at the angle it points to, 0.085 m above the floor.
      EXPECT_NEAR(s.mount.position.norm(), 0.08, 2e-4);
      EXPECT_NEAR(std::abs(angle_diff(s.mount.position.angle(), deg2rad(expected_deg[k]))), 0.0,
                  deg2rad(0.2));
      EXPECT_NEAR(s.height_m, 0.085, 1e-12);
      ASSERT_EQ(s.lookup_table.size(), 2u);
      EXPECT_EQ(s.lookup_table[1], (LookupRow{2.0, 200.0, 0.0}));
      EXPECT_DOUBLE_EQ(s.aperture_rad, 0.01);
      EXPECT_EQ(s.number_of_rays, 1);
      EXPECT_DOUBLE_EQ(s.resolution, k == 4 ? 1.0 : -1.0);
    }
  }
  ASSERT_TRUE(w.find_start("ROBOT_1(2)"));
  ASSERT_TRUE(w.find_start("robots"));
  EXPECT_EQ(w.find_start("robots")->poses.size(), 3u);
  // The supervisor Robot (line 1113) is not a robot; that is said, with its line.
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_THAT(warnings[0], HasSubstr("RobotDiferencial.wbt:1113:"));
}

TEST(WbtWorld, TransformNestingComposesTranslationsAndYaw) {
  std::vector<std::string> warnings;
  const World w = parse(R"(#VRML_SIM R2023a utf8
Transform {
  translation 1 0 0
  rotation 0 0 1 1.5707963267948966
  children [
    Transform { translation 1 0 0 rotation 0 0 1 0.5 children [
      DEF B Solid { translation 0 0 0.15 boundingObject DEF BB Box { size 0.4 0.2 0.3 } name "b" }
    ] }
    Solid { translation 0 2 0 name "reused" boundingObject USE BB }
  ]
}
)",
                        warnings);
  EXPECT_TRUE(warnings.empty());
  ASSERT_EQ(w.boxes.size(), 2u);
  EXPECT_EQ(w.boxes[0].name, "B");
  EXPECT_NEAR(w.boxes[0].center.x, 1.0, 1e-12);  // (1, 0) + R(90 deg) (1, 0)
  EXPECT_NEAR(w.boxes[0].center.y, 1.0, 1e-12);
  EXPECT_NEAR(w.boxes[0].yaw, kPi / 2 + 0.5, 1e-12);
  EXPECT_NEAR(w.boxes[0].length, 0.4, 1e-12);
  EXPECT_NEAR(w.boxes[0].thickness, 0.2, 1e-12);
  EXPECT_NEAR(w.boxes[0].surface.height_m, 0.3, 1e-12);
  // USE BB: the same Box under "reused", at (1, 0) + R(90 deg) (0, 2).
  EXPECT_EQ(w.boxes[1].name, "reused");
  EXPECT_NEAR(w.boxes[1].center.x, 1.0 - 2.0, 1e-12);
  EXPECT_NEAR(w.boxes[1].center.y, 0.0, 1e-12);
  EXPECT_NEAR(w.boxes[1].yaw, kPi / 2, 1e-12);
  EXPECT_NEAR(w.boxes[1].length, 0.4, 1e-12);
}

TEST(WbtWorld, NueWorldsAreTurnedToEnu) {
  std::vector<std::string> warnings;
  // R2021a: y up; x north, z east. A cylinder stands along its local y.
  const World w = parse(R"(#VRML_SIM R2021a utf8
WorldInfo { }
RectangleArena { floorSize 4 2 }
Solid { translation 1 0.2 2 boundingObject Cylinder { radius 0.1 height 0.4 } }
Solid { translation -1 0.05 0 rotation 0 1 0 0.3 boundingObject Box { size 0.5 0.1 0.2 } }
)",
                        warnings);
  EXPECT_TRUE(warnings.empty()) << (warnings.empty() ? "" : warnings[0]);
  ASSERT_TRUE(w.arena);
  // Floor x (north) 4 m, z (east) 2 m: east-west 2 m, north-south 4 m.
  EXPECT_NEAR(w.arena->size_x, 2.0, 1e-12);
  EXPECT_NEAR(w.arena->size_y, 4.0, 1e-12);
  ASSERT_EQ(w.discs.size(), 1u);
  EXPECT_NEAR(w.discs[0].center.x, 2.0, 1e-12);  // east = z
  EXPECT_NEAR(w.discs[0].center.y, 1.0, 1e-12);  // north = x
  EXPECT_NEAR(w.discs[0].radius, 0.1, 1e-12);
  EXPECT_NEAR(w.discs[0].surface.height_m, 0.4, 1e-12);
  ASSERT_EQ(w.boxes.size(), 1u);
  // Local x (north) turned 0.3 rad about up: the box's x axis points at yaw pi/2 + 0.3.
  EXPECT_NEAR(w.boxes[0].yaw, kPi / 2 + 0.3, 1e-12);
  EXPECT_NEAR(w.boxes[0].length, 0.5, 1e-12);
  EXPECT_NEAR(w.boxes[0].thickness, 0.2, 1e-12);
  EXPECT_NEAR(w.boxes[0].surface.height_m, 0.1, 1e-12);
}

TEST(WbtWorld, WhatIsNotUnderstoodIsSkippedWithItsLine) {
  std::vector<std::string> warnings;
  const World w = parse(R"(#VRML_SIM R2023a utf8
Floor { size 10 10 }
Solid {
  translation 0 0 0.0005
  boundingObject Box { size 1 1 0.001 }
}
Solid {
  rotation 1 0 0 0.7
  boundingObject Box { size 1 1 1 }
}
Solid { boundingObject Mesh { url ["a.stl"] } }
WoodenBox { translation 2 0 0.3 }
Wall { translation 0 3 0 }
)",
                        warnings);
  ASSERT_EQ(warnings.size(), 4u);
  EXPECT_THAT(warnings[0], HasSubstr("t.wbt:2: Floor at line 2 is not understood"));
  EXPECT_THAT(warnings[1], HasSubstr("t.wbt:5:"));
  EXPECT_THAT(warnings[1], HasSubstr("on the floor"));
  EXPECT_THAT(warnings[2], HasSubstr("t.wbt:9: Box is tilted"));
  EXPECT_THAT(warnings[3], HasSubstr("t.wbt:11:"));
  EXPECT_THAT(warnings[3], HasSubstr("Mesh"));
  // The tilted unit cube: its projection is a rectangle 1 x (cos 0.7 + sin 0.7).
  ASSERT_EQ(w.polygons.size(), 1u);
  ASSERT_EQ(w.polygons[0].vertices.size(), 4u);
  EXPECT_NEAR(signed_area(w.polygons[0].vertices), std::cos(0.7) + std::sin(0.7), 1e-12);
  ASSERT_EQ(w.boxes.size(), 1u);  // the WoodenBox, default 0.6 m
  EXPECT_NEAR(w.boxes[0].length, 0.6, 1e-12);
  EXPECT_NEAR(w.boxes[0].center.x, 2.0, 1e-12);
  ASSERT_EQ(w.walls.size(), 1u);  // Wall PROTO defaults: size 1 0.1 2.4
  EXPECT_NEAR(w.walls[0].length, 1.0, 1e-12);
  EXPECT_NEAR(w.walls[0].thickness, 0.1, 1e-12);
  EXPECT_NEAR(w.walls[0].surface.height_m, 2.4, 1e-12);
}

TEST(WbtWorld, RobotWithoutWheelsFacesItsXAxis) {
  std::vector<std::string> warnings;
  const World w = parse(R"(#VRML_SIM R2023a utf8
Robot {
  translation 1 2 0
  rotation 0 0 1 0.5
  boundingObject Cylinder { radius 0.05 height 0.1 }
  children [
    DistanceSensor { translation 0.05 0 0.02 rotation 0 0 1 0.25 name "front" type "sonar"
                     numberOfRays 3 lookupTable [0 0 0.1, 1 1000 0.1] aperture 0.5 }
  ]
}
)",
                        warnings);
  ASSERT_EQ(w.robots.size(), 1u);
  const auto& r = w.robots[0];
  EXPECT_EQ(r.name, "robot");
  EXPECT_NEAR(r.pose.yaw, 0.5, 1e-12);
  EXPECT_NEAR(r.description.body_radius_m, 0.05, 1e-12);
  ASSERT_EQ(r.description.distance_sensors.size(), 1u);
  const auto& s = r.description.distance_sensors[0];
  EXPECT_NEAR(s.mount.x(), 0.05, 1e-12);
  EXPECT_NEAR(s.mount.y(), 0.0, 1e-12);
  EXPECT_NEAR(s.mount.yaw, 0.25, 1e-12);
  EXPECT_EQ(s.type, DistanceSensorType::Sonar);
  EXPECT_EQ(s.number_of_rays, 3);
  EXPECT_DOUBLE_EQ(s.lookup_table[0].noise, 0.1);
  EXPECT_FALSE(r.description.compass.present);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_THAT(warnings[0], HasSubstr("0 drive wheel"));
}

TEST(WbtWorld, BadFieldsAreErrorsAtTheirLine) {
  expect_error_line("#VRML_SIM R2023a utf8\nSolid {\n  rotation 0 0 1\n}\n", 3, "4 numbers");
  expect_error_line("#VRML_SIM R2023a utf8\nSolid {\n  rotation 0 0 0 1\n}\n", 3, "non-zero");
  expect_error_line("#VRML_SIM R2023a utf8\nWall {\n  size 1 2\n}\n", 3, "3 numbers");
  expect_error_line("#VRML_SIM R2023a utf8\nRectangleArena {\n  floorSize 0 5\n}\n", 2, "positive");
  expect_error_line("#VRML_SIM R2023a utf8\nWorldInfo { coordinateSystem \"XYZ\" }\n", 2, "XYZ");
  expect_error_line(
      "#VRML_SIM R2023a utf8\nRobot { children [\n DistanceSensor {\n lookupTable [0 0 0 1 1]\n } "
      "] }\n",
      4, "rows of 3");
  expect_error_line(
      "#VRML_SIM R2023a utf8\nRobot { children [\n DistanceSensor {\n type \"radar\"\n } ] }\n", 4,
      "radar");
}

}  // namespace
}  // namespace swarmmap::world

// Robot PROTOs in a Webots world (the E-puck and its class): placed as starts with their name and
// pose, not skipped as "not understood".
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "world/wbt_parser.hpp"
#include "world/wbt_world.hpp"

namespace swarmmap::world {
namespace {

using ::testing::HasSubstr;

TEST(WbtRobotProto, EpuckAndOtherRobotProtosBecomeStarts) {
  const std::string text =
      "#VRML_SIM R2023b utf8\n"                                                         // 1
      "EXTERNPROTO \"webots://projects/robots/gctronic/e-puck/protos/E-puck.proto\"\n"  // 2
      "E-puck {\n"                                                                      // 3
      "  translation 0.25 -0.1 0\n"                                                     // 4
      "  rotation 0 0 1 1.5708\n"                                                       // 5
      "}\n"                                                                             // 6
      "E-puck {\n  translation -0.3 0.2 0\n  name \"scout\"\n}\n"                       // 7-10
      "E-puck {\n  translation 0.5 0.5 0\n  rotation 0 0 1 3.14159\n}\n"                // 11-14
      "MyBot {\n  translation 1 2 0\n  controller \"walker\"\n}\n"                      // 15-18
      "MyLamp {\n  translation 1 2 0\n}\n";                                             // 19-21
  std::vector<std::string> warnings;
  const World w = read_wbt_world(wbt::parse_wbt(text, "t.wbt"), warnings);
  ASSERT_EQ(w.starts.size(), 5u);
  EXPECT_EQ(w.starts[0].name, "e-puck");  // the PROTO's default name
  EXPECT_DOUBLE_EQ(w.starts[0].poses[0].x(), 0.25);
  EXPECT_DOUBLE_EQ(w.starts[0].poses[0].y(), -0.1);
  EXPECT_NEAR(w.starts[0].poses[0].yaw, 1.5708, 1e-9);  // faces its +x
  EXPECT_EQ(w.starts[1].name, "scout");
  EXPECT_NEAR(w.starts[1].poses[0].yaw, 0.0, 1e-12);
  EXPECT_EQ(w.starts[2].name, "e-puck#1");  // a second default name
  EXPECT_NEAR(std::abs(w.starts[2].poses[0].yaw), 3.14159, 1e-9);
  EXPECT_EQ(w.starts[3].name, "MyBot");  // any PROTO that sets a Robot's controller
  EXPECT_EQ(w.starts[4].name, "robots");
  EXPECT_EQ(w.starts[4].poses.size(), 4u);
  EXPECT_TRUE(w.robots.empty());
  // Each placement is noted; the lamp (no controller, not a known robot) is still skipped.
  ASSERT_EQ(warnings.size(), 5u);
  EXPECT_THAT(warnings[0], HasSubstr("t.wbt:3:"));
  EXPECT_THAT(warnings[0], HasSubstr("placed as start 'e-puck'"));
  EXPECT_THAT(warnings[4], HasSubstr("t.wbt:19:"));
  EXPECT_THAT(warnings[4], HasSubstr("not understood"));
}

}  // namespace
}  // namespace swarmmap::world

#include "viewer/run_topics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>

#include "core/error.hpp"
#include "world/scratch_dir.hpp"

namespace swarmmap::viewer {
namespace {

constexpr const char* kHeader =
    "t_s,robot,true_x_m,true_y_m,true_yaw_rad,est_x_m,est_y_m,est_yaw_rad,gps_x_m,gps_y_m\n";

TEST(RunTopics, ReadsRobotsChannelsAndInterpolatesPoses) {
  world::ScratchDir d("viewer-topics");
  d.write("trajectory.csv", std::string(kHeader) +
                                "0.000000,a,0.0,0.0,3.0,0.1,0.0,3.0,,\n"
                                "0.000000,b,5.0,5.0,0.0,5.0,5.0,0.0,,\n"
                                "1.000000,a,1.0,2.0,-3.0,1.1,2.0,-3.0,,\n"
                                "1.000000,b,5.0,6.0,1.0,5.0,6.0,1.0,,\n");
  d.write("events.jsonl",
          "{\"t_s\":0.5,\"robot\":\"a\",\"kind\":\"collision\",\"detail\":\"wall\"}\n"
          "{\"t_s\":0.25,\"robot\":\"b\",\"kind\":\"node\",\"detail\":\"turn\"}\n");
  const RunTopics t = RunTopics::load(d.path(""));
  ASSERT_EQ(t.robots(), (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(t.end_ns(), 1000000000);
  std::vector<std::string> topics;
  for (const Channel& c : t.channels()) topics.push_back(c.topic);
  EXPECT_EQ(topics,
            (std::vector<std::string>{"/events", "/a/tf", "/a/true_pose", "/a/estimated_pose",
                                      "/b/tf", "/b/true_pose", "/b/estimated_pose"}));
  // Halfway: positions linear; the yaw from 3.0 to -3.0 goes the short way, through pi.
  const PoseSample p = t.pose_at(0, 0.5);
  EXPECT_DOUBLE_EQ(p.true_x, 0.5);
  EXPECT_DOUBLE_EQ(p.true_y, 1.0);
  EXPECT_DOUBLE_EQ(p.est_x, 0.6);
  EXPECT_NEAR(std::abs(p.true_yaw), std::numbers::pi, 1e-12);
  // At a sample and beyond the ends: the sample itself.
  EXPECT_DOUBLE_EQ(t.pose_at(1, 1.0).true_y, 6.0);
  EXPECT_DOUBLE_EQ(t.pose_at(1, 7.0).true_yaw, 1.0);
  EXPECT_DOUBLE_EQ(t.pose_at(0, -1.0).true_x, 0.0);

  // The pose channel's message at 0.5 s, and the log in time order with its levels.
  const auto m = nlohmann::json::parse(*t.state_at(3, 500000000));
  EXPECT_DOUBLE_EQ(m["pose"]["position"]["x"].get<double>(), 0.5);
  EXPECT_EQ(m["timestamp"]["nsec"].get<int>(), 500000000);
  const auto log = t.between(1, -1, t.end_ns());
  ASSERT_EQ(log.size(), 2u);
  EXPECT_EQ(log[0]->t_ns, 250000000);
  EXPECT_EQ(nlohmann::json::parse(*log[1]->json)["level"].get<int>(), 3);  // a collision: warning
  EXPECT_EQ(nlohmann::json::parse(*log[1]->json)["message"].get<std::string>(), "collision: wall");
  EXPECT_EQ(t.between(1, 250000000, 400000000).size(), 0u);
  EXPECT_EQ(t.state_at(1, 0), nullptr);  // no event yet at t = 0
  EXPECT_NE(t.state_at(1, 300000000), nullptr);
}

TEST(RunTopics, MalformedFilesNameTheFileAndLine) {
  world::ScratchDir d("viewer-bad");
  d.write("trajectory.csv", std::string(kHeader) + "0.0,a,1,2,3,4,5,6,,\n0.1,a,1,x,3,4,5,6,,\n");
  try {
    (void)RunTopics::load(d.path(""));
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.line(), 3);
    EXPECT_NE(e.file().find("trajectory.csv"), std::string::npos);
  }
  world::ScratchDir e("viewer-empty");
  EXPECT_THROW((void)RunTopics::load(e.path("")), Error);  // no trajectory.csv
  EXPECT_THROW((void)RunTopics::load(e.path("missing")), Error);
}

TEST(Base64, KnownVectors) {
  EXPECT_EQ(base64(""), "");
  EXPECT_EQ(base64("f"), "Zg==");
  EXPECT_EQ(base64("fo"), "Zm8=");
  EXPECT_EQ(base64("foo"), "Zm9v");
  EXPECT_EQ(base64(std::string("\xff\x00\x64", 3)), "/wBk");
}

}  // namespace
}  // namespace swarmmap::viewer

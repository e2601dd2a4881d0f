#include "team/fusion_centre.hpp"

#include <gtest/gtest.h>

#include "team/wire.hpp"

namespace swarmmap::team {
namespace {

TEST(MapShare, MessagesRoundTrip) {
  ObstaclePointsMsg m{2, {1.5, -0.25}, {{0.1, 0.2}, {-1.0, 3.0}}};
  const auto msg = encode(m, 2, 99);
  EXPECT_EQ(msg.topic, kTopicObstaclePoints);
  const auto back = decode_obstacle_points(msg);
  ASSERT_TRUE(back);
  EXPECT_EQ(back->robot, 2);
  EXPECT_DOUBLE_EQ(back->start_offset_m.x, 1.5);
  ASSERT_EQ(back->points.size(), 2u);
  EXPECT_NEAR(back->points[1].y, 3.0, 1e-6);
  EXPECT_FALSE(decode_merged_map(msg));
}

TEST(MapShare, TruncatedPayloadIsAWireError) {
  auto msg = encode(ObstaclePointsMsg{0, {0, 0}, {{1, 1}, {2, 2}}}, 0, 1);
  msg.payload.resize(msg.payload.size() - 3);
  EXPECT_THROW(decode_obstacle_points(msg), WireError);
}

TEST(FusionCentre, MergesInWorldFrameAndDeduplicates) {
  // Two robots see the same wall point (world (1.0, 2.0)) from different start offsets.
  const ObstaclePointsMsg a{0, {0.0, 0.0}, {{1.0, 2.0}, {0.5, 0.5}}};
  const ObstaclePointsMsg b{1, {2.0, 1.0}, {{-1.0, 1.0}, {3.0, 3.0}}};
  const auto merged = FusionCentre::merge({a, b}, 0.01);
  ASSERT_EQ(merged.size(), 3u);
  EXPECT_NEAR(merged[2].x, 5.0, 1e-12);
  EXPECT_NEAR(merged[2].y, 4.0, 1e-12);
}

TEST(FusionCentre, AnswersEveryReporterOnceWhenAllReported) {
  FusionCentreConfig cfg;
  cfg.expected_robots = 2;
  cfg.goal = {{-0.57, 1.14}, 0.6};
  FusionCentre fc(100, cfg);
  EXPECT_TRUE(fc.step(0.0, {encode(ObstaclePointsMsg{0, {0, 0}, {{1, 1}}}, 0, 100)}).empty());
  const auto out = fc.step(0.5, {encode(ObstaclePointsMsg{1, {1, 0}, {{1, 1}}}, 1, 100)});
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].to, 0);
  EXPECT_EQ(out[1].to, 1);
  const auto mm = decode_merged_map(out[0]);
  ASSERT_TRUE(mm);
  EXPECT_EQ(mm->contributors, 2);
  EXPECT_EQ(mm->points.size(), 2u);
  EXPECT_DOUBLE_EQ(mm->goal.radius_m, 0.6);
  EXPECT_TRUE(fc.step(1.0, {}).empty());
}

TEST(FusionCentre, AnswersAfterDeadlineWithWhatItHas) {
  FusionCentreConfig cfg;
  cfg.expected_robots = 3;
  cfg.deadline_s = 10.0;
  FusionCentre fc(100, cfg);
  fc.step(1.0, {encode(ObstaclePointsMsg{0, {0, 0}, {{1, 1}}}, 0, 100)});
  EXPECT_TRUE(fc.step(10.9, {}).empty());
  const auto out = fc.step(11.0, {});
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(decode_merged_map(out[0])->contributors, 1);
  // A late reporter (or one whose answer was lost and who sends again) gets the map as merged.
  const auto late = fc.step(12.0, {encode(ObstaclePointsMsg{2, {5, 5}, {{1, 1}}}, 2, 100)});
  ASSERT_EQ(late.size(), 1u);
  EXPECT_EQ(late[0].to, 2);
  const auto mm = decode_merged_map(late[0]);
  ASSERT_TRUE(mm);
  EXPECT_EQ(mm->contributors, 1);
  ASSERT_EQ(mm->points.size(), 1u);
  EXPECT_DOUBLE_EQ(mm->points[0].x, 1.0);
}

}  // namespace
}  // namespace swarmmap::team

// The Kummerle et al. 2009 metric on hand-made trajectories whose errors are known.
#include "slam/relations.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/error.hpp"

namespace swarmmap::slam {
namespace {

TEST(Relations, PerfectTrajectoryScoresZero) {
  const std::vector<StampedPose> t{{10, {0, 0, 0}}, {11, {1, 0, kPi / 2}}, {12, {1, 2, kPi}}};
  const std::vector<Relation> r{{10, 11, Pose2(1, 0, kPi / 2), 1},
                                {11, 12, Pose2(2, 0, kPi / 2), 2}};
  const RelationMetrics m = evaluate_relations(t, r, "r");
  EXPECT_EQ(m.used, 2);
  EXPECT_EQ(m.stamps_exact, 4);
  EXPECT_NEAR(m.translation_m.mean, 0, 1e-12);
  EXPECT_NEAR(m.rotation_deg.max, 0, 1e-9);
}

TEST(Relations, KnownErrors) {
  // Estimate: the robot drives 1 m east, then 1 m east again turning 10 degrees.
  const std::vector<StampedPose> t{{0, {0, 0, 0}}, {1, {1, 0, 0}}, {2, {2, 0, deg2rad(10)}}};
  // Relation 1 says 1.1 m (error 0.1 m, 0 deg); relation 2 says 1 m with no turn (error: the
  // estimate is 1 m ahead, rotated 10 degrees: 0 m, 10 deg); relation 3 (0 -> 2) says (2, 0.3)
  // and 0 deg: the error is the estimate (2, 0, 10 deg) seen from (2, 0.3, 0): (0, -0.3), 10 deg.
  const std::vector<Relation> r{
      {0, 1, Pose2(1.1, 0, 0), 1}, {1, 2, Pose2(1, 0, 0), 2}, {0, 2, Pose2(2, 0.3, 0), 3}};
  const RelationMetrics m = evaluate_relations(t, r, "r");
  ASSERT_EQ(m.used, 3);
  EXPECT_NEAR(m.translation_m.mean, (0.1 + 0 + 0.3) / 3, 1e-12);
  EXPECT_NEAR(m.translation_m.max, 0.3, 1e-12);
  const double mean = 0.4 / 3;
  EXPECT_NEAR(
      m.translation_m.std,
      std::sqrt((std::pow(0.1 - mean, 2) + std::pow(mean, 2) + std::pow(0.3 - mean, 2)) / 3),
      1e-12);
  EXPECT_NEAR(m.translation_sq_m2.mean, (0.01 + 0.09) / 3, 1e-12);
  EXPECT_NEAR(m.rotation_deg.mean, 20.0 / 3, 1e-9);
  EXPECT_NEAR(m.rotation_sq_deg2.mean, 200.0 / 3, 1e-7);
  EXPECT_NEAR(m.rotation_deg.max, 10, 1e-9);
}

TEST(Relations, InterpolationUnmatchedAndForeignStamps) {
  const std::vector<StampedPose> t{
      {0, {0, 0, 0}}, {1, {1, 0, 0}}, {5, {5, 0, 0}}, {5.2, {5.2, 0, 0}}};
  // 0.5 lies between stamps 0 and 1 (interpolated: x = 0.5); 3 is 2 s from any pose.
  const std::vector<Relation> r{
      {0.5, 1, Pose2(0.5, 0, 0), 1}, {3, 5, Pose2(2, 0, 0), 2}, {5, 5.1, Pose2(0.1, 0, 0), 3}};
  const RelationMetrics m = evaluate_relations(t, r, "r", 0.5);
  EXPECT_EQ(m.relations, 3);
  EXPECT_EQ(m.used, 2);
  EXPECT_EQ(m.unmatched, 1);
  EXPECT_EQ(m.stamps_exact, 2);
  EXPECT_EQ(m.stamps_interpolated, 2);
  EXPECT_NEAR(m.translation_m.max, 0, 1e-12);
  try {
    evaluate_relations(t, {{0, 1, {}, 1}, {100, 101, {}, 7}}, "rel.txt");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), "rel.txt");
    EXPECT_EQ(e.line(), 7);
    EXPECT_NE(std::string(e.what()).find("outside the log's time span"), std::string::npos);
  }
}

TEST(Relations, ReadsTheFileAndNamesBadLines) {
  const auto p = (std::filesystem::temp_directory_path() / "swarmmap_rel_test.txt").string();
  std::ofstream(p) << "1.5 2.5 0.1 0.2 0 0 0 -1.68\n\n2.5 3.5 0 0 0 0 0 0\n";
  const auto r = read_relations(p);
  ASSERT_EQ(r.size(), 2u);
  EXPECT_DOUBLE_EQ(r[0].t1_s, 1.5);
  EXPECT_DOUBLE_EQ(r[0].relative.y(), 0.2);
  EXPECT_DOUBLE_EQ(r[0].relative.yaw, -1.68);
  EXPECT_EQ(r[1].line, 3);
  std::ofstream(p) << "1 2 0 0 0 0 0 0\n1 2 0 0 0 0 zero 0\n";
  try {
    read_relations(p);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.line(), 2);
    EXPECT_NE(std::string(e.what()).find("field 7 (pitch)"), std::string::npos) << e.what();
  }
  std::ofstream(p) << "1 2 0 0 0\n";
  EXPECT_THROW(read_relations(p), Error);
}

}  // namespace
}  // namespace swarmmap::slam

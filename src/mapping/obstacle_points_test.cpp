#include "mapping/obstacle_points.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "mapping/mapping_test_robot.hpp"

namespace swarmmap::mapping {
namespace {

TEST(DistanceSensorModel, InvertsTheThesisTable) {
  const DistanceSensorModel m(testing::thesis_robot().distance_sensors[0]);
  EXPECT_DOUBLE_EQ(m.distance_m(150.0), 1.5);
  EXPECT_DOUBLE_EQ(m.distance_m(0.0), 0.0);
  EXPECT_DOUBLE_EQ(m.distance_m(250.0), 2.0);  // clamped past the last row
  EXPECT_TRUE(m.nothing_seen(199.0, 0.01));
  EXPECT_TRUE(m.nothing_seen(200.0, 0.01));
  EXPECT_FALSE(m.nothing_seen(198.9, 0.01));
}

TEST(DistanceSensorModel, InvertsADecreasingTable) {
  DistanceSensorSpec s;
  s.name = "ir";
  s.lookup_table = {{0.0, 1000.0, 0.0}, {0.1, 500.0, 0.0}, {0.3, 100.0, 0.0}};
  const DistanceSensorModel m(s);
  EXPECT_DOUBLE_EQ(m.distance_m(750.0), 0.05);
  EXPECT_DOUBLE_EQ(m.distance_m(300.0), 0.2);
  EXPECT_DOUBLE_EQ(m.distance_m(50.0), 0.3);
  s.lookup_table = {{0.0, 0.0, 0.0}, {0.1, 10.0, 0.0}, {0.2, 5.0, 0.0}};
  EXPECT_THROW(DistanceSensorModel{s}, Error);  // up then down
  s.lookup_table = {{0.0, 5.0, 0.0}, {0.1, 5.0, 0.0}};
  EXPECT_THROW(DistanceSensorModel{s}, Error);  // constant
}

TEST(DistanceSensorModel, APlateauMapsToItsNearestDistance) {
  // The thesis sonar profile: 2 cm below 0.02 m, then linear to 200 cm at 2 m.
  DistanceSensorSpec s;
  s.name = "sonar";
  s.lookup_table = {{0.0, 2.0, 0.0}, {0.02, 2.0, 0.005}, {2.0, 200.0, 0.005}};
  const DistanceSensorModel m(s);
  EXPECT_DOUBLE_EQ(m.distance_m(2.0), 0.0);
  EXPECT_NEAR(m.distance_m(101.0), 1.01, 1e-12);
  EXPECT_DOUBLE_EQ(m.distance_m(200.0), 2.0);
}

TEST(ObstaclePoints, ThesisFormulaWithRingAndCorrection) {
  // Pose (1, 2) heading 90 deg; ds_0 reads 100 cm -> d = 1.00 + 0.08 - 0.04 = 1.04 m straight
  // ahead (+y); ds_2 (right, -90 deg) reads 50 -> 0.54 m toward +x; ds_5 (+45) reads 20 ->
  // 0.24 m toward 135 deg; the others read 200 (nothing seen) and give no point.
  const ObstaclePointExtractor ex(testing::thesis_robot(), {});
  std::vector<Vec2> pts;
  const int n = ex.append(Pose2(1.0, 2.0, kPi / 2), {100, 200, 50, 200, 199.5, 20}, pts);
  ASSERT_EQ(n, 3);
  EXPECT_NEAR(pts[0].x, 1.0, 1e-12);
  EXPECT_NEAR(pts[0].y, 3.04, 1e-12);
  EXPECT_NEAR(pts[1].x, 1.54, 1e-12);
  EXPECT_NEAR(pts[1].y, 2.0, 1e-12);
  EXPECT_NEAR(pts[2].x, 1.0 - 0.24 * std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(pts[2].y, 2.0 + 0.24 * std::sqrt(0.5), 1e-12);
}

TEST(ObstaclePoints, OptionsAndSubsets) {
  ObstaclePointConfig cfg;
  cfg.correction_m = 0.0;
  cfg.skip_nothing_seen = false;
  cfg.sensors = sensor_subset("ds0");
  const ObstaclePointExtractor ex(testing::thesis_robot(), cfg);
  std::vector<Vec2> pts;
  EXPECT_EQ(ex.append(Pose2(0, 0, 0), {200, 10, 10, 10, 10, 10}, pts), 1);
  EXPECT_NEAR(pts[0].x, 2.08, 1e-12);  // nothing-seen kept, no correction
  EXPECT_NEAR(pts[0].y, 0.0, 1e-12);
  EXPECT_EQ(sensor_subset("ds024"), (std::vector<int>{0, 2, 4}));
  EXPECT_EQ(sensor_subset("ds015"), (std::vector<int>{0, 1, 5}));
  EXPECT_EQ(sensor_subset("front5"), (std::vector<int>{0, 1, 2, 4, 5}));
  EXPECT_THROW(sensor_subset("ds9"), Error);
  cfg.sensors = {6};
  EXPECT_THROW(ObstaclePointExtractor(testing::thesis_robot(), cfg), Error);
}

TEST(ObstaclePoints, FrontFiveSkipsTheRearSensor) {
  ObstaclePointConfig cfg;
  cfg.sensors = sensor_subset("front5");
  const ObstaclePointExtractor ex(testing::thesis_robot(), cfg);
  std::vector<Vec2> pts;
  EXPECT_EQ(ex.append(Pose2(0, 0, 0), {50, 50, 50, 50, 50, 50}, pts), 5);
  for (const Vec2& p : pts) EXPECT_GT(p.x, -1e-12);  // nothing behind the robot
}

}  // namespace
}  // namespace swarmmap::mapping

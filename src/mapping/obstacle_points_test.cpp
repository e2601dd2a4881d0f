#include "mapping/obstacle_points.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "core/rng.hpp"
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

// Issue 14 item 10: the pololu-3pi-plus ring's VL53L0X (generic, 5 rays, table to 2 m with 5 %
// noise there) reads "nothing there" as 2000 mm x (1 + 0.05 N(0, 1)), rounded to 1 mm, as the
// simulator draws it. With the old fixed 0.01 m margin about half of these readings became
// obstacle points around the robot in open space; the margin from the table (3 sigma + 1 mm =
// 0.301 m) leaves only the draws below 1,699 mm (3 sigma low: about 0.13 %). The thesis lasers
// keep their 199 cm rule.
TEST(ObstaclePoints, NothingSeenOnANoisyToFMakesNoPoints) {
  RobotDescription d;
  DistanceSensorSpec tof;
  tof.name = "ds_0";
  tof.lookup_table = {{0, 0, 0}, {0.03, 30, 0.03}, {1.2, 1200, 0.03}, {2, 2000, 0.05}};
  tof.type = DistanceSensorType::Generic;
  tof.number_of_rays = 5;
  tof.aperture_rad = 0.4363;
  tof.resolution = 1;
  d.distance_sensors.push_back(tof);
  ObstaclePointConfig cfg;
  cfg.correction_m = 0.0;
  const ObstaclePointExtractor ex(d, cfg);
  EXPECT_NEAR(ex.nothing_seen_margin_m(0), 0.301, 1e-12);
  Rng rng(7);
  std::vector<Vec2> pts;
  int below = 0, halfway = 0;
  constexpr int kDraws = 20000;
  for (int i = 0; i < kDraws; ++i) {
    const double v = std::round(2000.0 * (1.0 + 0.05 * rng.normal()));
    below += v < 1699.0;
    halfway += v < 1990.0;
    ex.append(Pose2(0, 0, 0), {v}, pts);
  }
  EXPECT_EQ(static_cast<int>(pts.size()), below);
  EXPECT_LT(below, kDraws / 200);  // under 0.5 % (expected 0.13 %)
  EXPECT_GT(halfway, kDraws / 3);  // what the old 0.01 m margin let through: about 46 %
  // The thesis lasers: the key's margin (0.01 m) as before.
  const ObstaclePointExtractor thesis(testing::thesis_robot(), ObstaclePointConfig{});
  EXPECT_DOUBLE_EQ(thesis.nothing_seen_margin_m(0), 0.01);
  std::vector<Vec2> tp;
  EXPECT_EQ(thesis.append(Pose2(0, 0, 0), {199.0, 198.9}, tp), 1);
}

}  // namespace
}  // namespace swarmmap::mapping

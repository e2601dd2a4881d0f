#include "mapping/obstacle_points.hpp"

#include <gtest/gtest.h>

#include <algorithm>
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

// Issue 14 item 11: the thesis's 4 cm correction belongs to the thesis profiles. A 3pi+-class
// ring (six sensors at the prototype-2 angles, 0.045 m from the centre, a linear 2 m table in mm,
// no correction in its profile) with the default settings puts each point on the wall its ray
// hit. Readings are exact ray lengths from each sensor's mount to the walls of a 2 m square room,
// so any error is the map's: the old defaults (ring 0.08 m, correction 0.04 m) put every point
// 5 mm short; the thesis robot keeps its 4 cm.
TEST(ObstaclePoints, DefaultsPutANonThesisRobotsPointsOnTheSurface) {
  RobotDescription d;
  const double deg[6] = {0, -45, -90, 180, 90, 45};
  for (int k = 0; k < 6; ++k) {
    DistanceSensorSpec s;
    s.name = "ds_" + std::to_string(k);
    s.mount = Pose2(Vec2::from_angle(deg[k] * kPi / 180) * 0.045, deg[k] * kPi / 180);
    s.lookup_table = {{0, 0, 0}, {2, 2000, 0}};
    s.type = DistanceSensorType::Generic;
    d.distance_sensors.push_back(s);
  }
  const double L = 2.0;
  auto wall_distance = [L](Vec2 p) {
    return std::min({std::abs(p.x), std::abs(p.y), std::abs(L - p.x), std::abs(L - p.y)});
  };
  auto ray_to_wall = [L](Vec2 o, double a) {  // from o inside the room along heading a
    const double c = std::cos(a), s = std::sin(a);
    double t = 1e9;
    if (c > 1e-12) t = std::min(t, (L - o.x) / c);
    if (c < -1e-12) t = std::min(t, -o.x / c);
    if (s > 1e-12) t = std::min(t, (L - o.y) / s);
    if (s < -1e-12) t = std::min(t, -o.y / s);
    return t;
  };
  for (const bool thesis : {false, true}) {
    if (thesis) d.point_correction_m = 0.04;
    const ObstaclePointExtractor ex(d, ObstaclePointConfig{});
    EXPECT_DOUBLE_EQ(ex.correction_m(), thesis ? 0.04 : 0.0);
    EXPECT_NEAR(ex.ring_radius_m(3), 0.045, 1e-15);
    Rng rng(11);
    std::vector<double> err;
    for (int i = 0; i < 400; ++i) {
      const Pose2 pose(0.3 + 1.4 * rng.uniform(), 0.3 + 1.4 * rng.uniform(),
                       kPi * (2 * rng.uniform() - 1));
      std::vector<double> values;
      for (const auto& s : d.distance_sensors) {
        values.push_back(1000.0 *
                         ray_to_wall(pose.transform(s.mount.position), pose.yaw + s.mount.yaw));
      }
      std::vector<Vec2> pts;
      ex.append(pose, values, pts);
      for (const Vec2& q : pts) err.push_back(wall_distance(q));
    }
    ASSERT_GT(err.size(), 1000u);
    std::sort(err.begin(), err.end());
    const double median = err[err.size() / 2], p95 = err[err.size() * 95 / 100];
    if (thesis) {
      EXPECT_NEAR(median, 0.04, 0.005);  // the thesis rule: about 4 cm in front of the wall
    } else {
      EXPECT_LT(median, 1e-6);
      EXPECT_LT(p95, 1e-6);
    }
  }
}

}  // namespace
}  // namespace swarmmap::mapping

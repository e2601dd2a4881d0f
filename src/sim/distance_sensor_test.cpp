#include "sim/distance_sensor.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/angle.hpp"
#include "sim/lookup_table.hpp"

namespace swarmmap::sim {
namespace {

// A world holding one wall whose west face is the segment x = face_x, y in [y0, y1].
world::World wall_world(double face_x, double y0, double y1, double height = 0.1,
                        double reflectance = 1.0) {
  world::World w;
  world::OrientedBox b;
  b.name = "wall";
  b.center = {face_x + 0.04, (y0 + y1) / 2};
  b.yaw = kPi / 2;
  b.length = y1 - y0;
  b.thickness = 0.08;
  b.surface.height_m = height;
  b.surface.reflectance = reflectance;
  w.walls.push_back(b);
  return w;
}

DistanceSensorSpec spec(DistanceSensorType type, int rays = 1, double aperture = 0.01) {
  DistanceSensorSpec s;
  s.name = "ds";
  s.height_m = 0.085;
  s.lookup_table = {{0, 0, 0}, {2, 200, 0}};
  s.type = type;
  s.number_of_rays = rays;
  s.aperture_rad = aperture;
  return s;
}

struct Scene {
  explicit Scene(const world::World& w) : geometry(w), caster(geometry, 0.25) {}
  DistanceReading read(const DistanceSensorSpec& s, Pose2 pose, std::uint64_t seed = 1) {
    Rng rng(seed);
    return DistanceSensor(s).measure(pose, caster, -1, rng);
  }
  StaticGeometry geometry;
  RayCaster caster;
};

TEST(DistanceSensor, LaserReadsTheWallDistanceInCentimetres) {
  Scene sc(wall_world(1.0, -1, 1));
  const auto r = sc.read(spec(DistanceSensorType::Laser), {0, 0, 0});
  EXPECT_NEAR(r.value, 100.0, 1e-9);
  ASSERT_TRUE(r.distance_m && r.hit_point);
  EXPECT_NEAR(*r.distance_m, 1.0, 1e-12);
  EXPECT_NEAR(r.hit_point->x, 1.0, 1e-12);
  EXPECT_NEAR(r.hit_point->y, 0.0, 1e-12);
}

TEST(DistanceSensor, LaserAtAnAngleReadsTheSlantDistance) {
  Scene sc(wall_world(0.5, -2, 2));
  const double a = deg2rad(40);
  const auto r = sc.read(spec(DistanceSensorType::Laser), {0, 0, a});
  EXPECT_NEAR(*r.distance_m, 0.5 / std::cos(a), 1e-12);
  EXPECT_NEAR(r.value, 100 * 0.5 / std::cos(a), 1e-9);
}

TEST(DistanceSensor, MountOnTheBodyIsApplied) {
  // Sensor 0.08 m ahead of a robot at (-0.3, 0) facing +x: 1.3 - 0.08 = 1.22 m.
  Scene sc(wall_world(1.0, -1, 1));
  DistanceSensorSpec s = spec(DistanceSensorType::Laser);
  s.mount = {0.08, 0, 0};
  const auto r = sc.read(s, {-0.3, 0, 0});
  EXPECT_NEAR(*r.distance_m, 1.22, 1e-12);
  EXPECT_NEAR(r.value, 122.0, 1e-9);
}

TEST(DistanceSensor, NothingInRangeReadsTheLastTableValue) {
  Scene sc(wall_world(3.0, -1, 1));
  const auto r = sc.read(spec(DistanceSensorType::Laser), {0, 0, 0});
  EXPECT_EQ(r.value, 200.0);
  EXPECT_FALSE(r.distance_m.has_value());
  EXPECT_FALSE(r.hit_point.has_value());
}

TEST(DistanceSensor, ObjectsLowerThanTheSensorAreNotSeen) {
  Scene low(wall_world(1.0, -1, 1, 0.05));
  EXPECT_EQ(low.read(spec(DistanceSensorType::Laser), {0, 0, 0}).value, 200.0);
  Scene tall(wall_world(1.0, -1, 1, 0.085));
  EXPECT_NEAR(tall.read(spec(DistanceSensorType::Laser), {0, 0, 0}).value, 100.0, 1e-9);
}

TEST(DistanceSensor, SonarAt20DegreesIncidenceReturnsTheDistance) {
  Scene sc(wall_world(1.0, -2, 2));
  const double a = deg2rad(20);
  const auto r = sc.read(spec(DistanceSensorType::Sonar), {0, 0, a});
  ASSERT_TRUE(r.distance_m);
  EXPECT_NEAR(*r.distance_m, 1.0 / std::cos(a), 1e-12);
  EXPECT_NEAR(r.value, 100.0 / std::cos(a), 1e-9);  // 106.42 cm
}

TEST(DistanceSensor, SonarAt25DegreesIncidenceLosesTheEcho) {
  Scene sc(wall_world(1.0, -2, 2));
  const auto r = sc.read(spec(DistanceSensorType::Sonar), {0, 0, deg2rad(25)});
  EXPECT_EQ(r.value, 200.0);
  EXPECT_FALSE(r.distance_m.has_value());
  // The same pose seen by a laser has a hit.
  EXPECT_NEAR(sc.read(spec(DistanceSensorType::Laser), {0, 0, deg2rad(25)}).value,
              100.0 / std::cos(deg2rad(25)), 1e-9);
}

TEST(DistanceSensor, LostEchoIsTheExactNoEchoValueWhateverTheNoise) {
  // The HC-SR04 model's table: 0.5 % noise at 2 m, resolution 0.3 cm. A lost echo (25 deg of
  // incidence, one ray) reads exactly 200 on every seed; before, 200 * (1 + 0.005 N) rounded to
  // 0.3 gave 199.5 .. 201.9, so two lost echoes compared at random.
  Scene sc(wall_world(1.0, -2, 2));
  DistanceSensorSpec s = spec(DistanceSensorType::Sonar);
  s.lookup_table = {{0, 2, 0}, {0.02, 2, 0.005}, {2, 200, 0.005}};
  s.resolution = 0.3;
  for (std::uint64_t seed = 1; seed <= 50; ++seed) {
    const auto lost = sc.read(s, {0, 0, deg2rad(25)}, seed);
    EXPECT_EQ(lost.value, 200.0) << seed;
    EXPECT_FALSE(lost.distance_m.has_value());
  }
  // An echo still carries the noise and the rounding: 1 m at 20 deg reads near 106.42 cm.
  int differ = 0;
  for (std::uint64_t seed = 1; seed <= 50; ++seed) {
    const double v = sc.read(s, {0, 0, deg2rad(20)}, seed).value;
    EXPECT_NEAR(v, 100.0 / std::cos(deg2rad(20)), 106.42 * 0.005 * 5);
    EXPECT_NEAR(std::remainder(v, 0.3), 0.0, 1e-9);
    differ += v != 106.5;
  }
  EXPECT_GT(differ, 10);
  // A laser that sees nothing is exact too, with a noisy table.
  Scene far(wall_world(3.0, -1, 1));
  DistanceSensorSpec l = spec(DistanceSensorType::Laser);
  l.lookup_table = {{0, 0, 0.01}, {2, 200, 0.01}};
  for (std::uint64_t seed = 1; seed <= 20; ++seed)
    EXPECT_EQ(far.read(l, {0, 0, 0}, seed).value, 200.0);
}

TEST(DistanceSensor, SonarConeTakesTheNearestQualifyingRay) {
  // Axis at 25 deg of incidence, 5 rays over 15 deg: rays at 17.5, 21.25, 25, 28.75, 32.5 deg.
  // Those below 22.5 deg echo; the nearest of them is the 17.5 deg ray.
  Scene sc(wall_world(1.0, -2, 2));
  const auto r = sc.read(spec(DistanceSensorType::Sonar, 5, deg2rad(15)), {0, 0, deg2rad(25)});
  ASSERT_TRUE(r.distance_m);
  EXPECT_NEAR(*r.distance_m, 1.0 / std::cos(deg2rad(17.5)), 1e-9);
}

TEST(DistanceSensor, GenericIsTheWeightedMeanOfRayDistances) {
  // Three rays at -0.2, 0, 0.2 rad on a wall 1 m ahead: distances 1/cos(0.2), 1, 1/cos(0.2).
  Scene sc(wall_world(1.0, -2, 2));
  const auto r = sc.read(spec(DistanceSensorType::Generic, 3, 0.4), {0, 0, 0});
  const double e = std::exp(-0.25), sum = 1 + 2 * e;
  const double mean = (2 * e / std::cos(0.2) + 1.0) / sum;
  ASSERT_TRUE(r.distance_m);
  EXPECT_NEAR(*r.distance_m, mean, 1e-12);
  EXPECT_NEAR(r.value, 100 * mean, 1e-9);
}

TEST(DistanceSensor, GenericCountsAMissedRayAsTheTableMaximum) {
  // Wall face from y = -0.1 to 0.3: the ray at -0.2 rad passes below it (y = -0.203 at x = 1).
  Scene sc(wall_world(1.0, -0.1, 0.3));
  const auto r = sc.read(spec(DistanceSensorType::Generic, 3, 0.4), {0, 0, 0});
  const double e = std::exp(-0.25), sum = 1 + 2 * e;
  const double mean = (e * 2.0 + 1.0 + e / std::cos(0.2)) / sum;
  EXPECT_NEAR(*r.distance_m, mean, 1e-12);
  EXPECT_NEAR(r.value, 100 * mean, 1e-9);
}

TEST(DistanceSensor, EvaluateFromHandMadeRays) {
  DistanceSensor s(spec(DistanceSensorType::Generic, 3, 0.4));
  std::vector<RaySample> rays(3);
  rays[0] = {true, 0.5, 0.0, 1.0, {}};
  rays[1] = {true, 0.8, 0.0, 1.0, {}};
  rays[2] = {false, 0.0, 0.0, 1.0, {}};
  Rng rng(3);
  const auto r = s.evaluate(rays, rng);
  const double e = std::exp(-0.25), sum = 1 + 2 * e;
  EXPECT_NEAR(r.value, 100 * (e * 0.5 + 0.8 + e * 2.0) / sum, 1e-9);
}

TEST(DistanceSensor, LaserHasExactlyOneRay) {
  DistanceSensor s(spec(DistanceSensorType::Laser, 5, 0.5));
  EXPECT_EQ(s.pattern().angle_rad.size(), 1u);
}

TEST(DistanceSensor, InfraRedScalesTheResponseByReflectance) {
  DistanceSensorSpec ir = spec(DistanceSensorType::InfraRed);
  ir.lookup_table = {{0, 4000, 0}, {0.2, 0, 0}};  // a proximity sensor: near = high
  Scene grey(wall_world(0.05, -1, 1, 0.1, 0.5));
  EXPECT_NEAR(grey.read(ir, {0, 0, 0}).value, 1500.0, 1e-9);  // 3000 x 0.5
  Scene white(wall_world(0.05, -1, 1, 0.1, 1.0));
  EXPECT_NEAR(white.read(ir, {0, 0, 0}).value, 3000.0, 1e-9);
  // Rising table: a dark surface reads farther, toward the far value 200.
  Scene dark(wall_world(1.0, -1, 1, 0.1, 0.5));
  EXPECT_NEAR(dark.read(spec(DistanceSensorType::InfraRed), {0, 0, 0}).value, 150.0, 1e-9);
}

TEST(DistanceSensor, ResolutionRoundsTheValue) {
  Scene sc(wall_world(1.2372, -1, 1));
  DistanceSensorSpec s = spec(DistanceSensorType::Laser);
  EXPECT_NEAR(sc.read(s, {0, 0, 0}).value, 123.72, 1e-9);
  s.resolution = 1;
  EXPECT_EQ(sc.read(s, {0, 0, 0}).value, 124.0);
  s.resolution = 5;
  EXPECT_EQ(sc.read(s, {0, 0, 0}).value, 125.0);
  s.resolution = 0.1;
  EXPECT_NEAR(sc.read(s, {0, 0, 0}).value, 123.7, 1e-9);
}

TEST(DistanceSensor, MultiplicativeNoiseHasTheTableSigma) {
  Scene sc(wall_world(1.0, -1, 1));
  DistanceSensorSpec s = spec(DistanceSensorType::Laser);
  s.lookup_table = {{0, 0, 0.1}, {2, 200, 0.1}};  // 10 % relative sigma: 10 cm at 1 m
  DistanceSensor sensor(s);
  Rng rng(42);
  const int n = 20000;
  double sum = 0, sum2 = 0;
  for (int i = 0; i < n; ++i) {
    const double v = sensor.measure({0, 0, 0}, sc.caster, -1, rng).value;
    sum += v;
    sum2 += v * v;
  }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  // Standard errors: mean 10/sqrt(n) = 0.071, sd 10/sqrt(2n) = 0.05; bounds at 5 of them.
  EXPECT_NEAR(mean, 100.0, 0.36);
  EXPECT_NEAR(sd, 10.0, 0.25);
}

TEST(DistanceSensor, SeesOtherRobotsButNotItself) {
  world::World empty;
  empty.arena = world::Arena{{0, 0}, 4, 4, 0.1, 0.1};
  StaticGeometry g(empty);
  RayCaster caster(g, 0.25);
  const std::vector<Vec2> centers = {{0, 0}, {1, 0}};
  const std::vector<double> radii = {0.075, 0.1};
  caster.set_robots(centers, radii);
  DistanceSensor s(spec(DistanceSensorType::Laser));
  Rng rng(1);
  const auto r = s.measure({0, 0, 0}, caster, 0, rng);
  EXPECT_NEAR(*r.distance_m, 0.9, 1e-12);
  // Looking away from robot 1: the arena wall at x = -2.
  EXPECT_EQ(s.measure({0, 0, kPi}, caster, 0, rng).value, 200.0);
  const auto west = s.measure({-0.5, 0, kPi}, caster, 0, rng);
  EXPECT_NEAR(*west.distance_m, 1.5, 1e-12);
}

}  // namespace
}  // namespace swarmmap::sim

namespace swarmmap::sim {
namespace {

// The cosine threshold gives the acos rule's answer: exactly at the boundary double and its
// neighbour below, and on a sweep of cosines around it and over all of [0, 1].
TEST(DistanceSensor, SonarCosineThresholdAgreesWithTheAcosRule) {
  const double t = sonar_echo_min_cosine();
  EXPECT_NEAR(t, std::cos(kSonarMaxIncidenceRad), 1e-15);
  EXPECT_LT(std::acos(t), kSonarMaxIncidenceRad);
  EXPECT_GE(std::acos(std::nextafter(t, 0.0)), kSonarMaxIncidenceRad);
  double c = t;
  for (int i = 0; i < 2000; ++i) c = std::nextafter(c, 0.0);
  for (int i = 0; i < 4000; ++i, c = std::nextafter(c, 1.0))
    ASSERT_EQ(std::acos(c) < kSonarMaxIncidenceRad, c >= t) << c;
  for (int i = 0; i <= 100000; ++i) {
    const double x = i / 100000.0;
    ASSERT_EQ(std::acos(x) < kSonarMaxIncidenceRad, x >= t) << x;
  }
}

}  // namespace
}  // namespace swarmmap::sim

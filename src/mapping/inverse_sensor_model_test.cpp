#include "mapping/inverse_sensor_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "core/angle.hpp"
#include "core/error.hpp"
#include "core/rng.hpp"
#include "mapping/mapping_test_robot.hpp"

namespace swarmmap::mapping {
namespace {

int count_state(const OccupancyGrid& g, CellState s) {
  const CellStateGrid snap = g.snapshot();
  int n = 0;
  for (CellState c : snap.cells.cells()) n += c == s;
  return n;
}

CellState state_at(const OccupancyGrid& g, Vec2 p) {
  return g.state(g.cell_index(p.x), g.cell_index(p.y));
}

// Every Occupied cell of g lies on the arc of radius r about o (its centre within a cell's
// half-diagonal of r) and within max_angle of +x; returns how many there are.
int occupied_on_arc(const OccupancyGrid& g, Vec2 o, double r, double max_angle) {
  const CellStateGrid snap = g.snapshot();
  int occupied = 0;
  for (int y = 0; y < snap.geometry.height; ++y)
    for (int x = 0; x < snap.geometry.width; ++x) {
      if (snap.cells(x, y) != CellState::Occupied) continue;
      ++occupied;
      const Vec2 c = snap.geometry.center(x, y) - o;
      EXPECT_NEAR(c.norm(), r, g.cell_m() * 0.7072) << x << "," << y;
      EXPECT_LE(std::abs(c.angle()), max_angle) << x << "," << y;
    }
  return occupied;
}

// A laser from (0.0125, 0.0125) along +x reading 0.5 m: the hit is in cell 20 of row 0, cells
// 0..19 are free, nothing beyond or beside is touched.
TEST(InverseSensorModel, LaserMarksTheHitCellOccupiedAndTheCellsBeforeItFree) {
  OccupancyGrid g;
  ScanUpdate s;
  add_ray_reading(s, {0.0125, 0.0125}, 0.0, 0.5, false, 0.0);
  g.insert(s);
  for (int x = 0; x < 20; ++x) EXPECT_EQ(g.state(x, 0), CellState::Free) << x;
  EXPECT_EQ(g.state(20, 0), CellState::Occupied);
  EXPECT_EQ(g.state(21, 0), CellState::Unknown);
  EXPECT_EQ(g.state(10, 1), CellState::Unknown);
  EXPECT_EQ(count_state(g, CellState::Free), 20);
  EXPECT_EQ(count_state(g, CellState::Occupied), 1);
}

TEST(InverseSensorModel, FreeSpaceStopsShortOfTheReading) {
  OccupancyGrid g;
  ScanUpdate s;
  add_ray_reading(s, {0.0125, 0.0125}, 0.0, 0.5, false, 0.1);  // free to 0.4 m: cells 0..16
  g.insert(s);
  EXPECT_EQ(g.state(16, 0), CellState::Free);
  for (int x = 17; x < 20; ++x) EXPECT_EQ(g.state(x, 0), CellState::Unknown) << x;
  EXPECT_EQ(g.state(20, 0), CellState::Occupied);
}

// A 30 degree cone reading 1 m: every occupied cell lies on the arc (its centre within a cell's
// half-diagonal of 1 m, and inside the aperture), the arc's middle and ends are occupied, the
// cone inside is free, outside the cone and beyond the reading nothing is known.
TEST(InverseSensorModel, ConeMarksItsArcOccupiedAndItsInsideFree) {
  OccupancyGrid g;
  ScanUpdate s;
  const Vec2 o{0.0125, 0.0125};
  const double half = deg2rad(15);
  add_cone_reading(s, o, 0.0, 2 * half, 1.0, false, 0.0, g.cell_m());
  g.insert(s);
  const int occupied = occupied_on_arc(g, o, 1.0, half + 0.025);
  // Arc length 0.524 m over 0.025 m cells: at least 21 cells, and no more than the 2 x 21 a
  // digital arc one or two cells thick can hold.
  EXPECT_GE(occupied, 21);
  EXPECT_LE(occupied, 42);
  EXPECT_EQ(state_at(g, o + Vec2{1.0, 0.0}), CellState::Occupied);
  EXPECT_EQ(state_at(g, o + Vec2::from_angle(half - 0.01) * 1.0), CellState::Occupied);
  EXPECT_EQ(state_at(g, o + Vec2::from_angle(-half + 0.01) * 1.0), CellState::Occupied);
  EXPECT_EQ(state_at(g, o + Vec2{0.5, 0.0}), CellState::Free);
  EXPECT_EQ(state_at(g, o + Vec2::from_angle(half - 0.02) * 0.9), CellState::Free);
  EXPECT_EQ(state_at(g, o + Vec2::from_angle(deg2rad(25)) * 0.8), CellState::Unknown);
  EXPECT_EQ(state_at(g, o + Vec2{1.2, 0.0}), CellState::Unknown);
}

// Clearing only the middle half of the aperture: the arc is whole, the cone's outer parts unknown.
TEST(InverseSensorModel, ConeClearsOnlyItsFreeFraction) {
  OccupancyGrid g;
  ScanUpdate s;
  const Vec2 o{0.0125, 0.0125};
  const double half = deg2rad(15);
  add_cone_reading(s, o, 0.0, 2 * half, 1.0, false, 0.0, g.cell_m(), 0.5);
  g.insert(s);
  EXPECT_EQ(state_at(g, o + Vec2::from_angle(half - 0.01) * 1.0), CellState::Occupied);
  EXPECT_EQ(state_at(g, o + Vec2::from_angle(0.5 * half - 0.02) * 0.9), CellState::Free);
  EXPECT_EQ(state_at(g, o + Vec2::from_angle(half - 0.02) * 0.9), CellState::Unknown);
  EXPECT_EQ(state_at(g, o + Vec2{0.9, 0.0}), CellState::Free);
}

// A sonar's lost echo reads as nothing seen: by default it clears nothing (and marks nothing).
TEST(InverseSensorModel, SonarNothingSeenClearsOnlyWhenAsked) {
  RobotDescription d;
  DistanceSensorSpec s;
  s.type = DistanceSensorType::Sonar;
  s.lookup_table = {{0, 2, 0}, {0.02, 2, 0.005}, {2, 200, 0.005}};
  s.number_of_rays = 5;
  s.aperture_rad = 0.2618;
  d.distance_sensors.push_back(s);
  OccupancyGrid g;
  SensorFrame f;
  f.distance_values = {200.0};
  RobotInverseModel(d).insert_frame(g, Pose2(), f);
  EXPECT_EQ(g.version(), 0u);
  InverseModelConfig c;
  c.sonar_clears_nothing_seen = true;
  RobotInverseModel(d, c).insert_frame(g, Pose2(), f);
  EXPECT_EQ(g.version(), 1u);
  EXPECT_EQ(count_state(g, CellState::Occupied), 0);
  EXPECT_EQ(g.state(g.cell_index(1.9), 0), CellState::Free);  // 2 m less the 0.03 m margin
}

TEST(InverseSensorModel, NothingSeenMarksNoOccupiedCell) {
  OccupancyGrid g;
  ScanUpdate s;
  add_ray_reading(s, {0.0125, 0.0125}, 0.3, 1.7, true, 0.0);
  add_cone_reading(s, {0.0125, 0.0125}, 2.0, 0.4363, 1.7, true, 0.0, g.cell_m());
  g.insert(s);
  EXPECT_EQ(count_state(g, CellState::Occupied), 0);
  EXPECT_GT(count_state(g, CellState::Free), 68 + 2 * 68);
  EXPECT_EQ(state_at(g, Vec2{0.0125, 0.0125} + Vec2::from_angle(0.3) * 1.65), CellState::Free);
  EXPECT_EQ(state_at(g, Vec2{0.0125, 0.0125} + Vec2::from_angle(0.3) * 1.75), CellState::Unknown);
}

DistanceSensorSpec vl53l0x() {
  DistanceSensorSpec s;
  s.lookup_table = {{0, 0, 0}, {0.03, 30, 0.03}, {1.2, 1200, 0.03}, {2, 2000, 0.05}};
  s.type = DistanceSensorType::Generic;
  s.number_of_rays = 5;
  s.aperture_rad = 0.4363;
  s.resolution = 1;
  return s;
}

// A robot with one VL53L0X, ds_0, mounted at `mount` (facing +x at the centre by default).
RobotDescription one_vl53l0x(Pose2 mount = Pose2(0.0, 0.0, 0.0)) {
  RobotDescription d;
  DistanceSensorSpec spec = vl53l0x();
  spec.name = "ds_0";
  spec.mount = mount;
  d.distance_sensors.push_back(spec);
  return d;
}

// Issue 14 item 10: 3 sigma at the table's maximum, plus one value quantum in distance.
TEST(InverseSensorModel, NothingSeenMarginComesFromTheTableNoise) {
  DistanceSensorSpec tof = vl53l0x();
  EXPECT_NEAR(distance_sigma_m(tof, 2.0), 0.05 * 2.0, 1e-12);
  EXPECT_NEAR(distance_sigma_m(tof, 0.6), 0.03 * 0.6, 1e-12);
  EXPECT_NEAR(nothing_seen_margin_m(tof, 3.0), 0.30 + 0.001, 1e-12);
  DistanceSensorSpec sonar;
  sonar.lookup_table = {{0, 2, 0}, {0.02, 2, 0.005}, {2, 200, 0.005}};
  EXPECT_NEAR(nothing_seen_margin_m(sonar, 3.0), 3 * 0.005 * 2.0, 1e-12);
  DistanceSensorSpec laser;
  laser.lookup_table = {{0, 0, 0}, {2, 200, 0}};
  EXPECT_EQ(nothing_seen_margin_m(laser, 3.0), 0.0);
  laser.resolution = 1;
  EXPECT_NEAR(nothing_seen_margin_m(laser, 3.0), 0.01, 1e-12);
}

// The pololu ring's VL53L0X reading 1,800 mm is within 3 sigma of its 2 m end: nothing seen. It
// clears the cone out to 2 - 0.301 m from the sensor and marks nothing occupied; a reading of
// 500 mm marks an arc 0.5 m from the sensor.
TEST(InverseSensorModel, RobotModelTreatsANoisyFarToFReadingAsNothingSeen) {
  const RobotDescription d = one_vl53l0x(Pose2(0.045, 0.0, 0.0));
  RobotInverseModel model(d);
  EXPECT_NEAR(model.nothing_seen_margin_m(0), 0.301, 1e-12);
  OccupancyGrid g;
  SensorFrame f;
  f.distance_values = {1800.0};
  model.insert_frame(g, Pose2(0.0125, 0.0125, 0.0), f);
  EXPECT_EQ(count_state(g, CellState::Occupied), 0);
  EXPECT_EQ(state_at(g, {0.0125 + 0.045 + 1.65, 0.0125}), CellState::Free);
  EXPECT_EQ(state_at(g, {0.0125 + 0.045 + 1.75, 0.0125}), CellState::Unknown);
  // On a fresh grid (on this one the hit would meet the miss of the first reading: p = 0.61,
  // contested, Unknown).
  OccupancyGrid fresh;
  f.distance_values = {500.0};
  model.insert_frame(fresh, Pose2(0.0125, 0.0125, 0.0), f);
  EXPECT_EQ(state_at(fresh, {0.0125 + 0.045 + 0.5, 0.0125}), CellState::Occupied);
  // The arc: the middle quarter of 25 deg (mean_cone_hit_fraction) at 0.5 m, 0.055 m: 2 to 6
  // cells.
  EXPECT_GE(count_state(fresh, CellState::Occupied), 2);
  EXPECT_LE(count_state(fresh, CellState::Occupied), 6);
}

// A mean-reading cone clears no wider than its occupied arc: the VL53L0X (25 deg) reading
// 1,000 mm clears the central quarter (+-3.1 deg), not the middle half (+-6.25 deg). 0.8 m out,
// 4.7 deg off the axis (the cell at y = 0.078 m) lies between the two: Unknown now, Free when
// the hit arc is widened to the half (the free rays follow it).
TEST(InverseSensorModel, AMeanReadingConeClearsOnlyWhereItsArcIs) {
  RobotDescription d;
  DistanceSensorSpec s = vl53l0x();
  s.name = "ds_0";
  s.mount = Pose2(0.045, 0.0, 0.0);
  d.distance_sensors.push_back(s);
  SensorFrame f;
  f.distance_values = {1000.0};
  const Pose2 pose(0.0125, 0.0125, 0.0);
  const Vec2 axis{0.0575 + 0.8, 0.0125};
  const Vec2 off{0.0575 + 0.8 * std::cos(deg2rad(4.7)), 0.0125 + 0.8 * std::sin(deg2rad(4.7))};
  RobotInverseModel quarter(d);
  OccupancyGrid g;
  quarter.insert_frame(g, pose, f);
  EXPECT_EQ(state_at(g, axis), CellState::Free);
  EXPECT_EQ(state_at(g, off), CellState::Unknown);
  InverseModelConfig c;
  c.mean_cone_hit_fraction = 0.5;
  RobotInverseModel half(d, c);
  OccupancyGrid h;
  half.insert_frame(h, pose, f);
  EXPECT_EQ(state_at(h, axis), CellState::Free);
  EXPECT_EQ(state_at(h, off), CellState::Free);
}

// hit_fraction 0.5 of a 30 deg cone at 1 m: the occupied arc is the middle 15 deg (0.262 m, 11
// to 22 cells of 0.025 m), the cone's edges at the reading stay unknown.
TEST(InverseSensorModel, ConeMarksOnlyItsHitFractionOccupied) {
  OccupancyGrid g;
  ScanUpdate s;
  const Vec2 o{0.0125, 0.0125};
  const double half = deg2rad(15);
  add_cone_reading(s, o, 0.0, 2 * half, 1.0, false, 0.0, g.cell_m(), 0.5, 0.5);
  g.insert(s);
  const int occupied = occupied_on_arc(g, o, 1.0, 0.5 * half + 0.025);
  EXPECT_GE(occupied, 11);
  EXPECT_LE(occupied, 22);
  EXPECT_EQ(state_at(g, o + Vec2{1.0, 0.0}), CellState::Occupied);
  EXPECT_EQ(state_at(g, o + Vec2::from_angle(0.5 * half - 0.01) * 1.0), CellState::Occupied);
  EXPECT_EQ(state_at(g, o + Vec2::from_angle(half - 0.01) * 1.0), CellState::Unknown);
  EXPECT_EQ(state_at(g, o + Vec2::from_angle(-half + 0.01) * 1.0), CellState::Unknown);
  // hit_fraction 0: the axis alone is hit.
  OccupancyGrid axis;
  ScanUpdate a;
  add_cone_reading(a, o, 0.0, 2 * half, 1.0, false, 0.0, axis.cell_m(), 0.5, 0.0);
  axis.insert(a);
  EXPECT_EQ(count_state(axis, CellState::Occupied), 1);
  EXPECT_EQ(state_at(axis, o + Vec2{1.0, 0.0}), CellState::Occupied);
}

// The robot model narrows the occupied arc of every cone to the central ray's share: a
// mean-reading cone (the VL53L0X) by mean_cone_hit_fraction, a sonar by sonar_hit_fraction (its
// echo touches the arc at one ray; the whole arc laid streaks into free space past wall ends and
// box corners, which closed the sonar's way back to the start). Both 25 deg at 0.8 m: the whole
// arc is 0.35 m (14+ cells), a quarter of it 0.087 m.
TEST(InverseSensorModel, ConesNarrowTheirOccupiedArcToTheCentralRaysShare) {
  auto occupied_after = [](DistanceSensorSpec spec, double value, InverseModelConfig c) {
    RobotDescription d;
    spec.name = "ds_0";
    d.distance_sensors.push_back(spec);
    OccupancyGrid g;
    SensorFrame f;
    f.distance_values = {value};
    RobotInverseModel(d, c).insert_frame(g, Pose2(0.0125, 0.0125, 0.0), f);
    return count_state(g, CellState::Occupied);
  };
  DistanceSensorSpec sonar;
  sonar.type = DistanceSensorType::Sonar;
  sonar.lookup_table = {{0, 0, 0}, {2, 2000, 0}};
  sonar.number_of_rays = 5;
  sonar.aperture_rad = vl53l0x().aperture_rad;
  InverseModelConfig narrow;  // the arc's width alone: the ToF hit at the reading, as the sonar's
  narrow.mean_cone_hit_shift_sigmas = 0.0;
  const int tof = occupied_after(vl53l0x(), 800.0, narrow);
  const int son = occupied_after(sonar, 800.0, narrow);
  InverseModelConfig whole = narrow;
  whole.mean_cone_hit_fraction = 1.0;
  whole.sonar_hit_fraction = 1.0;
  const int tof_whole = occupied_after(vl53l0x(), 800.0, whole);
  const int son_whole = occupied_after(sonar, 800.0, whole);
  EXPECT_GE(son_whole, 14);
  EXPECT_EQ(tof_whole, son_whole);  // same aperture and range: the same arc when not narrowed
  EXPECT_EQ(son, tof);              // and the same quarter when narrowed
  EXPECT_GE(tof, 3);
  EXPECT_LE(tof, son_whole / 4 + 4);
  InverseModelConfig bad;
  bad.mean_cone_hit_fraction = -0.1;
  EXPECT_THROW(RobotInverseModel(testing::thesis_robot(), bad), Error);
  InverseModelConfig bad_sonar;
  bad_sonar.sonar_hit_fraction = 1.5;
  EXPECT_THROW(RobotInverseModel(testing::thesis_robot(), bad_sonar), Error);
}

// Walls known Occupied in `g`: the cells on the lines y = +-half_m for x in [0, 2] m.
void add_corridor_walls(OccupancyGrid& g, double half_m) {
  ScanUpdate s;
  for (double x = 0.0; x <= 2.0; x += 0.0125) {
    s.hits.push_back({x, half_m});
    s.hits.push_back({x, -half_m});
  }
  g.insert(s);
}

// A VL53L0X looking down a 0.34 m corridor (issue 10: the section-1 corridor of thesis map 1).
// Its fan's edge rays (+-12.5 deg) meet the side walls 0.17 / tan(12.5 deg) = 0.77 m out, the
// axis sees the far end, and the weighted mean reads 1.36 m: a surface in mid-corridor that is
// not there. With the walls known the reading is a mix (an off-axis ray meets a wall short of
// 1.36 m less the free stop, 2 sigma = 0.092 m, and a cell): no hit, the axis still free to
// 1.27 m. On a grid without the walls, or with the check off, the same reading puts its hit
// 1.36 m + 1 sigma out. A wall straight ahead at 1.0 m (reading 0.955 m from the sensor, 0.045 m in
// front of the centre) is consistent: its off-axis rays reach 0.955 / cos(12.5 deg) = 0.978 m,
// beyond 0.955 - 0.057 - 0.025 = 0.873 m, so it keeps its hit.
TEST(InverseSensorModel, AMixedMeanReadingPutsNoHit) {
  RobotDescription d;
  DistanceSensorSpec spec = vl53l0x();
  spec.name = "ds_0";
  spec.mount = Pose2(0.045, 0.0, 0.0);
  d.distance_sensors.push_back(spec);
  const Pose2 pose(0.0, 0.0, 0.0);
  SensorFrame f;
  f.distance_values = {1360.0};
  const double sigma = distance_sigma_m(spec, 1.36);
  ASSERT_NEAR(sigma, (0.03 + 0.02 * 0.16 / 0.8) * 1.36, 1e-9);  // 0.046 m
  const Vec2 hit{0.045 + 1.36 + sigma + 0.001, 0.0};  // the hit 1 sigma beyond the reading
  const Vec2 free_axis{0.045 + 1.2, 0.0};

  OccupancyGrid corridor;
  add_corridor_walls(corridor, 0.17);
  const int walls = count_state(corridor, CellState::Occupied);
  RobotInverseModel(d).insert_frame(corridor, pose, f);
  EXPECT_EQ(state_at(corridor, hit), CellState::Unknown);
  EXPECT_EQ(state_at(corridor, free_axis), CellState::Free);
  EXPECT_EQ(count_state(corridor, CellState::Occupied), walls);  // no new hit anywhere

  OccupancyGrid open;
  RobotInverseModel(d).insert_frame(open, pose, f);
  EXPECT_EQ(state_at(open, hit), CellState::Occupied);
  EXPECT_EQ(state_at(open, free_axis), CellState::Free);

  InverseModelConfig off;
  off.mean_cone_consistency = false;
  OccupancyGrid unchecked;
  add_corridor_walls(unchecked, 0.17);
  RobotInverseModel(d, off).insert_frame(unchecked, pose, f);
  EXPECT_EQ(state_at(unchecked, hit), CellState::Occupied);

  // A wall ahead across the corridor's end, known, read straight on: consistent.
  OccupancyGrid ahead;
  ScanUpdate w;
  for (double y = -0.5; y <= 0.5; y += 0.0125) w.hits.push_back({1.0 + 1e-6, y});
  ahead.insert(w);
  f.distance_values = {955.0};
  const int before = count_state(ahead, CellState::Occupied);
  OccupancyGrid ahead_fresh;
  RobotInverseModel(d).insert_frame(ahead, pose, f);
  RobotInverseModel(d).insert_frame(ahead_fresh, pose, f);
  // The arc is put as on an empty grid: every cell it makes Occupied there is Occupied here.
  const int arc = count_state(ahead_fresh, CellState::Occupied);
  EXPECT_GE(arc, 2);
  const CellStateGrid snap = ahead_fresh.snapshot();
  for (int y = 0; y < snap.geometry.height; ++y)
    for (int x = 0; x < snap.geometry.width; ++x) {
      if (snap.cells(x, y) != CellState::Occupied) continue;
      EXPECT_EQ(ahead.state(ahead_fresh.window().x0 + x, ahead_fresh.window().y0 + y),
                CellState::Occupied);
    }
  EXPECT_GT(count_state(ahead, CellState::Occupied), before);
}

// The VL53L0X's hit goes 1 sigma (mean_cone_hit_shift_sigmas) beyond its reading: 1,000 mm from
// the centre (sigma 3 % = 0.03 m) puts the axis hit in cell [1.025, 1.05), not the reading's
// [1.0, 1.025), which stays Unknown; with the shift 0 it is the other way round. The free space
// ends 2 sigma short of the reading either way (0.94 m: cell [0.925, 0.95) Free).
TEST(InverseSensorModel, AMeanReadingConesHitLiesOneSigmaBeyondTheReading) {
  RobotDescription d;
  DistanceSensorSpec spec = vl53l0x();
  spec.name = "ds_0";
  d.distance_sensors.push_back(spec);  // at the robot centre, facing +x
  ASSERT_NEAR(distance_sigma_m(spec, 1.0), 0.03, 1e-12);
  SensorFrame f;
  f.distance_values = {1000.0};
  OccupancyGrid shifted, at_reading;
  RobotInverseModel(d).insert_frame(shifted, Pose2(0.0, 0.0125, 0.0), f);
  InverseModelConfig zero;
  zero.mean_cone_hit_shift_sigmas = 0.0;
  RobotInverseModel(d, zero).insert_frame(at_reading, Pose2(0.0, 0.0125, 0.0), f);
  EXPECT_EQ(state_at(shifted, {1.0375, 0.0125}), CellState::Occupied);
  EXPECT_EQ(state_at(shifted, {1.0125, 0.0125}), CellState::Unknown);
  EXPECT_EQ(state_at(at_reading, {1.0125, 0.0125}), CellState::Occupied);
  EXPECT_EQ(state_at(at_reading, {1.0375, 0.0125}), CellState::Unknown);
  EXPECT_EQ(state_at(shifted, {0.9375, 0.0125}), CellState::Free);
  EXPECT_EQ(state_at(shifted, {0.9625, 0.0125}), CellState::Unknown);
  InverseModelConfig bad;
  bad.mean_cone_hit_shift_sigmas = -1.0;
  EXPECT_THROW(RobotInverseModel(d, bad), Error);
}

// The thesis robot: ds_0 reads 200 (nothing seen: free out to 0.08 + 2 m), ds_2 (east... -90 deg:
// south) reads 50 cm: a hit 0.58 m south of the centre.
TEST(InverseSensorModel, RobotModelOnTheThesisLasers) {
  RobotInverseModel model(testing::thesis_robot());
  OccupancyGrid g;
  SensorFrame f;
  f.distance_values = {200, 200, 50, 200, 200, 200};
  model.insert_frame(g, Pose2(0.0125, 0.0125, 0.0), f);
  EXPECT_EQ(count_state(g, CellState::Occupied), 1);
  EXPECT_EQ(state_at(g, {0.0125, 0.0125 - 0.58}), CellState::Occupied);
  EXPECT_EQ(state_at(g, {0.0125, 0.0125 - 0.3}), CellState::Free);
  EXPECT_EQ(state_at(g, {0.0125 + 2.05, 0.0125}), CellState::Free);
  EXPECT_EQ(state_at(g, {0.0125 + 2.1, 0.0125}), CellState::Unknown);
}

TEST(InverseSensorModel, BadModelConfigurationIsAnError) {
  InverseModelConfig c;
  c.nothing_seen_sigmas = -1;
  EXPECT_THROW(RobotInverseModel(testing::thesis_robot(), c), Error);
  c = {};
  c.cone_free_fraction = 1.5;
  EXPECT_THROW(RobotInverseModel(testing::thesis_robot(), c), Error);
  c = {};
  c.free_stop_sigmas = std::nan("");
  EXPECT_THROW(RobotInverseModel(testing::thesis_robot(), c), Error);
  RobotDescription flat;
  DistanceSensorSpec s;
  s.lookup_table = {{0, 5, 0}, {1, 5, 0}};  // constant: cannot be inverted
  flat.distance_sensors.push_back(s);
  EXPECT_THROW(RobotInverseModel{flat}, Error);
}

TEST(InverseSensorModel, AHeldReadingIsUsedOncePerSamplingPeriod) {
  RobotDescription d;
  DistanceSensorSpec s = vl53l0x();
  s.sampling_period_s = 0.033;
  d.distance_sensors.push_back(s);
  RobotInverseModel model(d);
  OccupancyGrid g;
  SensorFrame f;
  f.distance_values = {500.0};
  for (double t : {0.0, 0.01, 0.02, 0.03}) {
    f.time_s = t;
    model.insert_frame(g, Pose2(), f);
  }
  EXPECT_EQ(g.version(), 1u);
  f.time_s = 0.04;
  model.insert_frame(g, Pose2(), f);
  EXPECT_EQ(g.version(), 2u);
}

LidarScan full_turn(int n, float range) {
  LidarScan s;
  s.angle_min_rad = -kPi;
  s.angle_increment_rad = kTwoPi / n;
  s.max_range_m = 12.0;
  s.ranges_m.assign(n, range);
  return s;
}

// Runs of beams with no return: bounded by far returns (8 m, beyond half the 12 m range) a run is
// open space, cleared to 12 m - 3 sigma (0.36 m); bounded by a return just over the 0.15 m
// minimum, or by a 3 m wall, it is taken for an obstacle too close to measure: left alone.
TEST(InverseSensorModel, LidarNoReturnRunsAreClearedOnlyBetweenFarReturns) {
  LidarSpec spec;  // RPLidar A1 defaults: 0.15-12 m, 0.005 m + 1 %
  const double clear = 12.0 - 3 * std::hypot(0.005, 0.12);
  LidarScan s = full_turn(360, 8.0f);
  const float inf = std::numeric_limits<float>::infinity();
  for (int k = 175; k < 185; ++k) s.ranges_m[k] = inf;  // around 0 rad (east): far returns beside
  for (int k = 85; k < 95; ++k) s.ranges_m[k] = inf;    // around -pi/2 (south)
  s.ranges_m[84] = 0.16f;                               // an obstacle under the minimum range
  for (int k = 265; k < 275; ++k) s.ranges_m[k] = inf;  // around +pi/2 (north)
  s.ranges_m[275] = 3.0f;                               // next to a wall 3 m away
  OccupancyGrid g;
  ScanUpdate u;
  add_lidar_scan(u, Pose2(0.0125, 0.0125, 0.0), s, spec);
  g.insert(u);
  const Vec2 o{0.0125, 0.0125};
  EXPECT_EQ(state_at(g, o + Vec2{clear - 0.05, 0.0}), CellState::Free);
  EXPECT_EQ(state_at(g, o + Vec2{clear + 0.05, 0.0}), CellState::Unknown);
  EXPECT_EQ(state_at(g, o + Vec2{0.0, -1.0}), CellState::Unknown);
  EXPECT_EQ(state_at(g, o + Vec2{0.0, 1.0}), CellState::Unknown);
  const double beam300 = -kPi + 300 * kTwoPi / 360;  // a beam with a return at 8 m
  EXPECT_EQ(state_at(g, o + Vec2::from_angle(beam300) * 8.0), CellState::Occupied);
  EXPECT_EQ(state_at(g, o + Vec2::from_angle(beam300) * 4.0), CellState::Free);
}

// A robot with a lidar maps with the lidar only, unless asked to use its distance sensors too.
TEST(InverseSensorModel, ALidarRobotMapsWithItsLidarUnlessAskedOtherwise) {
  RobotDescription d;
  DistanceSensorSpec tof = vl53l0x();
  d.distance_sensors.push_back(tof);
  d.lidars.push_back(LidarSpec{});
  SensorFrame f;
  f.distance_values = {500.0};
  f.lidar_scans.push_back(full_turn(360, 8.0f));
  f.lidar_fresh.push_back(false);
  OccupancyGrid g;
  RobotInverseModel(d).insert_frame(g, Pose2(), f);
  EXPECT_EQ(g.version(), 0u);  // no fresh scan, ToF ignored
  InverseModelConfig c;
  c.distance_sensors_with_lidar = true;
  RobotInverseModel(d, c).insert_frame(g, Pose2(), f);
  EXPECT_EQ(g.state(g.cell_index(0.5), 0), CellState::Occupied);
  f.lidar_fresh = {true};
  OccupancyGrid h;
  RobotInverseModel(d).insert_frame(h, Pose2(), f);
  EXPECT_EQ(h.state(h.cell_index(0.5), 0), CellState::Free);  // the lidar's ray, not the ToF
}

// No beam returned at all: the whole turn is open space.
TEST(InverseSensorModel, LidarWithNoReturnAtAllClearsTheTurn) {
  LidarSpec spec;
  LidarScan s = full_turn(360, std::numeric_limits<float>::infinity());
  OccupancyGrid g;
  ScanUpdate u;
  add_lidar_scan(u, Pose2(0.0125, 0.0125, 0.0), s, spec);
  g.insert(u);
  EXPECT_EQ(count_state(g, CellState::Occupied), 0);
  EXPECT_EQ(state_at(g, {0.0125, 0.0125 + 11.0}), CellState::Free);
}

// A robot turning at 2 rad/s during a 4-beam scan (5 Hz: a beam every 0.05 s): each beam is cast
// from the pose at its own time. Beam k (angle k 90 deg in the sensor frame) was taken at
// t = 0.2 - (3 - k) 0.05 s, when the yaw was 2 t; its hit at 1 m lies at that heading.
TEST(InverseSensorModel, ALidarScanIsCastFromThePoseAtEachBeamsTime) {
  RobotDescription d;
  LidarSpec spec;
  spec.rate_hz = 5.0;
  spec.points_per_scan = 4;
  spec.min_range_m = 0.0;
  d.lidars.push_back(spec);
  LidarScan scan;
  scan.angle_min_rad = 0.0;
  scan.angle_increment_rad = kPi / 2;
  scan.max_range_m = spec.max_range_m;
  scan.ranges_m.assign(4, 1.0f);
  scan.stamp_s = 0.2;
  const double w = 2.0;
  for (bool deskew : {true, false}) {
    InverseModelConfig c;
    c.lidar_deskew = deskew;
    RobotInverseModel model(d, c);
    ScanUpdate u;
    for (int step = 0; step <= 20; ++step) {
      SensorFrame f;
      f.time_s = step * 0.01;
      const bool last = step == 20;
      f.lidar_scans.push_back(scan);
      f.lidar_fresh.push_back(last);
      model.add_frame(u, Pose2(0.0, 0.0, w * f.time_s), f, 0.025);
    }
    ASSERT_EQ(u.hits.size(), 4u);
    for (int k = 0; k < 4; ++k) {
      const double t = deskew ? 0.2 - (3 - k) * 0.05 : 0.2;
      const double a = w * t + k * kPi / 2;
      EXPECT_NEAR(u.hits[k].x, std::cos(a), 1e-5) << "beam " << k << " deskew " << deskew;
      EXPECT_NEAR(u.hits[k].y, std::sin(a), 1e-5) << "beam " << k << " deskew " << deskew;
    }
  }
}

// mean_cone_free_share: a VL53L0X reading 1,000 mm (sigma 3 % = 0.03 m, free stop 0.06 m) from a
// sensor at x = 0.045 m clears the axis to 0.94 m from the sensor (x = 0.985 m) with the share 1,
// to 0.8 - 0.06 = 0.74 m (x = 0.785 m) with 0.8; the hit 1 sigma beyond the reading stays.
TEST(InverseSensorModel, AMeanConesFreeSpaceEndsAtItsShareOfTheReading) {
  const RobotDescription d = one_vl53l0x(Pose2(0.045, 0.0, 0.0));
  SensorFrame f;
  f.distance_values = {1000.0};
  InverseModelConfig share;
  share.mean_cone_free_share = 0.8;
  OccupancyGrid whole, part;
  RobotInverseModel(d).insert_frame(whole, Pose2(0.0, 0.0, 0.0), f);
  RobotInverseModel(d, share).insert_frame(part, Pose2(0.0, 0.0, 0.0), f);
  EXPECT_EQ(state_at(whole, {0.9, 0.0}), CellState::Free);
  EXPECT_EQ(state_at(whole, {0.98, 0.0}), CellState::Free);
  EXPECT_EQ(state_at(part, {0.78, 0.0}), CellState::Free);
  EXPECT_EQ(state_at(part, {0.81, 0.0}), CellState::Unknown);
  EXPECT_EQ(state_at(part, {0.9, 0.0}), CellState::Unknown);
  const Vec2 hit{0.045 + 1.0 + 0.03 + 0.001, 0.0};
  EXPECT_EQ(state_at(whole, hit), CellState::Occupied);
  EXPECT_EQ(state_at(part, hit), CellState::Occupied);
  share.mean_cone_free_share = 0.0;
  EXPECT_THROW(RobotInverseModel(d, share), Error);
}

namespace {
// A post 0.1 m wide (y in [-0.05, 0.05)) and 3 cells deep (x in [0.6, 0.675)), its cells hit
// `times` times (+85 each).
void add_post(OccupancyGrid& g, int times) {
  for (int k = 0; k < times; ++k) {
    ScanUpdate s;
    for (double x = 0.6125; x < 0.675; x += 0.025)
      for (double y = -0.0375; y < 0.05; y += 0.025) s.hits.push_back({x, y});
    g.insert(s);
  }
}
}  // namespace

// mean_cone_block_log_odds: a VL53L0X whose axis meets a wall end (the post) while its outer
// rays pass beside it reads their weighted mean, 0.9 m here, beyond the post at 0.555 m from the
// sensor. Its free rays (to 0.9 - 2 sigma = 0.846 m) cross the post: five such readings take a
// post confirmed by two hits (+170) to 170 - 5 x 41 = -35 and lay a hit 1 sigma beyond the
// reading behind it. With the rule (170, within 1 m) the free rays stop at the post's face, the
// post keeps +170, nothing behind it is touched and no hit is put. The off-axis rays at +-6.25
// and +-12.5 deg pass beside the post (y = +-0.06 and +-0.12 m at its face), so the mixed-reading
// check does not see it. A post hit once (+85, a single false hit) does not block, nor one
// beyond mean_cone_block_range_m (0.3 m).
TEST(InverseSensorModel, AConfirmedSurfaceCloseByStopsAMeanConesFreeRaysAndItsHit) {
  const RobotDescription d = one_vl53l0x(Pose2(0.045, 0.0, 0.0));
  SensorFrame f;
  f.distance_values = {900.0};
  const Vec2 post{0.6125, 0.0125}, behind{0.7625, 0.0125};
  const Vec2 hit{0.045 + 0.9 + 0.027 + 0.001, 0.0};  // 1 sigma (3 %) beyond the reading
  auto run = [&](int block, double range_m, int post_hits) {
    InverseModelConfig cfg;
    cfg.mean_cone_block_log_odds = block;
    cfg.mean_cone_block_range_m = range_m;
    OccupancyGrid g;
    add_post(g, post_hits);
    RobotInverseModel m(d, cfg);
    for (int k = 0; k < 5; ++k) {
      f.time_s = k;
      m.insert_frame(g, Pose2(0.0, 0.0, 0.0), f);
    }
    return g;
  };
  const OccupancyGrid blocked = run(170, 1.0, 2);
  EXPECT_EQ(blocked.log_odds(blocked.cell_index(post.x), blocked.cell_index(post.y)), 170);
  EXPECT_EQ(state_at(blocked, behind), CellState::Unknown);
  EXPECT_EQ(state_at(blocked, hit), CellState::Unknown);
  EXPECT_EQ(state_at(blocked, {0.5, 0.0125}), CellState::Free);  // in front of it: free

  const OccupancyGrid cleared = run(0, 1.0, 2);  // off
  EXPECT_EQ(cleared.log_odds(cleared.cell_index(post.x), cleared.cell_index(post.y)), 170 - 5 * 41);
  EXPECT_EQ(state_at(cleared, behind), CellState::Free);
  EXPECT_EQ(state_at(cleared, hit), CellState::Occupied);

  const OccupancyGrid once = run(170, 1.0, 1);  // a single hit does not block
  EXPECT_EQ(state_at(once, post), CellState::Free);
  EXPECT_EQ(state_at(once, behind), CellState::Free);

  const OccupancyGrid far = run(170, 0.3, 2);  // the post lies 0.555 m out, beyond the range
  EXPECT_EQ(state_at(far, behind), CellState::Free);
}

// The VL53L0X's 5 rays (docs/sensors.md): offsets 0, +-6.25, +-12.5 deg, weights
// exp(-(t / 25 deg)^2) normalised: 0.22541 on the axis, 0.21175 and 0.17554 beside it.
constexpr double kAxisWeight = 1.0 / (1.0 + 2 * 0.939413 + 2 * 0.778801);
constexpr double kNearWeight = 0.939413 * kAxisWeight, kEdgeWeight = 0.778801 * kAxisWeight;

// Clears the fan within +-max_deg of +x from `o` out to r_m (free segments every 0.1 deg), except
// that a segment stops at y_stop when it reaches it (the floor in front of a wall along y_stop).
void clear_fan(OccupancyGrid& g, Vec2 o, double max_deg, double r_m, double y_stop = 1e9) {
  ScanUpdate s;
  for (double a = -max_deg; a <= max_deg + 1e-9; a += 0.1) {
    const Vec2 dir = Vec2::from_angle(deg2rad(a));
    double len = r_m;
    if (dir.y > 1e-9) len = std::min(len, (y_stop - o.y) / dir.y - 1e-6);
    s.free.push_back({o, o + dir * len});
  }
  g.insert(s);
}

// mean_cone_forward_bound, a wall end on the axis: a VL53L0X at (0, 0.0125) facing +x, a post in
// cell (12, 0) (x 0.3-0.325 m) made Occupied by two hits, the floor around known Free out to
// 2 m. The axis meets the post at 0.3 m, the four other rays pass beside it (0.033 and 0.066 m
// off the axis there) and read nothing, 2 m: the mean is 0.2254 x 0.3 + 0.7746 x 2 = 1.617 m,
// under the "nothing seen" 1.699 m, so a reading with a hit. Without the bound its free rays
// reach 1.617 - 2 sigma (0.131 m) = 1.486 m: three readings take the post to 129 - 3 x 41 = 6
// (Unknown). With it: the other rays are known Free to 2 m, so the axis's surface lies at most
// (1.617 - 0.7746 x 2) / 0.2254 = 0.30 m out; free space would stop 2 sigma / 0.2254 = 0.58 m
// short of that: nothing is cleared and the post keeps +129. (The hit 1 sigma beyond the
// reading is put either way: the bound limits free space only.)
TEST(InverseSensorModel, AMeanReadingDoesNotClearAWallEndOnItsAxis) {
  const RobotDescription d = one_vl53l0x();
  const Vec2 o{0.0, 0.0125}, post{0.3125, 0.0125}, beyond{1.617 + 0.065 + 0.001, 0.0125};
  const double mean = kAxisWeight * 0.3 + (1.0 - kAxisWeight) * 2.0;
  ASSERT_NEAR(mean, 1.6168, 1e-3);
  auto run = [&](bool bound) {
    OccupancyGrid g;
    clear_fan(g, o, 20.0, 2.0);
    for (int k = 0; k < 2; ++k) {
      ScanUpdate h;
      h.hits.push_back(post);
      g.insert(h);
    }
    EXPECT_EQ(g.log_odds(g.cell_index(post.x), g.cell_index(post.y)), 129);
    InverseModelConfig c;
    c.mean_cone_forward_bound = bound;
    RobotInverseModel m(d, c);
    SensorFrame f;
    f.distance_values = {std::round(mean * 1000.0)};
    for (int k = 0; k < 3; ++k) {
      f.time_s = k;
      m.insert_frame(g, Pose2(o, 0.0), f);
    }
    return g;
  };
  const OccupancyGrid with = run(true), without = run(false);
  EXPECT_EQ(with.log_odds(with.cell_index(post.x), with.cell_index(post.y)), 129);
  EXPECT_EQ(state_at(with, post), CellState::Occupied);
  EXPECT_EQ(state_at(with, beyond), CellState::Occupied);
  EXPECT_EQ(without.log_odds(without.cell_index(post.x), without.cell_index(post.y)), 6);
  EXPECT_EQ(state_at(without, post), CellState::Unknown);
  EXPECT_EQ(state_at(without, beyond), CellState::Occupied);
}

// mean_cone_forward_bound, a thin wall seen obliquely (the grazing case of issue 10): a wall one
// cell thick along y = 0.3-0.325 m, its cells Occupied (two hits), the floor in front of it
// known Free; a VL53L0X at (0, 0.0125) looks 20 deg up from +x, 70 deg of incidence. Its rays
// at 7.5, 13.75, 20, 26.25 and 32.5 deg meet the wall's face at 2.2 (beyond the 2 m range: 2),
// 1.209, 0.841, 0.650 and 0.535 m: the mean reads 1.028 m, 0.19 m beyond the axis's surface.
// Without the bound the axis's free rays reach 1.028 - 2 sigma = 0.966 m, through the wall (the
// axis is inside it from 0.841 to 0.914 m): seven readings take its cells from +170 to -117,
// Free. With it the axis's surface lies at most about 0.84 m out (the other rays known Free to
// the face), free space stops 2 sigma / 0.2254 = 0.27 m short of that: the wall keeps its +170.
TEST(InverseSensorModel, AThinWallSeenObliquelyStaysOccupied) {
  const RobotDescription d = one_vl53l0x();
  const Vec2 o{0.0, 0.0125};
  const double yaw = deg2rad(20.0);
  const double face = 0.3 - o.y;
  double mean = 0.0;
  const double offs[5] = {-12.5, -6.25, 0.0, 6.25, 12.5};
  const double w[5] = {kEdgeWeight, kNearWeight, kAxisWeight, kNearWeight, kEdgeWeight};
  for (int i = 0; i < 5; ++i) mean += w[i] * std::min(2.0, face / std::sin(yaw + deg2rad(offs[i])));
  ASSERT_NEAR(mean, 1.028, 1e-3);
  // The wall cell the axis crosses first: the axis enters y = 0.3 at x = 0.2875 / tan(20 deg).
  const Vec2 crossed{face / std::tan(yaw) + 0.005, 0.3125};
  auto run = [&](bool bound) {
    OccupancyGrid g;
    clear_fan(g, o, 45.0, 2.0, 0.3);
    for (int k = 0; k < 2; ++k) {
      ScanUpdate h;
      for (double x = 0.0125; x < 3.0; x += 0.025) h.hits.push_back({x, 0.3125});
      g.insert(h);
    }
    EXPECT_EQ(state_at(g, crossed), CellState::Occupied);
    InverseModelConfig c;
    c.mean_cone_forward_bound = bound;
    RobotInverseModel m(d, c);
    SensorFrame f;
    f.distance_values = {std::round(mean * 1000.0)};
    for (int k = 0; k < 7; ++k) {
      f.time_s = k;
      m.insert_frame(g, Pose2(o, yaw), f);
    }
    return g;
  };
  const OccupancyGrid with = run(true), without = run(false);
  int with_free = 0, without_free = 0;  // wall cells Free after the seven readings
  for (double x = 0.0125; x < 3.0; x += 0.025) {
    with_free += state_at(with, {x, 0.3125}) == CellState::Free;
    without_free += state_at(without, {x, 0.3125}) == CellState::Free;
  }
  EXPECT_EQ(with.log_odds(with.cell_index(crossed.x), with.cell_index(crossed.y)), 170);
  EXPECT_EQ(with_free, 0);
  EXPECT_EQ(state_at(without, crossed), CellState::Free);
  EXPECT_GE(without_free, 2);  // the axis's free rays cross it over 0.2 m (8 cells) at 20 deg
}

// A wall straight ahead, read many times with the VL53L0X's noise (3 % at 1 m, drawn as the
// simulator does: value (1 + 0.03 N(0, 1))) from 9 poses beside each other, on a fresh map:
// the wall's face cell (x 1.0-1.025 m) along the sensors' rows is the first Occupied cell of
// each row or one cell from it, with the bound as without it (the bound cuts readings that are
// consistent with the map only by its noise margin; the face stays where it is).
TEST(InverseSensorModel, AWallReadStraightOnLandsWithinACellOfItsFace) {
  const RobotDescription d = one_vl53l0x();
  auto first_occupied = [&](bool bound, std::vector<int>& first) {
    InverseModelConfig c;
    c.mean_cone_forward_bound = bound;
    RobotInverseModel m(d, c);
    OccupancyGrid g;
    Rng rng(7);
    for (int k = 0; k < 400; ++k) {
      const double y = 0.0125 + 0.025 * (k % 9 - 4);
      SensorFrame f;
      f.time_s = k;
      f.distance_values = {std::round(1000.0 * (1.0 + 0.03 * rng.normal()))};
      m.insert_frame(g, Pose2(0.0, y, 0.0), f);
    }
    first.clear();
    for (int r = -4; r <= 4; ++r) {
      int x = 0;
      while (x < 60 && g.state(x, r) != CellState::Occupied) ++x;
      first.push_back(x);
    }
  };
  std::vector<int> with, without;
  first_occupied(true, with);
  first_occupied(false, without);
  for (std::size_t r = 0; r < with.size(); ++r) {
    EXPECT_NEAR(with[r], 40, 1) << r;
    EXPECT_NEAR(without[r], 40, 1) << r;
  }
}

}  // namespace
}  // namespace swarmmap::mapping

#include "agent/keyframe_map.hpp"

#include <gtest/gtest.h>

#include <limits>

#include "core/angle.hpp"

namespace swarmmap::agent {
namespace {

// An estimator that hands out keyframes the test sets: the seam KeyframeMap reads.
class FakeKeyframes final : public estimation::Estimator {
 public:
  void reset(const Pose2&, const std::array<double, 2>&) override {}
  void predict(const estimation::MotionInput&) override {}
  void update_heading(const estimation::HeadingReading&) override {}
  double end_segment() override { return 0.0; }
  Pose2 pose() const override { return {}; }
  const char* kind() const override { return "fake"; }
  const std::vector<estimation::KeyframeScan>* keyframe_scans() const override { return &kfs; }
  std::uint64_t keyframe_revision() const override { return revision; }
  std::vector<estimation::KeyframeScan> kfs;
  std::uint64_t revision = 0;
};

RobotDescription lidar_robot() {
  RobotDescription d;
  LidarSpec l;
  l.points_per_scan = 360;
  d.lidars.push_back(l);
  return d;
}

// 360 beams, one (bearing 0) returning at 1.0 m, the rest nothing.
estimation::KeyframeScan wall_ahead(const Pose2& pose) {
  estimation::KeyframeScan k;
  k.pose = pose;
  k.scan.angle_min_rad = -kPi;
  k.scan.angle_increment_rad = kTwoPi / 360;
  k.scan.max_range_m = 12;
  k.scan.ranges_m.assign(360, std::numeric_limits<float>::infinity());
  k.scan.ranges_m[180] = 1.0f;  // -pi + 180 x 1 degree = 0
  return k;
}

TEST(KeyframeMap, InsertsNewKeyframesAndRebuildsWhenTheRevisionChanges) {
  const RobotDescription d = lidar_robot();
  mapping::OccupancyGridMap map(d, {}, {}, 0.0);
  FakeKeyframes e;
  KeyframeMap km;
  e.kfs.push_back(wall_ahead(Pose2(0, 0, 0)));
  km.sync(e, map);
  EXPECT_EQ(map.state_at({1.01, 0.0}), mapping::CellState::Occupied);
  EXPECT_EQ(map.state_at({0.5, 0.0}), mapping::CellState::Free);
  EXPECT_EQ(km.stats().inserted, 1);
  // The pose moved, the revision did not: the map keeps what it has, nothing re-inserted.
  e.kfs[0].pose = Pose2(0.3, 0, 0);
  km.sync(e, map);
  EXPECT_EQ(km.stats().inserted, 1);
  EXPECT_EQ(map.state_at({1.01, 0.0}), mapping::CellState::Occupied);
  // Revision bumped: the grid is rebuilt from the keyframe at its new pose; the old wall cell
  // is gone (unknown: nothing else ever saw it), the new one is there.
  const std::uint64_t v = map.version();
  ++e.revision;
  km.sync(e, map);
  EXPECT_EQ(km.stats().rebuilds, 1);
  EXPECT_EQ(km.stats().inserted, 2);
  EXPECT_GT(map.version(), v);
  EXPECT_EQ(map.state_at({1.31, 0.0}), mapping::CellState::Occupied);
  EXPECT_EQ(map.state_at({1.01, 0.0}), mapping::CellState::Free);
  EXPECT_EQ(map.state_at({0.1, 0.0}), mapping::CellState::Unknown);  // behind the new start
  // A second keyframe is added on top.
  e.kfs.push_back(wall_ahead(Pose2(0, 1, 0)));
  km.sync(e, map);
  EXPECT_EQ(km.stats().inserted, 3);
  EXPECT_EQ(map.state_at({1.01, 1.0}), mapping::CellState::Occupied);
}

TEST(KeyframeMap, AMapThatMustNotBeRebuiltOnlyGainsKeyframes) {
  const RobotDescription d = lidar_robot();
  mapping::OccupancyGridMap map(d, {}, {}, 0.0);
  FakeKeyframes e;
  KeyframeMap km;
  e.kfs.push_back(wall_ahead(Pose2(0, 0, 0)));
  km.sync(e, map, false);
  e.kfs[0].pose = Pose2(0.3, 0, 0);
  ++e.revision;
  km.sync(e, map, false);
  EXPECT_EQ(km.stats().rebuilds, 0);
  EXPECT_EQ(map.state_at({1.01, 0.0}), mapping::CellState::Occupied);
}

TEST(KeyframeMap, IgnoresEstimatorsWithoutKeyframes) {
  mapping::OccupancyGridMap map(lidar_robot(), {}, {}, 0.0);
  struct None final : estimation::Estimator {
    void reset(const Pose2&, const std::array<double, 2>&) override {}
    void predict(const estimation::MotionInput&) override {}
    void update_heading(const estimation::HeadingReading&) override {}
    double end_segment() override { return 0.0; }
    Pose2 pose() const override { return {}; }
    const char* kind() const override { return "none"; }
  } e;
  KeyframeMap km;
  const std::uint64_t v = map.version();
  km.sync(e, map);
  EXPECT_EQ(map.version(), v);
  EXPECT_EQ(km.stats().inserted, 0);
}

}  // namespace
}  // namespace swarmmap::agent

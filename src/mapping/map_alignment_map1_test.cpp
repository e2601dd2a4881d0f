// Map alignment on thesis map 1 with grids built as robots build them: the simulator's ray caster
// (sim::RayCaster, what the simulated distance sensors and lidar cast against) on map 1's
// geometry, a 360-beam lidar with range noise, the inverse sensor model (add_ray_reading) into
// each robot's log-odds grid, each robot in its own frame (its start pose, unknown to the other),
// scanning from poses across its part of the map with a small localisation error per scan.
// The aligner sees only the two grids; the test knows the start poses and scores the transform.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>

#include "core/angle.hpp"
#include "mapping/map1_robot_grids.hpp"
#include "mapping/map_alignment.hpp"

namespace swarmmap::mapping {
namespace {

using testing::Map1;
using testing::robot_grid;

double position_error(const Pose2& a, const Pose2& b) {
  return (a.position - b.position).norm();
}
double yaw_error_deg(const Pose2& a, const Pose2& b) {
  return std::abs(rad2deg(wrap_angle(a.yaw - b.yaw)));
}

TEST(MapAlignmentMap1, RecoversTheRelativeStartPoseOfTwoRobotsThatMappedOverlappingParts) {
  const Map1 m;
  // Robot A starts at map 1's first team start (section 1, facing north); robot B at a pose of
  // section 9 facing south-west. Neither knows the other's.
  const Pose2 start_a(-2.31867, -2.11749, deg2rad(90));
  const Pose2 start_b(1.8, 1.2, deg2rad(-120));
  const Pose2 truth = start_a.inverse().compose(start_b);  // B's frame in A's
  for (const std::uint64_t seed : {1, 2, 3}) {
    const OccupancyGrid a = robot_grid(
        m, start_a, [](Vec2 p) { return p.x < 0.3; }, 2.0, 150, seed);
    const OccupancyGrid b = robot_grid(
        m, start_b, [](Vec2 p) { return p.x > -0.5; }, 2.0, 150, seed + 100);
    const MapAlignment r = align_grids(a, b);
    std::printf(
        "map 1 seed %d: error %.4f m %.3f deg, omega %.4f (occupied %.4f), overlap %lld, occupied "
        "agree %lld, "
        "accepted %d %s\n",
        static_cast<int>(seed), position_error(r.b_to_a, truth), yaw_error_deg(r.b_to_a, truth),
        r.omega, r.omega_occupied, static_cast<long long>(r.overlap_cells),
        static_cast<long long>(r.occupied_agree), r.accepted ? 1 : 0, r.reason.c_str());
    EXPECT_TRUE(r.accepted) << r.reason;
    EXPECT_LE(position_error(r.b_to_a, truth), 0.05) << seed;
    EXPECT_LE(yaw_error_deg(r.b_to_a, truth), 2.0) << seed;
  }
}

TEST(MapAlignmentMap1, NeverMergesTwoRobotsThatMappedDisjointParts) {
  const Map1 m;
  const Pose2 start_a(-2.31867, -2.11749, deg2rad(90));
  const Pose2 start_b(1.8, 1.2, deg2rad(-120));
  for (const std::uint64_t seed : {1, 2, 3}) {
    // Range 0.8 m from x < -1.2 and from x > 1.2: A's readings end west of x = -0.4, B's east
    // of x = 0.4; no cell is seen by both.
    const OccupancyGrid a = robot_grid(
        m, start_a, [](Vec2 p) { return p.x < -1.2; }, 0.8, 150, seed);
    const OccupancyGrid b = robot_grid(
        m, start_b, [](Vec2 p) { return p.x > 1.2; }, 0.8, 150, seed + 100);
    const MapAlignment r = align_grids(a, b);
    std::printf(
        "map 1 disjoint seed %d: omega %.4f (occupied %.4f), overlap %lld, occupied agree %lld: "
        "%s\n",
        static_cast<int>(seed), r.omega, r.omega_occupied, static_cast<long long>(r.overlap_cells),
        static_cast<long long>(r.occupied_agree), r.reason.c_str());
    EXPECT_FALSE(r.accepted) << seed;
  }
}

// Rooms 6 and 9 of map 1 are look-alike rectangles: a robot that mapped only room 6 and one that
// mapped only room 9 share no cell, yet room 9 turned by about 180 degrees lies on room 6 with
// an acceptance index above the threshold (what a DSCT run merged before the rotation window:
// docs/team.md). Robots with a compass keep frames with the world's axes (up to the compass's
// error), so the relative rotation searched is a window about zero, and that placement is
// outside it; the test checks both searches on the same grids.
TEST(MapAlignmentMap1, ACompassRotationWindowRejectsTheLookAlikeRoomsThatAFullSearchMerges) {
  const Map1 m;
  const Pose2 start_a(-1.4, -1.9, deg2rad(90));      // room 6
  const Pose2 start_b(1.25592, 0.737, deg2rad(90));  // room 9, the same heading (compass)
  auto room6 = [](Vec2 p) { return p.x > -2.0 && p.x < 0.15 && p.y > -2.4 && p.y < -0.65; };
  auto room9 = [](Vec2 p) { return p.x > 0.8 && p.x < 2.4 && p.y > 0.55 && p.y < 2.4; };
  int full_accepted = 0;
  for (const std::uint64_t seed : {1, 2, 3}) {
    const OccupancyGrid a = robot_grid(m, start_a, room6, 1.0, 20, seed);
    const OccupancyGrid b = robot_grid(m, start_b, room9, 1.0, 20, seed + 100);
    const MapAlignment full = align_grids(a, b);
    MapAlignmentConfig window;
    window.max_rotation_rad = deg2rad(15);
    const MapAlignment w = align_grids(a, b, window);
    std::printf(
        "rooms 6/9 seed %d: full search %s omega %.4f at (%.2f, %.2f, %.1f deg) %s; window %s "
        "omega %.4f %s\n",
        static_cast<int>(seed), full.accepted ? "accepted" : "rejected", full.omega,
        full.b_to_a.position.x, full.b_to_a.position.y, rad2deg(full.b_to_a.yaw),
        full.reason.c_str(), w.accepted ? "accepted" : "rejected", w.omega, w.reason.c_str());
    full_accepted += full.accepted;
    EXPECT_FALSE(w.accepted) << seed;
  }
  // The full search merges the disjoint rooms for 2 of the 3 seeds (seed 1 is rejected for
  // its overlap): the window, not omega, is what keeps them apart.
  EXPECT_EQ(full_accepted, 2);
}

}  // namespace
}  // namespace swarmmap::mapping

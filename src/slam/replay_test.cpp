// The replay on the checked-in Intel slice, and the final occupancy map on a scan whose walls
// are known.
#include "slam/replay.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "slam/synthetic_room.hpp"

namespace swarmmap::slam {
namespace {

TEST(Replay, IntelSlice) {
  const ReplayResult r =
      replay_log(std::string(SWARMMAP_ROOT) + "/tests/data/intel-slice.clf", ReplayOptions{});
  ASSERT_EQ(r.trajectory.size(), 122u);
  EXPECT_EQ(r.reader.front_laser, 122);
  EXPECT_NEAR(r.log_duration_s, 976052920.804520 - 976052896.334553, 1e-6);
  EXPECT_EQ(r.trajectory.front().t_s, 976052896.334553);
  // The map frame is the first submap's, which starts at the first scan; the graph may move
  // that scan by a little.
  EXPECT_LT(r.trajectory.front().pose.position.norm(), 0.05);
  EXPECT_GT(r.slam.keyframes, 5);
  EXPECT_GT(r.slam.mean_local_score, 0.7);
  long occupied = 0, free = 0;
  for (std::size_t i = 0; i < r.map.cells.size(); ++i) {
    occupied += r.map.cells[i] == 100;
    free += r.map.cells[i] == 0;
  }
  EXPECT_GT(occupied, 500);
  EXPECT_GT(free, 10 * occupied);
}

TEST(Replay, OccupancyMapOfAKnownBox) {
  // A robot at (2, 1.5) facing +x in a 3.95 m x 2.95 m box (walls inside cells, not on their
  // edges), scanning 720 beams over 360 degrees.
  std::vector<synthetic::Segment> walls;
  synthetic::add_box(walls, {0.02, 0.02}, {3.97, 2.97});
  LaserRecord scan;
  scan.start_angle_rad = -kPi;
  scan.angle_step_rad = kPi / 360;
  scan.max_range_m = 80;
  const Pose2 pose(2, 1.5, 0);
  for (int i = 0; i < 720; ++i)
    scan.ranges_m.push_back(static_cast<float>(
        synthetic::cast(walls, pose, scan.bearing(static_cast<std::size_t>(i)), 80)));
  scan.ranges_m[5] = 81.83f;  // nothing seen: neither a hit nor a free ray
  // A cell turns free after 4 passes (log-odds -16, p = 0.17 < 0.196); one hit makes it
  // occupied (+9, p = 0.71 > 0.65). Five scans from the same pose:
  const OccupancyMap m =
      build_occupancy_map(std::vector<LaserRecord>(5, scan), std::vector<Pose2>(5, pose), 0.05);
  auto at = [&](double x, double y) {
    return m.cells(static_cast<int>(std::floor((x - m.origin.x) / 0.05)),
                   static_cast<int>(std::floor((y - m.origin.y) / 0.05)));
  };
  EXPECT_EQ(at(2.0, 1.5), 0);  // the robot's cell
  EXPECT_EQ(at(1.0, 1.0), 0);  // inside the box
  EXPECT_EQ(at(3.6, 2.6), 0);
  EXPECT_EQ(at(3.97, 1.5), 100);  // east wall
  EXPECT_EQ(at(2.0, 0.02), 100);  // south wall
  EXPECT_EQ(at(0.02, 2.0), 100);  // west wall
  EXPECT_EQ(at(1.0, 2.97), 100);  // north wall
  long occupied = 0;
  for (std::size_t i = 0; i < m.cells.size(); ++i) occupied += m.cells[i] == 100;
  // The perimeter is 13.8 m: 276 cells along the walls, a few more where a wall crosses cells
  // diagonally at the corners.
  EXPECT_GE(occupied, 270);
  EXPECT_LE(occupied, 290);
  // Outside the walls nothing was seen.
  EXPECT_LT(m.origin.x, 0.0);
  EXPECT_EQ(m.cells(0, 0), -1);
}

}  // namespace
}  // namespace swarmmap::slam

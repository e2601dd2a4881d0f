// Replays a CARMEN log through GraphSlam: each front-laser scan (FLASER, ROBOTLASER1) with the
// odometry pose logged on its line, in file order, as fast as the code runs. Rear-laser scans
// (RLASER) are read and counted but not matched: GraphSlam takes one laser. The laser is taken
// at the odometry pose (the Radish logs set the laser offset PARAMs to 0).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "core/grid.hpp"
#include "slam/carmen_log.hpp"
#include "slam/graph_slam.hpp"

namespace swarmmap::slam {

struct ScanPose {
  double t_s = 0;  ///< the scan's ipc_timestamp (s)
  Pose2 pose;      ///< estimated (m, m, rad), in the frame of the first submap
  Pose2 odometry;  ///< as logged
  int line = 0;    ///< line in the log
};

/// A trinary occupancy map: -1 unknown, 0 free, 100 occupied; cell (0, 0) at origin (lower
/// left), rows from the south.
struct OccupancyMap {
  Grid<std::int8_t> cells;
  double resolution_m = 0.05;
  Vec2 origin;
};

struct ReplayOptions {
  SlamOptions slam;
  ReaderOptions reader;
  double map_resolution_m = 0.05;
  /// Called every few hundred scans and at the end: log seconds replayed, fraction of the
  /// file read.
  std::function<void(double log_s, double fraction)> progress;
};

struct ReplayResult {
  std::vector<ScanPose> trajectory;
  ReaderStats reader;
  SlamStats slam;
  OccupancyMap map;
  double log_duration_s = 0;  ///< last minus first scan stamp
  long rear_scans_unused = 0;
};

ReplayResult replay_log(const std::string& path, const ReplayOptions& options);

/// The occupancy map of scans placed at poses (ray traced: cells crossed are free, the return's
/// cell occupied; integer log-odds, each scan's evidence counted once per cell it touches).
OccupancyMap build_occupancy_map(const std::vector<LaserRecord>& scans,
                                 const std::vector<Pose2>& poses, double resolution_m);

/// A scan's returns as points in the robot frame (m).
void scan_points(const LaserRecord& scan, std::vector<Vec2>& out);

}  // namespace swarmmap::slam

#include "slam/replay.hpp"

#include <sys/stat.h>

#include <algorithm>
#include <cmath>

namespace swarmmap::slam {

void scan_points(const LaserRecord& scan, std::vector<Vec2>& out) {
  out.clear();
  for (std::size_t i = 0; i < scan.ranges_m.size(); ++i)
    if (scan.is_return(i)) out.push_back(Vec2::from_angle(scan.bearing(i)) * scan.ranges_m[i]);
}

ReplayResult replay_log(const std::string& path, const ReplayOptions& options) {
  ReplayResult res;
  CarmenReader reader(path, options.reader);
  struct stat st {};
  const double file_bytes = ::stat(path.c_str(), &st) == 0 ? double(st.st_size) : 0.0;
  GraphSlam slam(options.slam);
  std::vector<LaserRecord> scans;
  std::vector<Vec2> pts;
  CarmenRecord rec;
  while (reader.next(rec)) {
    auto* l = std::get_if<LaserRecord>(&rec);
    if (!l) continue;
    if (l->source == LaserSource::Rear) {
      ++res.rear_scans_unused;
      continue;
    }
    scan_points(*l, pts);
    slam.add_scan(l->odom_pose, pts);
    res.trajectory.push_back({l->timestamp_s, {}, l->odom_pose, l->line});
    // Keep the scan for the final map, without what the map does not need.
    scans.push_back(std::move(*l));
    if (options.progress && scans.size() % 500 == 0) {
      const double done =
          file_bytes > 0 ? std::min(1.0, reader.compressed_bytes_read() / file_bytes) : 0;
      options.progress(scans.back().timestamp_s - scans.front().timestamp_s, done);
    }
  }
  slam.finish();
  std::vector<Pose2> poses(res.trajectory.size());
  for (std::size_t i = 0; i < poses.size(); ++i)
    res.trajectory[i].pose = poses[i] = slam.scan_pose(i);
  if (!scans.empty()) {
    double lo = scans.front().timestamp_s, hi = lo;
    for (const auto& s : scans) lo = std::min(lo, s.timestamp_s), hi = std::max(hi, s.timestamp_s);
    res.log_duration_s = hi - lo;
  }
  res.map = build_occupancy_map(scans, poses, options.map_resolution_m);
  res.reader = reader.stats();
  res.slam = slam.stats();
  if (options.progress) options.progress(res.log_duration_s, 1.0);
  return res;
}

OccupancyMap build_occupancy_map(const std::vector<LaserRecord>& scans,
                                 const std::vector<Pose2>& poses, double resolution_m) {
  OccupancyMap m;
  m.resolution_m = resolution_m;
  if (scans.empty()) return m;
  // Bounds of every return and sensor position.
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  std::vector<Vec2> pts;
  for (std::size_t k = 0; k < scans.size(); ++k) {
    scan_points(scans[k], pts);
    pts.push_back({0, 0});
    for (const Vec2& p : pts) {
      const Vec2 w = poses[k].transform(p);
      x0 = std::min(x0, w.x), y0 = std::min(y0, w.y), x1 = std::max(x1, w.x),
      y1 = std::max(y1, w.y);
    }
  }
  m.origin =
      Vec2(std::floor(x0 / resolution_m) - 2, std::floor(y0 / resolution_m) - 2) * resolution_m;
  const int w = static_cast<int>(std::ceil((x1 - m.origin.x) / resolution_m)) + 3;
  const int h = static_cast<int>(std::ceil((y1 - m.origin.y) / resolution_m)) + 3;
  // Integer log-odds: a hit adds 9, a pass subtracts 4 (ln(0.7/0.3) and ln(0.4/0.6) scaled
  // by 10 and rounded), clamped to +-100 so a cell can change its mind after a few scans.
  Grid<std::int16_t> lo(w, h, 0);
  Grid<std::uint32_t> stamp(w, h, 0);  // last scan (1-based) that touched a cell
  constexpr int kHit = 9, kMiss = -4, kClamp = 100;
  auto cell = [&](Vec2 p, int& cx, int& cy) {
    cx = static_cast<int>(std::floor((p.x - m.origin.x) / resolution_m));
    cy = static_cast<int>(std::floor((p.y - m.origin.y) / resolution_m));
  };
  for (std::size_t k = 0; k < scans.size(); ++k) {
    const std::uint32_t id = static_cast<std::uint32_t>(k + 1);
    scan_points(scans[k], pts);
    int sx = 0, sy = 0;
    cell(poses[k].position, sx, sy);
    // Hits first, so a ray passing a cell another ray of the same scan hit leaves it occupied.
    for (const Vec2& p : pts) {
      int hx = 0, hy = 0;
      cell(poses[k].transform(p), hx, hy);
      if (stamp(hx, hy) == id) continue;
      stamp(hx, hy) = id;
      lo(hx, hy) = static_cast<std::int16_t>(std::min(kClamp, lo(hx, hy) + kHit));
    }
    for (const Vec2& p : pts) {
      int hx = 0, hy = 0;
      cell(poses[k].transform(p), hx, hy);
      // Bresenham from the sensor to the cell before the hit.
      int x = sx, y = sy;
      const int dx = std::abs(hx - sx), dy = -std::abs(hy - sy);
      const int stx = sx < hx ? 1 : -1, sty = sy < hy ? 1 : -1;
      int err = dx + dy;
      while (!(x == hx && y == hy)) {
        if (stamp(x, y) != id) {
          stamp(x, y) = id;
          lo(x, y) = static_cast<std::int16_t>(std::max(-kClamp, lo(x, y) + kMiss));
        }
        const int e2 = 2 * err;
        if (e2 >= dy) err += dy, x += stx;
        if (e2 <= dx) err += dx, y += sty;
      }
    }
  }
  m.cells = Grid<std::int8_t>(w, h, -1);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      if (stamp(x, y) == 0) continue;
      // ROS map_server thresholds: occupied above p = 0.65, free below p = 0.196.
      const double p = 1.0 / (1.0 + std::exp(-lo(x, y) / 10.0));
      m.cells(x, y) = p > 0.65 ? 100 : (p < 0.196 ? 0 : -1);
    }
  return m;
}

}  // namespace swarmmap::slam

#include "mapping/occupancy_grid_map.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace swarmmap::mapping {

OccupancyGridMap::OccupancyGridMap(const RobotDescription& d, OccupancyGridConfig grid,
                                   InverseModelConfig model, double footprint_free_radius_m)
    : grid_(grid),
      model_(d, model),
      lidars_(d.lidars),
      model_config_(model),
      footprint_r_(footprint_free_radius_m) {}

void OccupancyGridMap::add_footprint(const Pose2& pose) {
  // One free chord per cell row across the disc: every cell the chords cross is a miss. The
  // chords stop half a cell inside the radius so that a wall cell touching the body keeps its hit.
  const double c = grid_.cell_m();
  const double r = footprint_r_ - 0.5 * c;
  if (r <= 0) return;
  const Vec2 p = pose.position;
  for (double dy = -std::floor(r / c) * c; dy <= r + 1e-12; dy += c) {
    const double half = std::sqrt(std::max(0.0, r * r - dy * dy));
    scan_.free.push_back({{p.x - half, p.y + dy}, {p.x + half, p.y + dy}});
  }
}

void OccupancyGridMap::commit() {
  if (scan_.empty()) return;
  const std::uint64_t before = grid_.version();
  grid_.insert(scan_);
  if (grid_.version() == before) return;
  record_dirty();
}

void OccupancyGridMap::add_log_odds(int x0, int y0, const Grid<std::int16_t>& cells) {
  const std::uint64_t before = grid_.version();
  grid_.add_log_odds(x0, y0, cells);
  if (grid_.version() != before) record_dirty();
}

void OccupancyGridMap::record_dirty() {
  const CellBox d = grid_.dirty_box();
  grid_.mark_clean();
  if (d.empty()) return;
  known_ = known_.united(d);
  const double c = grid_.cell_m();
  MapBox b;
  b.add(Vec2{d.x0 * c, d.y0 * c});
  b.add(Vec2{d.x1 * c, d.y1 * c});
  log_.record(b);
}

void OccupancyGridMap::insert(const Pose2& pose, const SensorFrame& frame) {
  scan_.clear();
  model_.add_frame(scan_, pose, frame, grid_.cell_m(), &grid_);
  if (footprint_r_ > 0) add_footprint(pose);
  commit();
}

void OccupancyGridMap::insert_lidar_scan(const Pose2& robot_pose, int lidar, const LidarScan& ls,
                                         const std::vector<std::pair<double, Pose2>>& knots) {
  if (lidar < 0 || lidar >= static_cast<int>(lidars_.size()))
    throw Error(
        fmt::format("insert_lidar_scan: no lidar {} (the profile has {})", lidar, lidars_.size()));
  const LidarSpec& spec = lidars_[static_cast<std::size_t>(lidar)];
  scan_.clear();
  const int beams = static_cast<int>(ls.ranges_m.size());
  if (!knots.empty() && beams > 1 && spec.rate_hz > 0 && model_config_.lidar_deskew) {
    const double period = 1.0 / (spec.rate_hz * beams);
    const double t_first = ls.stamp_s - (beams - 1) * period;
    beam_poses_.resize(static_cast<std::size_t>(beams));
    std::size_t j = 0;
    for (int k = 0; k < beams; ++k) {
      const double tb = t_first + k * period;
      while (j + 1 < knots.size() && knots[j].first < tb - 1e-9) ++j;
      beam_poses_[static_cast<std::size_t>(k)] =
          robot_pose.compose(knots[j].second).compose(spec.mount);
    }
    add_lidar_scan(scan_, robot_pose.compose(spec.mount), ls, spec, model_config_, &beam_poses_);
  } else {
    add_lidar_scan(scan_, robot_pose.compose(spec.mount), ls, spec, model_config_);
  }
  if (footprint_r_ > 0) add_footprint(robot_pose);
  commit();
}

void OccupancyGridMap::clear() {
  MapBox changed = extent();
  grid_ = OccupancyGrid(grid_.config());
  known_ = {};
  scan_.clear();
  log_.record(changed);
}

CellState OccupancyGridMap::state_at(Vec2 p) const {
  return grid_.state(grid_.cell_index(p.x), grid_.cell_index(p.y));
}

double OccupancyGridMap::occupied_probability(Vec2 p) const {
  // Cells never updated hold log-odds 0, probability 0.5: nothing known.
  return grid_.probability(grid_.cell_index(p.x), grid_.cell_index(p.y));
}

CellStateGrid OccupancyGridMap::snapshot(const MapGeometry& window) const {
  CellStateGrid g{window, Grid<CellState>(window.width, window.height, CellState::Unknown)};
  for (int y = 0; y < window.height; ++y)
    for (int x = 0; x < window.width; ++x) g.cells(x, y) = state_at(window.center(x, y));
  return g;
}

MapBox OccupancyGridMap::extent() const {
  MapBox b;
  if (known_.empty()) return b;
  const double c = grid_.cell_m();
  b.add(Vec2{known_.x0 * c, known_.y0 * c});
  b.add(Vec2{known_.x1 * c, known_.y1 * c});
  return b;
}

void OccupancyGridMap::occupancy(const MapGeometry& window, Grid<std::uint8_t>& out) const {
  if (out.width() != window.width || out.height() != window.height)
    out.assign(window.width, window.height, 0);
  // state_at(window.center(x, y)) == Occupied, with the grid cell of each column and row found
  // once: the same cells, without a floor per cell.
  columns_.resize(static_cast<std::size_t>(window.width));
  for (int x = 0; x < window.width; ++x) columns_[x] = grid_.cell_index(window.center(x, 0).x);
  const std::int16_t occupied = grid_.occupied_log_odds();
  for (int y = 0; y < window.height; ++y) {
    const int gy = grid_.cell_index(window.center(0, y).y);
    std::uint8_t* row = &out(0, y);
    for (int x = 0; x < window.width; ++x)
      row[x] = grid_.log_odds(columns_[x], gy) >= occupied ? 1 : 0;
  }
}

void OccupancyGridMap::assign_obstacle_points(const std::vector<Vec2>& points) {
  // A team's merged point map: obstacles only, so the grid restarts with a hit at each point.
  MapBox changed = extent();
  grid_ = OccupancyGrid(grid_.config());
  known_ = {};
  scan_.clear();
  scan_.hits = points;
  if (!scan_.empty()) {
    grid_.insert(scan_);
    known_ = grid_.dirty_box();
    grid_.mark_clean();
  }
  changed.add(extent());
  log_.record(changed);
}

CellStateGrid OccupancyGridMap::known_snapshot(int pad) const {
  const CellBox b{known_.x0 - pad, known_.y0 - pad, known_.x1 + pad, known_.y1 + pad};
  return grid_.snapshot(known_.empty() ? CellBox{} : b);
}

std::vector<Vec2> OccupancyGridMap::obstacle_points() const {
  std::vector<Vec2> pts;
  const double c = grid_.cell_m();
  for (int y = known_.y0; y < known_.y1; ++y)
    for (int x = known_.x0; x < known_.x1; ++x)
      if (grid_.state(x, y) == CellState::Occupied) pts.push_back({(x + 0.5) * c, (y + 0.5) * c});
  return pts;
}

}  // namespace swarmmap::mapping

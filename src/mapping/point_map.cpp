#include "mapping/point_map.hpp"

#include <cmath>

#include "mapping/workspace_matrix.hpp"

namespace swarmmap::mapping {

PointMap::PointMap(const RobotDescription& description, ObstaclePointConfig config, double cell_m)
    : extractor_(description, std::move(config)), cell_m_(cell_m) {}

PointMap::PointMap(const std::vector<Vec2>& points, double cell_m)
    : PointMap(RobotDescription{}, ObstaclePointConfig{}, cell_m) {
  assign_obstacle_points(points);
}

void PointMap::insert(const Pose2& pose, const SensorFrame& frame) {
  const std::size_t before = points_.size();
  if (extractor_.append(pose, frame.distance_values, points_) == 0) return;
  MapBox changed;
  for (std::size_t i = before; i < points_.size(); ++i) changed.add(points_[i]);
  extent_.add(changed);
  log_.record(changed);
}

void PointMap::assign_obstacle_points(const std::vector<Vec2>& points) {
  MapBox changed = extent_;
  points_ = points;
  extent_ = {};
  for (const Vec2& p : points_) extent_.add(p);
  changed.add(extent_);
  log_.record(changed);
}

CellState PointMap::state_at(Vec2 p) const {
  const double cx = std::floor(p.x / cell_m_), cy = std::floor(p.y / cell_m_);
  for (const Vec2& q : points_)
    if (std::floor(q.x / cell_m_) == cx && std::floor(q.y / cell_m_) == cy)
      return CellState::Occupied;
  return CellState::Unknown;
}

CellStateGrid PointMap::snapshot(const MapGeometry& window) const {
  CellStateGrid g{window, Grid<CellState>(window.width, window.height, CellState::Unknown)};
  for (const Vec2& p : points_) {
    const int x = window.cell_x(p.x), y = window.cell_y(p.y);
    if (window.in_bounds(x, y)) g.cells(x, y) = CellState::Occupied;
  }
  return g;
}

void PointMap::occupancy(const MapGeometry& window, Grid<std::uint8_t>& out) const {
  point_occupancy(points_, window, out);
}

void point_occupancy(const std::vector<Vec2>& points, const MapGeometry& window,
                     Grid<std::uint8_t>& out) {
  WorkspaceSpec spec;
  spec.cell_m = window.cell_m;
  spec.origin = window.origin_m;
  spec.width_cells = window.width;
  spec.height_cells = window.height;
  out = build_workspace(points, spec).cells;
}

}  // namespace swarmmap::mapping

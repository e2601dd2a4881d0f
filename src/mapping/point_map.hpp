// The thesis point map behind the Map interface (kind `points`, the default): every reading of
// the selected sensors becomes an obstacle point at the estimated pose (ObstaclePointExtractor,
// FACTS.md 1.4), and nothing else is known: no free space, no uncertainty. Cells, where the
// interface asks for them, are Occupied when a point falls inside, else Unknown; route planning's
// occupancy is the thesis workspace matrix of the points over the planning window.
#pragma once

#include <vector>

#include "mapping/map.hpp"
#include "mapping/map_change_log.hpp"
#include "mapping/obstacle_points.hpp"

namespace swarmmap::mapping {

/// The thesis workspace matrix of bare points over a window: out(x, y) = 1 where a point falls.
void point_occupancy(const std::vector<Vec2>& points, const MapGeometry& window,
                     Grid<std::uint8_t>& out);

class PointMap final : public Map {
 public:
  /// `cell_m`: the cells state_at() answers for (m, anchored at the frame origin).
  PointMap(const RobotDescription& description, ObstaclePointConfig config, double cell_m = 0.1);
  /// A map of given points with no sensors (insert() adds nothing): planning on a known map.
  explicit PointMap(const std::vector<Vec2>& points, double cell_m = 0.1);

  void insert(const Pose2& pose, const SensorFrame& frame) override;
  CellState state_at(Vec2 p) const override;
  double occupied_probability(Vec2 p) const override {
    return state_at(p) == CellState::Occupied ? 1.0 : 0.5;
  }
  CellStateGrid snapshot(const MapGeometry& window) const override;
  std::uint64_t version() const override { return log_.version(); }
  MapBox changed_since(std::uint64_t version) const override { return log_.since(version); }
  MapBox extent() const override { return extent_; }
  void occupancy(const MapGeometry& window, Grid<std::uint8_t>& out) const override;
  void assign_obstacle_points(const std::vector<Vec2>& points) override;
  std::unique_ptr<Map> clone() const override { return std::make_unique<PointMap>(*this); }
  std::vector<Vec2> obstacle_points() const override { return points_; }
  const char* kind() const override { return "points"; }

  /// The points themselves (m, robot frame), in the order taken.
  const std::vector<Vec2>& points() const { return points_; }

 private:
  ObstaclePointExtractor extractor_;
  double cell_m_;
  std::vector<Vec2> points_;
  MapBox extent_;
  MapChangeLog log_;
};

}  // namespace swarmmap::mapping

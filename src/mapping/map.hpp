// The brain's map: what every map kind offers the agent, the explorers, route planning, team
// sharing and the run outputs, so that the thesis point map and a log-odds occupancy grid are
// interchangeable. Frame: the robot's own (the estimate's), metres. A map is fed one step's
// readings at the estimated pose; it answers what a place is believed to be (CellState), says
// what changed (a version counter and the box that changed since a version), hands route planning
// the obstacle cells of a planning window, and exports a CellStateGrid snapshot and obstacle
// points for the run outputs and the team.
#pragma once

#include <algorithm>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "core/grid.hpp"
#include "core/pose2.hpp"
#include "core/sensor_frame.hpp"
#include "mapping/map_geometry.hpp"

namespace swarmmap::mapping {

/// An axis-aligned box in the map's frame (m); empty until something is added.
struct MapBox {
  Vec2 min{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  Vec2 max{-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  bool empty() const { return min.x > max.x || min.y > max.y; }
  void add(Vec2 p) {
    min = {std::min(min.x, p.x), std::min(min.y, p.y)};
    max = {std::max(max.x, p.x), std::max(max.y, p.y)};
  }
  void add(const MapBox& b) {
    if (b.empty()) return;
    add(b.min);
    add(b.max);
  }
  bool operator==(const MapBox&) const = default;
};

class Map {
 public:
  virtual ~Map() = default;

  /// One step's readings (frame.distance_values, frame.lidar_scans) taken at `pose` (robot
  /// frame). Bumps version() when the map changed.
  virtual void insert(const Pose2& pose, const SensorFrame& frame) = 0;

  /// What the map believes of the place p (m, robot frame).
  virtual CellState state_at(Vec2 p) const = 0;
  /// The probability that p is occupied (0.5: nothing known; the point map knows only 1 and 0.5).
  virtual double occupied_probability(Vec2 p) const = 0;
  /// The beliefs over a window (cells outside what the map covers are Unknown).
  virtual CellStateGrid snapshot(const MapGeometry& window) const = 0;

  /// Counts changes: different after every insert() or assignment that changed something.
  virtual std::uint64_t version() const = 0;
  /// A box covering every change made after `version` (empty: nothing changed). It may cover
  /// more than what changed (a map may keep only a short history), never less.
  virtual MapBox changed_since(std::uint64_t version) const = 0;
  /// A box covering everything the map knows (empty for an empty map).
  virtual MapBox extent() const = 0;

  /// Route planning's occupancy over a planning window: out(x, y) = 1 where the map holds an
  /// obstacle in cell (x, y), else 0 (free and unknown alike: route planning plans optimistically
  /// through the unknown and replans on discovery). `out` is resized to the window.
  virtual void occupancy(const MapGeometry& window, Grid<std::uint8_t>& out) const = 0;

  /// Replaces everything by these obstacle points (m, robot frame): a team's merged point map.
  virtual void assign_obstacle_points(const std::vector<Vec2>& points) = 0;
  /// An independent copy (the map route following starts from).
  virtual std::unique_ptr<Map> clone() const = 0;

  /// Obstacles as points (m, robot frame): the thesis map's points, a grid's occupied cell
  /// centres. For the team's messages and the run outputs.
  virtual std::vector<Vec2> obstacle_points() const = 0;
  /// The kind's name (behaviour.mapping.kind).
  virtual const char* kind() const = 0;
};

}  // namespace swarmmap::mapping

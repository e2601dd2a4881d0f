// The log-odds occupancy grid behind the Map interface (kind `occupancy_grid`): each step's
// readings go through the robot's inverse sensor models (RobotInverseModel: rays, cones, lidar
// beams with free space and "nothing seen") into an OccupancyGrid at the estimated pose, and the
// robot's own footprint is marked free (a real robot knows its body stands on free floor; without
// this a short-range ring never clears the cells under the robot, and a frontier goal one cell
// from its frontier can lie under the body). Robot frame, metres; cells anchored at the origin.
//
// Route planning's occupancy (Map::occupancy) is Occupied cells only: unknown plans as free, as
// Nav2 does with allow_unknown, and the navigator's inflation keeps the body off every wall seen;
// a wall discovered on the way is replanned around (docs/mapping.md "The grid in the agent").
#pragma once

#include <utility>
#include <vector>

#include "core/robot_description.hpp"
#include "mapping/inverse_sensor_model.hpp"
#include "mapping/map.hpp"
#include "mapping/map_change_log.hpp"
#include "mapping/occupancy_grid.hpp"

namespace swarmmap::mapping {

class OccupancyGridMap final : public Map {
 public:
  /// footprint_free_radius_m: cells whose centres lie this close to the robot centre are
  /// cleared at every insert (0 = off). Errors as OccupancyGrid and RobotInverseModel do.
  OccupancyGridMap(const RobotDescription& description, OccupancyGridConfig grid = {},
                   InverseModelConfig model = {}, double footprint_free_radius_m = 0.0);

  void insert(const Pose2& pose, const SensorFrame& frame) override;
  /// One scan of the profile's lidar `lidar`, the robot at `robot_pose` at the scan's stamp.
  /// `knots`: (time s, robot pose in the frame of robot_pose) of the control steps that read
  /// the scan, oldest first; beam k (its time from the stamp, rate_hz and the beam count) is cast
  /// from the first knot at or after its time (empty: every beam from robot_pose). The footprint
  /// is cleared at robot_pose. A SLAM keyframe (estimation::KeyframeScan) goes in this way, at
  /// its corrected pose.
  void insert_lidar_scan(const Pose2& robot_pose, int lidar, const LidarScan& scan,
                         const std::vector<std::pair<double, Pose2>>& knots);
  /// Forgets every reading (the grid restarts unknown); the change is recorded.
  void clear();
  /// Adds `cells` (log-odds, hundredths) to the box of cells from (x0, y0), clamped, and records
  /// the change as readings do (a team's fused grid overlaid on the robot's own: agent/team_view).
  void add_log_odds(int x0, int y0, const Grid<std::int16_t>& cells);
  CellState state_at(Vec2 p) const override;
  double occupied_probability(Vec2 p) const override;
  CellStateGrid snapshot(const MapGeometry& window) const override;
  std::uint64_t version() const override { return log_.version(); }
  MapBox changed_since(std::uint64_t version) const override { return log_.since(version); }
  MapBox extent() const override;
  void occupancy(const MapGeometry& window, Grid<std::uint8_t>& out) const override;
  void assign_obstacle_points(const std::vector<Vec2>& points) override;
  std::unique_ptr<Map> clone() const override { return std::make_unique<OccupancyGridMap>(*this); }
  std::vector<Vec2> obstacle_points() const override;
  const char* kind() const override { return "occupancy_grid"; }

  double cell_m() const { return grid_.cell_m(); }
  const OccupancyGrid& grid() const { return grid_; }
  /// Every cell ever updated (global cell indices; empty before the first reading).
  const CellBox& known_box() const { return known_; }
  /// The belief over known_box() grown by `pad` cells, at the grid's own cells.
  CellStateGrid known_snapshot(int pad = 1) const;

 private:
  void add_footprint(const Pose2& pose);
  void commit();
  void record_dirty();

  OccupancyGrid grid_;
  RobotInverseModel model_;
  std::vector<LidarSpec> lidars_;
  InverseModelConfig model_config_;
  std::vector<Pose2> beam_poses_;
  double footprint_r_;
  ScanUpdate scan_;
  CellBox known_;
  MapChangeLog log_;
  mutable std::vector<int> columns_;  ///< occupancy(): the grid column of each window column
};

}  // namespace swarmmap::mapping

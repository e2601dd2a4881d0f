// From the brain's map to a route a follower can drive: the map's obstacle cells over a planning
// window (for the thesis point map, the workspace matrix of its own or the team's merged
// points), a costmap inflated by the robot radius, one
// planner query from the current estimate to the goal, then smoothing and waypoints in metres.
// The thesis mode (FACTS.md 1.6: 0.1 m cells, 4-connected Dijkstra, start shift, no inflation)
// is one setting of this; the default keeps the robot body clear of every mapped point.
//
// A RoutePlanner keeps its state warm from one replan to the next: the costmap
// (planning::IncrementalCostmap, on the lattice of planning cells anchored at the frame origin)
// is re-inflated only around the cells whose occupancy changed since the last plan, and the
// planner's grid and search buffers are rebuilt in place, so that a replan on a map of the same
// size allocates nothing but the route it returns. Its routes are those of a fresh plan: the
// window and the costmap over it are the same cell for cell (incremental_costmap_test), so is
// every route (scripts/check_identical.sh).
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "core/grid.hpp"
#include "core/vec2.hpp"
#include "mapping/map.hpp"
#include "mapping/workspace_matrix.hpp"
#include "planning/incremental_costmap.hpp"
#include "planning/path_smoothing.hpp"
#include "planning/planner.hpp"

namespace swarmmap::agent {

struct RoutePlanningConfig {
  /// Planning cell (m); the thesis used 0.1. 2.5 cm keeps the thesis robot (0.156 m) a free
  /// band through map 1's 0.28 m corridor after inflation by its radius plus half a cell.
  double cell_m = 0.025;
  planning::Algorithm algorithm = planning::Algorithm::AStar;
  planning::Connectivity connectivity = planning::Connectivity::Eight;
  bool thesis_start_shift = false;
  /// Robot radius to keep clear of obstacle cells (m); 0 = plan for a point (the thesis).
  /// Half a cell is added, since an obstacle point may lie anywhere in its cell.
  double robot_radius_m = 0.078;
  double inflation_radius_m = 0.25;  ///< decaying cost out to here (m)
  double cost_scaling = 10.0;        ///< Nav2 cost_scaling_factor (1/m)
  double cost_weight = 2.0;          ///< how much the decaying cost lengthens a step
  bool smooth = true;                ///< line-of-sight shortcutting on the inflated grid
  double margin_m = 0.3;             ///< grid extends this far beyond points, start, goal
  /// Plan through space the map knows as free first: cells the map does not know as Free
  /// (Map::snapshot) are blocked (not inflated; walls keep their inflation); only when that
  /// gives no exact route is the plan made with unknown as free (the default rule). For maps
  /// with free space (the occupancy grid); a map without it (the point map) always falls back.
  bool avoid_unknown = false;
};

/// The costmap inflation a route planner with `cfg` uses: lethal out to the robot radius plus
/// half a cell (so a cell centre in the band cannot hold the robot), decaying out to
/// cfg.inflation_radius_m.
planning::InflationParams route_inflation(const RoutePlanningConfig& cfg);

struct PlannedRoute {
  planning::PlanStatus status = planning::PlanStatus::NoPath;
  std::vector<Vec2> waypoints;  ///< metres, start (current position) first
  double length_m = 0.0;        ///< length of the waypoint polyline
  std::uint64_t expansions = 0;
  mapping::WorkspaceMatrix workspace;  ///< the 0/1 map planned on (before inflation)
  Grid<std::uint8_t> costmap;          ///< its inflated costmap
  planning::GridFrame frame;           ///< how its cells sit in the world
  std::vector<planning::Cell> cells;   ///< the planner's cell path
  bool start_moved = false;            ///< the start cell was inside the inflation: moved out
  /// avoid_unknown: the route keeps to known-free space;
  /// false when it fell back to unknown-as-free.
  bool known_free_only = false;
};

/// Plans again and again with one configuration, keeping the costmap, grid and planner warm.
/// Not copyable or movable (the planner points into its grid); hold it by pointer.
class RoutePlanner {
 public:
  explicit RoutePlanner(RoutePlanningConfig config);
  RoutePlanner(const RoutePlanner&) = delete;
  RoutePlanner& operator=(const RoutePlanner&) = delete;

  /// Plans from `from` to `to` (the map's frame) around the map's obstacles (Map::occupancy over
  /// a window covering the map's extent, the start and the goal, plus the margin) into `out`,
  /// every field set afresh, its buffers reused.
  void plan(const mapping::Map& map, Vec2 from, Vec2 to, PlannedRoute& out);
  /// The same around bare obstacle points (the frame of the points).
  void plan(const std::vector<Vec2>& obstacle_points, Vec2 from, Vec2 to, PlannedRoute& out);

  const RoutePlanningConfig& config() const { return cfg_; }
  /// The warm costmap (null before the first plan, and when planning for a point robot).
  const planning::IncrementalCostmap* costmap() const { return costmap_.get(); }
  int plans() const { return plans_; }

 private:
  template <typename Occupancy>
  void plan_over(const mapping::MapBox& extent, const Occupancy& occupancy,
                 const mapping::Map* known, Vec2 from, Vec2 to, PlannedRoute& out);
  // One query on the grid built from `blocked` and out.costmap.
  void solve_on(const Grid<std::uint8_t>& blocked, Vec2 from, Vec2 to, PlannedRoute& out);
  std::optional<planning::Cell> nearest_free(planning::Cell c);

  RoutePlanningConfig cfg_;
  std::unique_ptr<planning::IncrementalCostmap> costmap_;
  Grid<std::uint8_t> not_free_;  ///< avoid_unknown: cells not known free
  planning::GridMap grid_;
  planning::Planner planner_{grid_};
  std::vector<std::uint8_t> seen_;
  std::vector<planning::Cell> queue_;
  int plans_ = 0;
};

/// One-shot forms (a RoutePlanner used once).
/// Plans from `from` to `to` (the map's frame) around the map's obstacles (Map::occupancy over
/// a window covering the map's extent, the start and the goal, plus the margin).
PlannedRoute plan_route(const mapping::Map& map, Vec2 from, Vec2 to,
                        const RoutePlanningConfig& config);
/// The same around bare obstacle points (the frame of the points).
PlannedRoute plan_route(const std::vector<Vec2>& obstacle_points, Vec2 from, Vec2 to,
                        const RoutePlanningConfig& config);

}  // namespace swarmmap::agent

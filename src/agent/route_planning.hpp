// From the brain's map to a route a follower can drive: the map's obstacle cells over a planning
// window (for the thesis point map, the workspace matrix of its own or the team's merged
// points), a costmap inflated by the robot radius, one
// planner query from the current estimate to the goal, then smoothing and waypoints in metres.
// The thesis mode (FACTS.md 1.6: 0.1 m cells, 4-connected Dijkstra, start shift, no inflation)
// is one setting of this; the default keeps the robot body clear of every mapped point.
#pragma once

#include <vector>

#include "core/grid.hpp"
#include "core/vec2.hpp"
#include "mapping/map.hpp"
#include "mapping/workspace_matrix.hpp"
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
};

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
};

/// Plans from `from` to `to` (the map's frame) around the map's obstacles (Map::occupancy over
/// a window covering the map's extent, the start and the goal, plus the margin).
PlannedRoute plan_route(const mapping::Map& map, Vec2 from, Vec2 to,
                        const RoutePlanningConfig& config);
/// The same around bare obstacle points (the frame of the points).
PlannedRoute plan_route(const std::vector<Vec2>& obstacle_points, Vec2 from, Vec2 to,
                        const RoutePlanningConfig& config);

}  // namespace swarmmap::agent

// A planned route on its grid, as the thesis draws it (figures 91 and 92): a 2D top view with
// obstacle cells black and the route green when it reaches the goal, red when it is the partial
// route to the closest reachable cell; and a 3D isometric view with obstacles as boxes, one
// cell tall, the route on the floor. Metres on the axes (cells x resolution).
#pragma once

#include <string>
#include <vector>

#include "core/grid.hpp"
#include "planning/path_smoothing.hpp"
#include "planning/plan_types.hpp"
#include "report/figure.hpp"

namespace swarmmap::report {

/// The colour of the inflated zone (cells free in the map but within the robot's radius of an
/// obstacle, so the planner treats them as blocked): apart from obstacles, route and markers.
inline constexpr Color kInflatedColor{0.78, 0.66, 0.90};

struct RouteView {
  const Grid<std::uint8_t>* occupancy = nullptr;  ///< nonzero = obstacle, in frame's rows
  /// Nonzero = free but blocked by the inflation (plan --inflate), same size and rows as
  /// occupancy; null: none drawn.
  const Grid<std::uint8_t>* inflated = nullptr;
  double inflate_m = 0.0;            ///< the inflation radius (m), for the legend
  planning::GridFrame frame;         ///< how cells sit in the world
  std::vector<planning::Cell> path;  ///< vertices through cell centres
  planning::Cell start, goal;
  bool reached = true;  ///< green route when true (Exact), red otherwise
  std::string title = "Route";
  std::string subtitle;  ///< e.g. "astar  length 28.63 m  1234 expansions"
  int width_px = 900;
  int height_px = 900;
};

/// The 2D view drawn into fig (which sets its axes: the grid's extent in the world frame, m).
void draw_route(Figure& fig, const RouteView& view);
/// The 2D view, written atomically as a PNG.
void render_route_png(const RouteView& view, const std::string& path);
/// The isometric 3D view, written atomically as a PNG.
void render_route_3d_png(const RouteView& view, const std::string& path);

}  // namespace swarmmap::report

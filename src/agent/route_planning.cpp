#include "agent/route_planning.hpp"

#include <algorithm>
#include <cmath>
#include <deque>

#include "mapping/point_map.hpp"
#include "planning/costmap.hpp"

namespace swarmmap::agent {

namespace {
// The free cell nearest to c by breadth-first search over blocked cells (4-connected).
std::optional<planning::Cell> nearest_free(const planning::GridMap& map, planning::Cell c) {
  if (map.passable(c)) return c;
  std::vector<std::uint8_t> seen(static_cast<std::size_t>(map.width()) * map.height(), 0);
  std::deque<planning::Cell> q;
  if (!map.in_bounds(c)) return std::nullopt;
  q.push_back(c);
  seen[static_cast<std::size_t>(c.y) * map.width() + c.x] = 1;
  while (!q.empty()) {
    const planning::Cell u = q.front();
    q.pop_front();
    if (map.passable(u)) return u;
    for (const planning::Cell d : {planning::Cell{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
      const planning::Cell v{u.x + d.x, u.y + d.y};
      if (!map.in_bounds(v)) continue;
      auto& s = seen[static_cast<std::size_t>(v.y) * map.width() + v.x];
      if (s) continue;
      s = 1;
      q.push_back(v);
    }
  }
  return std::nullopt;
}

// Plans over the obstacles that `occupancy` puts into a window covering `extent`, the start and
// the goal.
template <typename Occupancy>
PlannedRoute plan_over(const mapping::MapBox& extent, const Occupancy& occupancy, Vec2 from,
                       Vec2 to, const RoutePlanningConfig& cfg) {
  PlannedRoute out;
  // The grid covers the obstacles, the start and the goal, plus a margin.
  Vec2 lo = from, hi = from;
  auto grow = [&](Vec2 p) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
  };
  grow(to);
  if (!extent.empty()) {
    grow(extent.min);
    grow(extent.max);
  }
  const Vec2 origin{std::floor((lo.x - cfg.margin_m) / cfg.cell_m) * cfg.cell_m,
                    std::floor((lo.y - cfg.margin_m) / cfg.cell_m) * cfg.cell_m};
  const int w = static_cast<int>(std::ceil((hi.x + cfg.margin_m - origin.x) / cfg.cell_m));
  const int h = static_cast<int>(std::ceil((hi.y + cfg.margin_m - origin.y) / cfg.cell_m));
  const mapping::MapGeometry window{origin, cfg.cell_m, std::max(w, 1), std::max(h, 1)};
  out.workspace.cell_m = cfg.cell_m;
  out.workspace.origin = origin;
  occupancy(window, out.workspace.cells);
  out.frame = {origin, cfg.cell_m, out.workspace.cells.height(), false};

  planning::GridMap map;
  if (cfg.robot_radius_m > 0) {
    planning::InflationParams ip;
    ip.cell_size_m = cfg.cell_m;
    ip.inscribed_radius_m = cfg.robot_radius_m + cfg.cell_m / 2;
    ip.inflation_radius_m = std::max(cfg.inflation_radius_m, ip.inscribed_radius_m);
    ip.cost_scaling_factor = cfg.cost_scaling;
    out.costmap = planning::inflate(out.workspace.cells, ip);
    map = planning::GridMap(out.workspace.cells, out.costmap, cfg.cost_weight, cfg.cell_m);
  } else {
    out.costmap = out.workspace.cells;
    map = planning::GridMap(out.workspace.cells, cfg.cell_m);
  }

  planning::PlanProblem prob;
  prob.algorithm = cfg.algorithm;
  prob.query.connectivity = cfg.connectivity;
  prob.query.thesis_start_shift = cfg.thesis_start_shift;
  prob.query.timed = false;  // a robot replanning has no use for the planner's own timing
  const planning::Cell start = planning::world_to_cell(from, out.frame);
  planning::Cell start_used = start;
  if (!cfg.thesis_start_shift) {
    // A robot standing within the inflation (it brushed a wall) plans from the nearest free cell.
    if (auto f = nearest_free(map, start)) {
      out.start_moved = !(*f == start);
      start_used = *f;
    }
  }
  prob.query.start = start_used;
  prob.query.goal = planning::world_to_cell(to, out.frame);
  planning::Planner planner(map);
  const planning::PlanResult r = planner.solve(prob);
  out.status = r.status;
  out.expansions = r.stats.expansions;
  out.cells = r.path;
  if (r.path.empty()) return out;
  std::vector<planning::Cell> cells = r.path;
  if (cfg.smooth) {
    // Shortcut on the map whose blocked cells include the inscribed ones (never cut an
    // inflated cell).
    cells = planning::shortcut_path(map, cells);
  }
  out.waypoints = planning::to_waypoints(cells, out.frame);
  // The first waypoint is the robot's own position; an Exact route ends exactly at the goal.
  out.waypoints.front() = from;
  if (r.status == planning::PlanStatus::Exact) out.waypoints.back() = to;
  for (std::size_t i = 1; i < out.waypoints.size(); ++i)
    out.length_m += distance(out.waypoints[i - 1], out.waypoints[i]);
  return out;
}
}  // namespace

PlannedRoute plan_route(const mapping::Map& map, Vec2 from, Vec2 to,
                        const RoutePlanningConfig& cfg) {
  return plan_over(
      map.extent(),
      [&](const mapping::MapGeometry& g, Grid<std::uint8_t>& out) { map.occupancy(g, out); }, from,
      to, cfg);
}

PlannedRoute plan_route(const std::vector<Vec2>& points, Vec2 from, Vec2 to,
                        const RoutePlanningConfig& cfg) {
  mapping::MapBox extent;
  for (const Vec2& p : points) extent.add(p);
  return plan_over(
      extent,
      [&](const mapping::MapGeometry& g, Grid<std::uint8_t>& out) {
        mapping::point_occupancy(points, g, out);
      },
      from, to, cfg);
}

}  // namespace swarmmap::agent

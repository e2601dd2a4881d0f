#include "agent/route_planning.hpp"

#include <algorithm>
#include <cmath>

#include "mapping/point_map.hpp"
#include "planning/costmap.hpp"

namespace swarmmap::agent {

RoutePlanner::RoutePlanner(RoutePlanningConfig config) : cfg_(config) {}

// The free cell nearest to c by breadth-first search over blocked cells (4-connected).
std::optional<planning::Cell> RoutePlanner::nearest_free(planning::Cell c) {
  const planning::GridMap& map = grid_;
  if (map.passable(c)) return c;
  if (!map.in_bounds(c)) return std::nullopt;
  seen_.assign(static_cast<std::size_t>(map.width()) * map.height(), 0);
  queue_.clear();
  queue_.push_back(c);
  seen_[static_cast<std::size_t>(c.y) * map.width() + c.x] = 1;
  for (std::size_t head = 0; head < queue_.size(); ++head) {
    const planning::Cell u = queue_[head];
    if (map.passable(u)) return u;
    for (const planning::Cell d : {planning::Cell{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
      const planning::Cell v{u.x + d.x, u.y + d.y};
      if (!map.in_bounds(v)) continue;
      auto& s = seen_[static_cast<std::size_t>(v.y) * map.width() + v.x];
      if (s) continue;
      s = 1;
      queue_.push_back(v);
    }
  }
  return std::nullopt;
}

planning::InflationParams route_inflation(const RoutePlanningConfig& cfg) {
  planning::InflationParams ip;
  ip.cell_size_m = cfg.cell_m;
  ip.inscribed_radius_m = cfg.robot_radius_m + cfg.cell_m / 2;
  ip.inflation_radius_m = std::max(cfg.inflation_radius_m, ip.inscribed_radius_m);
  ip.cost_scaling_factor = cfg.cost_scaling;
  return ip;
}

// Plans over the obstacles that `occupancy` puts into a window covering `extent`, the start and
// the goal; with avoid_unknown and a map (`known`), first over everything not known as free.
template <typename Occupancy>
void RoutePlanner::plan_over(const mapping::MapBox& extent, const Occupancy& occupancy,
                             const mapping::Map* known, Vec2 from, Vec2 to, PlannedRoute& out) {
  ++plans_;
  const RoutePlanningConfig& cfg = cfg_;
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
  // The window's corner is a whole number of cells from the frame origin: its cells are cells of
  // one lattice from plan to plan, which the warm costmap is kept on.
  const double kx = std::floor((lo.x - cfg.margin_m) / cfg.cell_m);
  const double ky = std::floor((lo.y - cfg.margin_m) / cfg.cell_m);
  const Vec2 origin{kx * cfg.cell_m, ky * cfg.cell_m};
  const int w = static_cast<int>(std::ceil((hi.x + cfg.margin_m - origin.x) / cfg.cell_m));
  const int h = static_cast<int>(std::ceil((hi.y + cfg.margin_m - origin.y) / cfg.cell_m));
  const mapping::MapGeometry window{origin, cfg.cell_m, std::max(w, 1), std::max(h, 1)};
  out.workspace.cell_m = cfg.cell_m;
  out.workspace.origin = origin;
  out.workspace.dropped_points = 0;
  occupancy(window, out.workspace.cells);
  out.frame = {origin, cfg.cell_m, out.workspace.cells.height(), false};
  const int ix = static_cast<int>(kx), iy = static_cast<int>(ky);

  if (cfg.robot_radius_m > 0) {
    if (!costmap_) costmap_ = std::make_unique<planning::IncrementalCostmap>(route_inflation(cfg_));
    costmap_->update(ix, iy, out.workspace.cells);
    costmap_->window_costs(out.costmap);
  } else {
    out.costmap = out.workspace.cells;
  }
  if (cfg.avoid_unknown && known) {
    // Cells not known free are blocked (not inflated: a corridor the robot drove through stays
    // open even where the sensors left its edges unknown); walls keep their inflation.
    const mapping::CellStateGrid snap = known->snapshot(window);
    if (not_free_.width() != window.width || not_free_.height() != window.height)
      not_free_.assign(window.width, window.height, 0);
    for (std::size_t i = 0; i < not_free_.size(); ++i)
      not_free_[i] = snap.cells[i] != mapping::CellState::Free || out.workspace.cells[i] ? 1 : 0;
    solve_on(not_free_, from, to, out);
    out.known_free_only = true;
    if (out.status == planning::PlanStatus::Exact) return;
  }
  solve_on(out.workspace.cells, from, to, out);
  out.known_free_only = false;
}

void RoutePlanner::solve_on(const Grid<std::uint8_t>& blocked, Vec2 from, Vec2 to,
                            PlannedRoute& out) {
  const RoutePlanningConfig& cfg = cfg_;
  out.status = planning::PlanStatus::NoPath;
  out.waypoints.clear();
  out.length_m = 0.0;
  out.expansions = 0;
  out.cells.clear();
  out.start_moved = false;
  if (cfg.robot_radius_m > 0)
    grid_.assign(blocked, out.costmap, cfg.cost_weight, cfg.cell_m);
  else
    grid_.assign(blocked, cfg.cell_m);
  planner_.map_changed();

  planning::PlanProblem prob;
  prob.algorithm = cfg.algorithm;
  prob.query.connectivity = cfg.connectivity;
  prob.query.thesis_start_shift = cfg.thesis_start_shift;
  prob.query.timed = false;  // a robot replanning has no use for the planner's own timing
  const planning::Cell start = planning::world_to_cell(from, out.frame);
  planning::Cell start_used = start;
  if (!cfg.thesis_start_shift) {
    // A robot standing within the inflation (it brushed a wall) plans from the nearest free cell.
    if (auto f = nearest_free(start)) {
      out.start_moved = !(*f == start);
      start_used = *f;
    }
  }
  prob.query.start = start_used;
  prob.query.goal = planning::world_to_cell(to, out.frame);
  const planning::PlanResult r = planner_.solve(prob);
  out.status = r.status;
  out.expansions = r.stats.expansions;
  out.cells = r.path;
  if (r.path.empty()) return;
  std::vector<planning::Cell> cells = r.path;
  if (cfg.smooth) {
    // Shortcut on the map whose blocked cells include the inscribed ones (never cut an
    // inflated cell).
    cells = planning::shortcut_path(grid_, cells);
  }
  out.waypoints = planning::to_waypoints(cells, out.frame);
  // The first waypoint is the robot's own position; an Exact route ends exactly at the goal.
  out.waypoints.front() = from;
  if (r.status == planning::PlanStatus::Exact) out.waypoints.back() = to;
  for (std::size_t i = 1; i < out.waypoints.size(); ++i)
    out.length_m += distance(out.waypoints[i - 1], out.waypoints[i]);
}

void RoutePlanner::plan(const mapping::Map& map, Vec2 from, Vec2 to, PlannedRoute& out) {
  plan_over(
      map.extent(),
      [&](const mapping::MapGeometry& g, Grid<std::uint8_t>& cells) { map.occupancy(g, cells); },
      &map, from, to, out);
}

void RoutePlanner::plan(const std::vector<Vec2>& points, Vec2 from, Vec2 to, PlannedRoute& out) {
  mapping::MapBox extent;
  for (const Vec2& p : points) extent.add(p);
  plan_over(
      extent,
      [&](const mapping::MapGeometry& g, Grid<std::uint8_t>& cells) {
        mapping::point_occupancy(points, g, cells);
      },
      nullptr, from, to, out);
}

PlannedRoute plan_route(const mapping::Map& map, Vec2 from, Vec2 to,
                        const RoutePlanningConfig& cfg) {
  RoutePlanner planner(cfg);
  PlannedRoute out;
  planner.plan(map, from, to, out);
  return out;
}

PlannedRoute plan_route(const std::vector<Vec2>& points, Vec2 from, Vec2 to,
                        const RoutePlanningConfig& cfg) {
  RoutePlanner planner(cfg);
  PlannedRoute out;
  planner.plan(points, from, to, out);
  return out;
}

}  // namespace swarmmap::agent

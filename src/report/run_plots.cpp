#include "report/run_plots.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "report/figure.hpp"
#include "world/footprint.hpp"

namespace swarmmap::report {

AxesSpec world_axes(const world::World& w) {
  const world::Bounds b = w.bounds();
  AxesSpec a;
  a.x_min = b.min.x - 0.05;
  a.y_min = b.min.y - 0.05;
  a.x_max = b.max.x + 0.05;
  a.y_max = b.max.y + 0.05;
  return a;  // "x (m)", "y (m)": the world frame, as `world` and `plan` draw it
}

void draw_world_faint(Figure& fig, const world::World& w) {
  const Color wall = colors::gray.with_alpha(0.55), box = colors::box.with_alpha(0.35);
  auto corners = [](const auto& o) {
    const auto c = o.corners();
    return std::vector<Vec2>(c.begin(), c.end());
  };
  if (w.arena)
    for (const auto& a : world::arena_walls(*w.arena)) fig.polygon(corners(a), wall, wall, 0.5);
  for (const auto& o : w.walls) fig.polygon(corners(o), wall, wall, 0.5);
  for (const auto& o : w.boxes) fig.polygon(corners(o), box, box, 0.5);
  for (const auto& p : w.polygons) fig.polygon(p.vertices, box, box, 0.5);
  for (const auto& d : w.discs) fig.circle(d.center, d.radius, box, box, 0.5);
}

void draw_trajectory(Figure& fig, const world::World& w,
                     const std::vector<eval::TrajectorySample>& samples, int robot,
                     const std::string& robot_name) {
  fig.set_title(fmt::format("Trajectory of {}: dead-reckoning estimate and GPS", robot_name));
  fig.set_axes(world_axes(w));
  draw_world_faint(fig, w);
  std::vector<Vec2> est, gps;
  for (const auto& s : samples) {
    if (s.robot != robot) continue;
    est.push_back(s.estimate.position);
    if (s.gps) gps.push_back(*s.gps);
  }
  fig.polyline(gps, colors::orange, 2.5);
  fig.polyline(est, colors::blue, 1.2);
  if (!est.empty()) {
    fig.markers({est.front()}, colors::green, 5);
    fig.markers({est.back()}, colors::red, 5);
  }
  fig.legend("GPS (truth)", colors::orange);
  fig.legend("estimate", colors::blue);
  fig.legend("start", colors::green, LegendKind::Marker);
  fig.legend("end (estimate)", colors::red, LegendKind::Marker);
}

void plot_trajectory(const world::World& w, const std::vector<eval::TrajectorySample>& samples,
                     int robot, const std::string& robot_name, const std::string& path) {
  Figure fig(900, 900);
  draw_trajectory(fig, w, samples, robot, robot_name);
  fig.write_png(path);
}

void plot_node_errors(const eval::RobotMetrics& r, const std::string& path) {
  Figure fig(1000, 600);
  fig.set_title(fmt::format("Accumulated error at each node: {}", r.name));
  fig.subtitle(fmt::format("max thesis error {:.3f} %   max position error {:.3f} m   nodes {}",
                           r.thesis_error_pct_max, r.position_error_m_max, r.nodes));
  double ymax = 0.0;
  std::vector<Vec2> thesis, pos_cm;
  for (const auto& n : r.node_series) {
    if (n.thesis_error_pct) {
      thesis.push_back({static_cast<double>(n.node), *n.thesis_error_pct});
      ymax = std::max(ymax, *n.thesis_error_pct);
    }
    pos_cm.push_back({static_cast<double>(n.node), n.position_error_m * 100.0});
    ymax = std::max(ymax, n.position_error_m * 100.0);
  }
  AxesSpec a;
  a.x_min = 0;
  a.x_max = std::max<double>(
      1.0, static_cast<double>(r.node_series.empty() ? 1 : r.node_series.back().node));
  a.y_min = 0;
  a.y_max = ymax > 0 ? ymax * 1.08 : 1.0;
  a.x_label = "node (stop between straight segments)";
  a.y_label = "error (% / cm)";
  a.equal_aspect = false;
  fig.set_axes(a);
  fig.polyline(pos_cm, colors::orange, 1.5);
  fig.polyline(thesis, colors::blue, 1.5);
  if (thesis.size() < 200) fig.markers(thesis, colors::blue, 2.5);
  fig.legend("thesis accumulated error (%)", colors::blue);
  fig.legend("position error (cm)", colors::orange);
  fig.write_png(path);
}

void plot_obstacle_points(const world::World& w, const std::vector<Vec2>& points,
                          const std::string& robot_name, const std::string& path) {
  Figure fig(900, 900);
  fig.set_title(fmt::format("Obstacle points of {} ({} points)", robot_name, points.size()));
  fig.set_axes(world_axes(w));
  draw_world_faint(fig, w);
  fig.markers(points, colors::black, 1.2);
  fig.legend("obstacle point (estimate)", colors::black, LegendKind::Marker);
  fig.legend("true walls", colors::gray, LegendKind::Patch);
  fig.write_png(path);
}

void plot_workspace(const mapping::WorkspaceMatrix& ws, const std::string& title,
                    const std::string& path) {
  Figure fig(900, 900);
  const int occupied =
      static_cast<int>(std::count(ws.cells.cells().begin(), ws.cells.cells().end(), 1));
  fig.set_title(title);
  fig.subtitle(fmt::format("{} x {} cells of {:g} m, {} obstacle cells, origin ({:.2f}, {:.2f}) m",
                           ws.cells.width(), ws.cells.height(), ws.cell_m, occupied, ws.origin.x,
                           ws.origin.y));
  AxesSpec a;
  a.x_min = 0;
  a.y_min = 0;
  a.x_max = std::max(1, ws.cells.width());
  a.y_max = std::max(1, ws.cells.height());
  a.x_label = "x (cells)";
  a.y_label = "y (cells)";
  fig.set_axes(a);
  fig.cells(ws.cells, {0, 0}, 1.0, colors::black);
  fig.legend("obstacle (1)", colors::black, LegendKind::Patch);
  fig.write_png(path);
}

}  // namespace swarmmap::report

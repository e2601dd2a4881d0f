#include "report/world_view.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "world/footprint.hpp"

namespace swarmmap::report {

void draw_world(Figure& fig, const world::World& w, const WorldViewOptions& opt) {
  const world::Bounds b = w.bounds();
  const double margin = std::max(0.02 * std::max(b.width(), b.height()), 0.05);
  AxesSpec axes;
  axes.x_min = b.min.x - margin;
  axes.x_max = b.max.x + margin;
  axes.y_min = b.min.y - margin;
  axes.y_max = b.max.y + margin;
  fig.set_title(w.name.empty() ? "world" : w.name);
  fig.set_axes(axes);

  for (std::size_t i = 0; i < w.sections.size(); ++i) {
    const Color c = colors::categorical(static_cast<int>(i));
    fig.polygon(w.sections[i].polygon, c.with_alpha(0.12), c.with_alpha(0.6), 1.0);
  }
  if (w.arena)
    for (const auto& a : world::arena_walls(*w.arena)) {
      const auto c = a.corners();
      fig.polygon({c.begin(), c.end()}, colors::wall, colors::wall, 0.5);
    }
  const bool grid_only = w.source_grid && w.walls.empty();
  if (grid_only) {
    fig.cells(w.source_grid->occupied, w.source_grid->origin, w.source_grid->resolution_m,
              colors::wall);
  } else {
    for (const auto& o : w.boxes) {
      const auto c = o.corners();
      fig.polygon({c.begin(), c.end()}, colors::box, colors::black, 0.8);
    }
  }
  for (const auto& o : w.walls) {
    const auto c = o.corners();
    fig.polygon({c.begin(), c.end()}, colors::wall, colors::wall, 0.5);
  }
  for (const auto& p : w.polygons) fig.polygon(p.vertices, colors::box, colors::black, 0.8);
  for (const auto& d : w.discs) fig.circle(d.center, d.radius, colors::box, colors::black, 0.8);
  for (const auto& g : w.goals) {
    fig.circle(g.center, g.radius, colors::green.with_alpha(0.18), colors::green, 1.5);
    fig.text(g.center, g.name, colors::green, 12.0);
  }
  for (std::size_t i = 0; i < w.sections.size(); ++i)
    fig.text(w.sections[i].centroid(), w.sections[i].name, colors::black, 16.0);
  const double arrow = std::max(0.03 * std::max(b.width(), b.height()), 0.1);
  for (std::size_t i = 0; i < w.starts.size(); ++i) {
    const Color c = colors::categorical(static_cast<int>(i) + 3);
    for (const auto& p : w.starts[i].poses) fig.pose_arrow(p, arrow, c, 2.0);
    fig.legend("start " + w.starts[i].name, c, LegendKind::Marker);
  }
  for (const auto& r : w.robots) {
    fig.circle(r.pose.position, r.description.body_radius_m, colors::blue.with_alpha(0.25),
               colors::blue, 1.2);
    if (!opt.sensor_rays) continue;
    // Directions only (to 4 body radii): the true rays stop at obstacles, which only the
    // simulator's ray caster knows.
    const double len = 4 * r.description.body_radius_m;
    for (const auto& s : r.description.distance_sensors) {
      const Pose2 m = r.pose.compose(s.mount);
      fig.polyline({m.position, m.transform({std::min(s.max_range_m(), len), 0.0})}, colors::red,
                   1.2);
    }
  }
  if (!w.walls.empty() || w.arena) fig.legend("walls", colors::wall, LegendKind::Patch);
  if (!w.boxes.empty() && !grid_only) fig.legend("boxes", colors::box, LegendKind::Patch);
  if (!w.goals.empty()) fig.legend("goals", colors::green, LegendKind::Patch);
  if (!w.robots.empty()) fig.legend("robots", colors::blue, LegendKind::Patch);
}

void render_world_png(const world::World& w, const std::string& path, const WorldViewOptions& opt) {
  Figure fig(opt.width_px, opt.height_px);
  draw_world(fig, w, opt);
  fig.write_png(path);
}

}  // namespace swarmmap::report

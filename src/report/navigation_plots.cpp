#include "report/navigation_plots.hpp"

#include <fmt/format.h>

#include <cmath>

#include "report/figure.hpp"
#include "report/run_plots.hpp"

namespace swarmmap::report {

namespace {

std::vector<Vec2> shifted(const std::vector<Vec2>& pts, Vec2 corner) {
  std::vector<Vec2> out;
  out.reserve(pts.size());
  for (const Vec2& p : pts) out.push_back(p - corner);
  return out;
}

void draw_goal(Figure& fig, const GoalDiscView& g, Vec2 corner) {
  // Gold: apart from the robots' categorical hues and the red/green end markers.
  const Color gold{0.86, 0.68, 0.10};
  fig.circle(g.center - corner, g.radius_m, gold.with_alpha(0.2), gold, 2.0);
  fig.legend(fmt::format("goal (r = {:.2f} m)", g.radius_m), gold, LegendKind::Patch);
}

void draw_robot(Figure& fig, const RobotNavigationView& r, Vec2 corner, Color c, bool label) {
  if (!r.first_route.empty()) fig.polyline(shifted(r.first_route, corner), c, 2.5, true);
  if (!r.last_route.empty() && r.last_route != r.first_route)
    fig.polyline(shifted(r.last_route, corner), c.with_alpha(0.6), 1.5, true);
  if (!r.driven.empty()) {
    fig.polyline(shifted(r.driven, corner), c, 1.8);
    fig.circle(r.driven.front() - corner, 0.03, c, colors::black, 1.0);
    fig.circle(r.driven.back() - corner, 0.03, r.reached ? colors::green : colors::red,
               colors::black, 1.0);
  }
  if (label && !r.driven.empty())
    fig.text(r.driven.front() - corner + Vec2{0.0, -0.12}, r.name, c, 13.0);
}

// The faint world, the map's points and the goal disc, in arena coordinates.
void draw_map(Figure& fig, const world::World& w, Vec2 corner, const std::vector<Vec2>& points,
              const GoalDiscView& goal) {
  fig.set_axes(arena_axes(w, corner));
  draw_world_faint(fig, w, corner);
  fig.markers(shifted(points, corner), colors::black, 1.0);
  draw_goal(fig, goal, corner);
}

}  // namespace

void plot_robot_navigation(const world::World& w, Vec2 corner, const std::vector<Vec2>& map_points,
                           const RobotNavigationView& r, const GoalDiscView& goal,
                           const std::string& path) {
  Figure fig(900, 900);
  fig.set_title(fmt::format("Route of {}: {}", r.name, r.reached ? "goal reached" : r.end_reason));
  fig.subtitle(fmt::format("map of {} points; dashed: planned route, solid: driven (truth)",
                           map_points.size()));
  draw_map(fig, w, corner, map_points, goal);
  const Color c = colors::blue;
  draw_robot(fig, r, corner, c, false);
  fig.legend("map point (estimate)", colors::black, LegendKind::Marker);
  fig.legend("planned route", c, LegendKind::Line);
  fig.legend("driven path (truth)", c, LegendKind::Line);
  fig.legend(r.reached ? "end: inside the goal" : "end: not inside the goal",
             r.reached ? colors::green : colors::red, LegendKind::Marker);
  fig.write_png(path);
}

void plot_team_navigation(const world::World& w, Vec2 corner, const std::vector<Vec2>& merged,
                          const std::vector<RobotNavigationView>& robots, const GoalDiscView& goal,
                          const std::string& path) {
  Figure fig(900, 900);
  int reached = 0;
  for (const auto& r : robots) reached += r.reached;
  fig.set_title(fmt::format("Team: merged map, routes to the goal ({} of {} reached)", reached,
                            robots.size()));
  fig.subtitle(fmt::format("{} merged points; dashed: planned routes, solid: driven (truth)",
                           merged.size()));
  draw_map(fig, w, corner, merged, goal);
  fig.legend("merged map point", colors::black, LegendKind::Marker);
  for (std::size_t i = 0; i < robots.size(); ++i) {
    const Color c = colors::categorical(static_cast<int>(i));
    draw_robot(fig, robots[i], corner, c, true);
    fig.legend(
        fmt::format("{}: {}", robots[i].name, robots[i].reached ? "reached" : robots[i].end_reason),
        c, LegendKind::Line);
  }
  fig.write_png(path);
}

}  // namespace swarmmap::report

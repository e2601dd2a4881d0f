#include "report/navigation_plots.hpp"

#include <fmt/format.h>

#include <cmath>

#include "report/figure.hpp"
#include "report/run_plots.hpp"

namespace swarmmap::report {

namespace {

void draw_goal(Figure& fig, const GoalDiscView& g) {
  // Gold: apart from the robots' categorical hues and the red/green end markers.
  const Color gold{0.86, 0.68, 0.10};
  fig.circle(g.center, g.radius_m, gold.with_alpha(0.2), gold, 2.0);
  fig.legend(fmt::format("goal (r = {:.2f} m)", g.radius_m), gold, LegendKind::Patch);
}

void draw_robot(Figure& fig, const RobotNavigationView& r, Color c, bool label) {
  if (!r.first_route.empty()) fig.polyline(r.first_route, c, 2.5, true);
  if (!r.last_route.empty() && r.last_route != r.first_route)
    fig.polyline(r.last_route, c.with_alpha(0.6), 1.5, true);
  if (!r.driven.empty()) {
    fig.polyline(r.driven, c, 1.8);
    fig.circle(r.driven.front(), 0.03, c, colors::black, 1.0);
    fig.circle(r.driven.back(), 0.03, r.reached ? colors::green : colors::red, colors::black, 1.0);
  }
  if (label && !r.driven.empty()) fig.text(r.driven.front() + Vec2{0.0, -0.12}, r.name, c, 13.0);
}

// The faint world, the map's points and the goal disc, in the world frame.
void draw_map(Figure& fig, const world::World& w, const std::vector<Vec2>& points,
              const GoalDiscView& goal) {
  fig.set_axes(world_axes(w));
  draw_world_faint(fig, w);
  fig.markers(points, colors::black, 1.0);
  draw_goal(fig, goal);
}

}  // namespace

void plot_robot_navigation(const world::World& w, const std::vector<Vec2>& map_points,
                           const RobotNavigationView& r, const GoalDiscView& goal,
                           const std::string& path) {
  Figure fig(900, 900);
  fig.set_title(fmt::format("Route of {}: {}", r.name, r.reached ? "goal reached" : r.end_reason));
  fig.subtitle(fmt::format("map of {} points; dashed: planned route, solid: driven (truth)",
                           map_points.size()));
  draw_map(fig, w, map_points, goal);
  const Color c = colors::blue;
  draw_robot(fig, r, c, false);
  fig.legend("map point (estimate)", colors::black, LegendKind::Marker);
  fig.legend("planned route", c, LegendKind::Line);
  fig.legend("driven path (truth)", c, LegendKind::Line);
  fig.legend(r.reached ? "end: inside the goal" : "end: not inside the goal",
             r.reached ? colors::green : colors::red, LegendKind::Marker);
  fig.write_png(path);
}

void plot_team_navigation(const world::World& w, const std::vector<Vec2>& merged,
                          const std::vector<RobotNavigationView>& robots, const GoalDiscView& goal,
                          const std::string& path) {
  Figure fig(900, 900);
  int reached = 0;
  for (const auto& r : robots) reached += r.reached;
  fig.set_title(fmt::format("Team: merged map, routes to the goal ({} of {} reached)", reached,
                            robots.size()));
  fig.subtitle(fmt::format("{} merged points; dashed: planned routes, solid: driven (truth)",
                           merged.size()));
  draw_map(fig, w, merged, goal);
  fig.legend("merged map point", colors::black, LegendKind::Marker);
  for (std::size_t i = 0; i < robots.size(); ++i) {
    const Color c = colors::categorical(static_cast<int>(i));
    draw_robot(fig, robots[i], c, true);
    fig.legend(
        fmt::format("{}: {}", robots[i].name, robots[i].reached ? "reached" : robots[i].end_reason),
        c, LegendKind::Line);
  }
  fig.write_png(path);
}

}  // namespace swarmmap::report

#include "runner/run_report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>

#include "core/atomic_file.hpp"
#include "core/config.hpp"
#include "report/coverage_plot.hpp"
#include "report/estimate_plot.hpp"
#include "report/html_report.hpp"
#include "report/map_error_plot.hpp"
#include "report/run_plots.hpp"

namespace swarmmap::runner {

namespace fs = std::filesystem;

namespace {

// The team figures of a dsct run (docs/team.md, "Report figures").
void write_team_figures(const std::string& out_dir, const Scenario& s, const eval::Recorder& rec,
                        const eval::RunMetrics& metrics, const MapRunArtifacts& maps,
                        report::HtmlReport& page) {
  const fs::path dir = fs::path(out_dir) / "plots";
  if (maps.team_areas && maps.team_areas->map.geometry.width > 0) {
    const report::TeamAreaMap& a = *maps.team_areas;
    const report::TeamAreaCounts n = report::count_areas(a);
    std::string csv = "robot,cells\n";
    std::string says;
    for (std::size_t r = 0; r < a.robots.size(); ++r) {
      csv += fmt::format("{},{}\n", a.robots[r], n.cells[r]);
      says += fmt::format("{}{} {}", r ? ", " : "", a.robots[r], n.cells[r]);
    }
    csv += fmt::format("explored,{}\n", n.explored);
    write_file_atomic((dir / "team_areas.csv").string(), csv);
    report::plot_team_areas(a, fmt::format("Each robot's area: {}", s.name),
                            (dir / "team_areas.png").string());
    page.images.push_back(
        {"plots/team_areas.png",
         fmt::format("team: the merged map, each known cell in the colour of the robot that "
                     "explored it first ({} of {} cells; team_areas.csv)",
                     says, n.explored)});
  }
  std::vector<std::string> names;
  for (const ScenarioRobot& r : s.robots) names.push_back(r.name);
  const report::TeamTopology topo = report::team_topology(names, rec.events(), metrics.sim_time_s);
  write_file_atomic((dir / "team_topology.csv").string(), report::topology_csv(topo));
  report::plot_team_topology(topo, fmt::format("Team topology over time: {}", s.name),
                             (dir / "team_topology.png").string());
  page.images.push_back({"plots/team_topology.png",
                         "team: who is master, whom each member follows (its colour and link), "
                         "searching and dead robots over time (team_topology.csv)"});
  for (const report::CoverageCurve& c : maps.coverage)
    if (c.name == "team") {
      report::plot_coverage({c}, fmt::format("Merged map's explored fraction: {}", s.name),
                            (dir / "team_coverage.png").string());
      const auto when = [](const std::optional<double>& t) {
        return t ? fmt::format("{:.1f} s", *t) : std::string("not reached");
      };
      page.images.push_back(
          {"plots/team_coverage.png",
           fmt::format("team: the merged map's explored fraction over time (T50 {}, T90 {})",
                       when(c.t50_s), when(c.t90_s))});
    }
}

}  // namespace

void write_run_report(const std::string& out_dir, const Scenario& s, const world::World& w,
                      const eval::Recorder& rec, const eval::RunMetrics& metrics,
                      const std::vector<RobotRunArtifacts>& robots,
                      const std::optional<TeamRunArtifacts>& team, const MapRunArtifacts& maps) {
  report::HtmlReport page;
  page.title = fmt::format("swarmmap run: {}", s.name);
  page.subtitle = fmt::format("world {}, seed {}, {} robot(s)",
                              fs::path(s.world).filename().string(), s.seed, robots.size());
  page.summary = {{"simulated time", fmt::format("{:.1f} s", metrics.sim_time_s)},
                  {"wall time", fmt::format("{:.2f} s", metrics.wall_time_s)},
                  {"real-time factor", fmt::format("{:.0f}x", metrics.real_time_factor)},
                  {"time step", fmt::format("{:g} ms", s.dt_s * 1000)}};
  page.metrics = eval::to_json(metrics);
  // The mission's outcome first: did each robot reach the goal?
  for (std::size_t i = 0; i < metrics.robots.size(); ++i)
    if (const auto& nav = metrics.robots[i].navigation)
      page.summary.push_back(
          {metrics.robots[i].name,
           nav->goal_reached
               ? fmt::format("reached the goal in {:.1f} s ({:.2f} m driven, {} replans)",
                             nav->time_to_goal_s.value_or(0.0), nav->driven_length_m, nav->replans)
               : fmt::format("did not reach the goal: {} ({:.2f} m from its centre)",
                             nav->end_reason, nav->final_goal_distance_m)});
  // Each scored map's outcome (docs/metrics.md, "Maps scored against the truth").
  const auto when = [](const std::optional<double>& t) {
    return t ? fmt::format("{:.0f} s", *t) : std::string("not reached");
  };
  for (const auto& m : maps.maps)
    page.summary.push_back(
        {m.name == "team" ? "team's merged map" : fmt::format("map of {}", m.name),
         fmt::format("explored {:.1f} % (t50 {}, t90 {}), accuracy {:.3f}, {} false free and {} "
                     "false occupied cells",
                     100 * m.score.explored_fraction, when(m.t50_s), when(m.t90_s),
                     m.score.map_accuracy, m.score.false_free_cells,
                     m.score.false_occupied_cells)});
  if (s.outputs.plots) {
    fs::create_directories(fs::path(out_dir) / "plots");
    if (team) {
      std::vector<report::RobotNavigationView> views;
      for (const auto& r : robots)
        if (r.navigation) views.push_back(*r.navigation);
      report::plot_team_navigation(w, team->merged_points, views, team->goal,
                                   (fs::path(out_dir) / "plots/team_routes.png").string());
      page.images.push_back({"plots/team_routes.png",
                             "team: the merged map, every robot's route (dashed) and driven path "
                             "(solid), and the goal"});
    }
    if (!maps.coverage.empty()) {
      report::plot_coverage(maps.coverage, fmt::format("Explored fraction: {}", s.name),
                            (fs::path(out_dir) / "plots/coverage.png").string());
      page.images.push_back({"plots/coverage.png",
                             "explored fraction of the reachable free space over time, per map "
                             "(coverage.csv), with t50 and t90"});
    }
    if (s.team.protocol == "dsct") write_team_figures(out_dir, s, rec, metrics, maps, page);
    const bool robot_plots = robots.size() <= static_cast<std::size_t>(s.outputs.robot_files_up_to);
    for (const auto& m : maps.maps) {
      if (!robot_plots && m.name != "team") continue;
      const std::string f = fmt::format("plots/map_errors_{}.png", m.name);
      const report::MapErrorPlot p = report::plot_map_errors(
          *m.truth, m.map, m.map_to_world, m.name, (fs::path(out_dir) / f).string());
      page.images.push_back(
          {f, fmt::format("{}: the map against the truth ({} false free, {} false occupied cells)",
                          m.name == "team" ? "team's merged map" : m.name, p.counts.false_free,
                          p.counts.false_occupied)});
    }
    // A big team's per-robot plots only on request (outputs.robot_files_up_to).
    const std::size_t plotted = robot_plots ? robots.size() : 0;
    for (std::size_t i = 0; i < plotted; ++i) {
      const auto& r = robots[i];
      if (!r.estimate.empty()) {
        const std::string f = fmt::format("plots/estimate_{}.png", r.name);
        // An ellipse every half metre of true path: a few dozen on a thesis map's run.
        report::plot_estimate(w, r.estimate, {0, 0.5}, r.name, (fs::path(out_dir) / f).string());
        // The ellipses are drawn to scale; on a 5 m map a centimetre is a dot, so say how big.
        double largest = 0;
        for (const auto& e : r.estimate)
          largest = std::max(largest, report::covariance_ellipse(e.cov).semi_major_m);
        page.images.push_back(
            {f, fmt::format("{}: estimate against truth, 95 % covariance ellipses every 0.5 m "
                            "(to scale; the largest semi-axis {:.1f} cm)",
                            r.name, 100 * largest)});
      }
      const auto file = [&](const std::string& kind) {
        return fmt::format("plots/{}_{}.png", kind, r.name);
      };
      if (r.navigation) {
        report::plot_robot_navigation(w, r.navigation_map_world, *r.navigation, r.goal,
                                      (fs::path(out_dir) / file("route")).string());
        page.images.push_back(
            {file("route"), fmt::format("{}: its map, planned route and driven path", r.name)});
      }
      report::plot_trajectory(w, rec.trajectory(), static_cast<int>(i), r.name,
                              (fs::path(out_dir) / file("trajectory")).string());
      page.images.push_back(
          {file("trajectory"),
           fmt::format("{}: estimated and GPS trajectory (world frame)", r.name)});
      if (i < metrics.robots.size()) {
        report::plot_node_errors(metrics.robots[i],
                                 (fs::path(out_dir) / file("node_errors")).string());
        page.images.push_back(
            {file("node_errors"), fmt::format("{}: accumulated error at each node", r.name)});
      }
      report::plot_obstacle_points(w, r.points_world, r.name,
                                   (fs::path(out_dir) / file("obstacle_points")).string());
      page.images.push_back({file("obstacle_points"), fmt::format("{}: obstacle points", r.name)});
      if (!r.workspace.cells.empty()) {
        report::plot_workspace(r.workspace, fmt::format("Workspace matrix of {}", r.name),
                               (fs::path(out_dir) / file("workspace")).string());
        page.images.push_back(
            {file("workspace"), fmt::format("{}: thesis workspace matrix (1 = obstacle)", r.name)});
      }
    }
  }
  page.text_sections.push_back({"Scenario (resolved)", to_yaml_text(resolved_yaml(s))});
  if (s.outputs.report)
    report::write_html_report((fs::path(out_dir) / "report.html").string(), page);
}

}  // namespace swarmmap::runner

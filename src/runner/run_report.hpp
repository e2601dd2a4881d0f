// The plots and report.html of a finished run (the run directory of DESIGN.md): per robot the
// trajectory against GPS, the node errors, the obstacle points and the workspace matrix, on one
// page with the metrics and the resolved scenario. Occupancy-grid runs add the coverage plot and
// each scored map's error plot; robots whose estimator keeps a covariance (the EKF) add the
// estimate-vs-truth plot with 95 % ellipses (docs/metrics.md, "Plots").
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "eval/map_score.hpp"
#include "eval/recorder.hpp"
#include "eval/run_metrics.hpp"
#include "mapping/map_geometry.hpp"
#include "mapping/workspace_matrix.hpp"
#include "report/coverage_plot.hpp"
#include "report/estimate_plot.hpp"
#include "report/navigation_plots.hpp"
#include "report/team_figures.hpp"
#include "runner/scenario.hpp"
#include "world/world.hpp"

namespace swarmmap::runner {

struct RobotRunArtifacts {
  std::string name;
  std::vector<Vec2> points_world;      ///< obstacle points in the world frame (m)
  mapping::WorkspaceMatrix workspace;  ///< the brain's own thesis matrix
  /// When the mission planned: the route, the driven path, the map planned on and the goal.
  std::optional<report::RobotNavigationView> navigation;
  std::vector<Vec2> navigation_map_world;
  report::GoalDiscView goal;
  /// The estimate with its covariance (world frame), when the estimator keeps one.
  std::vector<report::EstimateSample> estimate;
};

/// The occupancy-grid maps scored against the truth (empty for point-map runs).
struct MapRunArtifacts {
  /// explored_fraction over time: each grid robot's map, then the team's merged map.
  std::vector<report::CoverageCurve> coverage;
  struct Scored {
    std::string name;  ///< the robot's name, or "team"
    const eval::MapTruth* truth = nullptr;
    mapping::CellStateGrid map;  ///< the final map in its own frame
    Pose2 map_to_world;
    eval::MapScore score;  ///< the final score (metrics.json's map keys)
    std::optional<double> t50_s, t90_s;
  };
  std::vector<Scored> maps;
  /// A DSCT team's merged map with each cell's first explorer (plots/team_areas.png).
  std::optional<report::TeamAreaMap> team_areas;
};

/// A team mission's merged map and goal (world frame).
struct TeamRunArtifacts {
  std::vector<Vec2> merged_points;
  report::GoalDiscView goal;
};

/// Writes plots/*.png (when plots) and report.html (when report) into out_dir. A team run with
/// team.protocol dsct adds the team figures (docs/team.md, "Report figures"): team_areas.png
/// with team_areas.csv, team_topology.png with team_topology.csv (from the recorded events) and
/// team_coverage.png (the merged map's curve with t50 and t90).
void write_run_report(const std::string& out_dir, const Scenario& s, const world::World& w,
                      const eval::Recorder& rec, const eval::RunMetrics& metrics,
                      const std::vector<RobotRunArtifacts>& robots,
                      const std::optional<TeamRunArtifacts>& team = std::nullopt,
                      const MapRunArtifacts& maps = {});

}  // namespace swarmmap::runner

// The plots and report.html of a finished run (the run directory of DESIGN.md): per robot the
// trajectory against GPS, the node errors, the obstacle points and the workspace matrix, on one
// page with the metrics and the resolved scenario.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "eval/recorder.hpp"
#include "eval/run_metrics.hpp"
#include "mapping/workspace_matrix.hpp"
#include "report/navigation_plots.hpp"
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
};

/// A team mission's merged map and goal (world frame).
struct TeamRunArtifacts {
  std::vector<Vec2> merged_points;
  report::GoalDiscView goal;
};

/// Writes plots/*.png (when plots) and report.html (when report) into out_dir.
void write_run_report(const std::string& out_dir, const Scenario& s, const world::World& w,
                      const eval::Recorder& rec, const eval::RunMetrics& metrics,
                      const std::vector<RobotRunArtifacts>& robots,
                      const std::optional<TeamRunArtifacts>& team = std::nullopt);

}  // namespace swarmmap::runner

// `swarmmap study controllers`: the same planned routes on thesis maps 1 and 3 followed by each
// controller in the simulator, scored by tracking RMSE (true pose to the planned route), time to
// goal and collisions. The follower is fed the TRUE pose, so the figures measure the
// controllers alone, not the estimator (the missions measure both together).
#pragma once

#include <string>
#include <vector>

#include "core/robot_description.hpp"
#include "core/vec2.hpp"

namespace swarmmap::runner {

struct ControllerTrial {
  std::string map;    ///< world file stem
  std::string route;  ///< "section1 -> checkpoint"
  std::string controller;
  double route_length_m = 0.0;
  bool reached = false;
  std::string end_reason;  ///< "reached", "blocked", "timeout"
  double time_to_goal_s = 0.0;
  double tracking_rmse_m = 0.0;
  double tracking_max_m = 0.0;
  double final_error_m = 0.0;
  int collisions = 0;
};

struct ControllerStudyOptions {
  std::string out_dir = "runs/study-controllers";
  std::string profile = "thesis-webots";
  double timeout_s = 240.0;  ///< per trial
  int jobs = 0;              ///< 0 = core count
  bool progress = true;
};

struct ControllerStudyResult {
  std::vector<ControllerTrial> trials;
  /// The profile the trials drove (the report's text is derived from it, issue 14 item 12).
  std::string profile = "thesis-webots";
  RobotDescription robot;
  double wall_time_s = 0.0;
  std::string markdown_path, csv_path;
};

ControllerStudyResult run_controller_study(const ControllerStudyOptions& options);
std::string controller_study_markdown(const ControllerStudyResult& r);
std::string controller_study_csv(const ControllerStudyResult& r);

}  // namespace swarmmap::runner

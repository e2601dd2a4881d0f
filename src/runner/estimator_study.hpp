// `swarmmap study slam` (issue 11 section 5): the brain's pose estimators side by side on the
// same frontier exploration, estimators x robot profiles x worlds x seeds, each run scored on
// its trajectory (ATE, RPE) and its map (map accuracy, explored fraction) against the truth.
//
// Estimators: `odometry` (kind wheel_odometry), `ekf` (gyro + compass), `ekf+scan_to_map` (the
// EKF with behaviour.estimation.scan_to_map on: the range-sensor ring matched against the
// robot's own grid; for robots that map with their distance sensors, i.e. without a lidar), and
// every other kind of estimation/estimator_registry by its name (`slam` once registered), so a
// new kind joins the study by registering. A case whose scenario the kind rejects (an Error when
// it is read) is listed as not run, with the reason. Runs in parallel; study.md and study.csv are
// the same for any number of jobs. docs/study-slam.md.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace swarmmap::runner {

struct EstimatorStudyCase {
  std::string estimator;  ///< "odometry", "ekf", "ekf+scan_to_map", or a registered kind
  std::string profile;    ///< "pololu-3pi-plus", "pololu-3pi-plus-lidar"
  std::string world;      ///< "thesis-map1" .. "thesis-map5"
  int seed = 1;
  double time_limit_s = 600.0;
};

struct EstimatorStudyRun {
  EstimatorStudyCase c;
  bool ran = false;
  std::string not_run;  ///< why not (the scenario's Error), when !ran
  double ate_rmse_m = 0.0;
  std::optional<double> rpe_m_per_m, rpe_rad_per_m;
  double map_accuracy = 0.0, explored_fraction = 0.0;
  long long collisions = 0;
  double distance_m = 0.0, sim_time_s = 0.0;
  std::string end_reason;
  /// behaviour.estimation.scan_to_map's counts (metrics.json), when on.
  bool scan_to_map = false;
  long long s2m_windows = 0, s2m_accepted = 0, s2m_gated = 0, s2m_rejected = 0;
  double s2m_mean_returns = 0.0, s2m_mean_innovation_m = 0.0, s2m_mean_constrained = 0.0;
  double wall_time_s = 0.0;  ///< not in the files (not deterministic)
};

struct EstimatorStudyOptions {
  std::string out_dir = "runs/study-slam";
  int jobs = 0;  ///< 0 = the core count
  bool progress = true;
  int seeds = 1;                                          ///< seeds 1..N
  std::vector<std::string> estimators, profiles, worlds;  ///< empty = the defaults
  double time_limit_s = 600.0;                            ///< the explore phase (s)
  std::vector<std::string> overrides;                     ///< --set, after the study's own
};

struct EstimatorStudyResult {
  std::vector<EstimatorStudyRun> runs;  ///< in order (world, profile, estimator, seed)
  EstimatorStudyOptions options;
  double wall_time_s = 0.0;
  int jobs = 1;
  std::string markdown_path, csv_path;
};

/// Every estimator the study knows, in order: odometry, ekf, ekf+scan_to_map, then the
/// registry's other kinds (thesis left out: its dead reckoning is the thesis explorer's).
std::vector<std::string> estimator_study_estimators();
/// The profiles (pololu-3pi-plus, pololu-3pi-plus-lidar).
const std::vector<std::string>& estimator_study_profiles();

/// The cases the options select. Error on an unknown name or a bad number.
std::vector<EstimatorStudyCase> estimator_study_cases(const EstimatorStudyOptions& options);

/// Runs the study and writes study.md and study.csv into out_dir (atomically, after every run).
EstimatorStudyResult run_estimator_study(const EstimatorStudyOptions& options);

std::string estimator_study_csv(const EstimatorStudyResult& result);
std::string estimator_study_markdown(const EstimatorStudyResult& result);

}  // namespace swarmmap::runner

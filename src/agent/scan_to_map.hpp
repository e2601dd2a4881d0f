// Scan-to-map pose updates for a robot whose range sensors give few rays per step (the 3pi+'s
// six-sensor VL53L0X ring): behaviour.estimation.scan_to_map (estimation_config.hpp,
// docs/estimation.md).
//
// Each control step the returns of the distance sensors (readings that saw something, one per
// sensor per sampling period) are placed in the odometry frame: the chain of the estimator's own
// step-to-step motion with the scan-to-map corrections taken out, so the motion between readings
// is accounted for and a correction does not tear the window apart. Once per window_s the
// window's returns, expressed in the robot frame of now, are one local scan. It is matched
// against a likelihood field (slam::LikelihoodGrid, Olson 2009) stamped from the occupied cells
// of the robot's own map around the estimate, the map as it was when the window opened (so its
// own readings are not in it): the correlative search (slam::match_correlative) then
// Gauss-Newton refinement (slam::refine), both the slam/ code the CARMEN replay uses. Returns
// more than 3 field sigmas from every occupied cell at the prediction (walls the map does not
// hold yet) take no part.
//
// Covariance: from the curvature of the match's negative log-likelihood,
//   L(x) = 1/2 sum_i d_i(x)^2 / sigma_i^2,  d_i^2 = -2 s^2 ln M(T_x p_i)
// (d_i: the return's distance to the nearest occupied cell, read back from the Gaussian field M
// of std s; sigma_i: the sensor's range sigma at that range, with the cell's quantisation), by
// central differences at the refined pose: information I = Hessian of L divided by the
// a-posteriori variance factor chi^2 / (n - 3) when above 1, covariance I^-1. In
// the coordinates (x, y, L yaw) (L = the returns' RMS range, so all three are metres) each
// eigen-direction whose sigma exceeds max_std_m is unconstrained (a corridor's length, a single
// wall): the measured pose keeps the prediction along it and its variance is made huge, so the
// EKF learns only what the match knows. A direction can be no better known than the map's cell
// (cell / sqrt(12)) nor than the returns' RMS misfit at the match: their errors are shared
// (returns on one wall share that wall's error in the map), not independent.
//
// Accepted only with at least min_returns returns, a score (mean likelihood) of at least
// min_score, one constrained direction, and an innovation within the chi-square gate of the
// EKF's covariance plus the match's. THE ONE RULE: the robot's own readings and map only.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "core/grid.hpp"
#include "core/pose2.hpp"
#include "core/robot_description.hpp"
#include "core/sensor_frame.hpp"
#include "estimation/estimation_config.hpp"
#include "estimation/estimator.hpp"
#include "mapping/distance_sensor_model.hpp"
#include "mapping/map.hpp"

namespace swarmmap::agent {

/// Counts over a run (metrics.json robots[i].scan_to_map, docs/metrics.md).
struct ScanToMapStats {
  std::int64_t windows = 0;       ///< windows closed
  std::int64_t accepted = 0;      ///< matches that passed (fused unless fuse is off)
  std::int64_t few_returns = 0;   ///< windows with fewer than min_returns returns
  std::int64_t no_map = 0;        ///< no occupied cell of the map near the returns
  std::int64_t poor_score = 0;    ///< score below min_score
  std::int64_t degenerate = 0;    ///< no direction constrained to max_std_m
  std::int64_t gated = 0;         ///< innovation outside the chi-square gate
  std::int64_t returns = 0;       ///< returns in all windows
  std::int64_t constrained = 0;   ///< constrained directions summed over accepted matches
  std::int64_t gate_tests = 0;    ///< matches that reached the gate (accepted + gated)
  double innovation_m_sum = 0.0;  ///< |measured - predicted position| summed over those (m)
};

/// One match of a local scan (the result of ScanToMap::match).
struct ScanMatch {
  enum class Verdict { Accepted, FewReturns, NoMap, PoorScore, Degenerate, Gated };
  Verdict verdict = Verdict::FewReturns;
  Pose2 pose;                            ///< measured robot pose (map frame)
  estimation::Covariance3 covariance{};  ///< of pose (m^2, m rad, rad^2), row-major
  double score = 0.0;                    ///< mean likelihood of the returns at the refined pose
  int constrained = 0;                   ///< directions known to max_std_m (0 .. 3)
  double mahalanobis2 = 0.0;             ///< of the innovation against prediction + match
};

class ScanToMap {
 public:
  /// cell_m: the map's cell edge (m). Errors as DistanceSensorModel for a bad lookup table.
  ScanToMap(const RobotDescription& description, const estimation::ScanToMapConfig& config,
            double cell_m);

  /// One control step, after the estimator's predict and heading updates: adds the frame's
  /// returns and, when a window closes, matches it against `map` and updates `estimator`.
  void step(const SensorFrame& frame, estimation::Estimator& estimator, const mapping::Map& map);

  /// Matches `points` (robot frame, m; with the sigma of each, m) against `map` around
  /// `prediction` (map frame) whose covariance is `prediction_covariance`. No estimator update.
  ScanMatch match(const std::vector<Vec2>& points, const std::vector<double>& sigmas_m,
                  const Pose2& prediction, const estimation::Covariance3& prediction_covariance,
                  const mapping::Map& map);

  const ScanToMapStats& stats() const { return stats_; }
  const estimation::ScanToMapConfig& config() const { return config_; }

 private:
  struct Sensor {
    Pose2 mount;
    mapping::DistanceSensorModel table;
    DistanceSensorSpec spec;
    double margin_m = 0.0;
    long long last_sample = -1;
  };
  struct Return {
    Vec2 odom;  ///< odometry frame (m)
    double sigma_m;
  };
  estimation::ScanToMapConfig config_;
  double cell_m_;
  std::vector<Sensor> sensors_;
  bool started_ = false;
  Pose2 odom_;       ///< the robot in the odometry frame
  Pose2 last_post_;  ///< the estimate after the previous step's update
  double window_start_s_ = 0.0;
  std::vector<Return> window_;
  std::vector<Vec2> points_;  ///< scratch: the window in the robot frame of now
  std::vector<double> sigmas_;
  std::vector<Vec2> kept_;  ///< scratch: the returns near the map's walls
  std::vector<double> kept_sigma_;
  /// The map as it was when the current window opened (a copy, once per window): the window's
  /// own readings are not in it.
  std::unique_ptr<mapping::Map> reference_;
  Grid<std::uint8_t> occupied_;  ///< scratch: the map's occupied cells around the match
  ScanToMapStats stats_;
};

}  // namespace swarmmap::agent

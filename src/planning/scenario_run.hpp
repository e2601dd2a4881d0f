// Runs a set of benchmark problems with known optimal lengths (Moving AI .scen files, read by
// world/movingai_map.hpp) through one planner and scores them. Two kinds of mismatch are kept
// apart: a failure (any status but Exact: no_path, timeout, ...), counted by status with its
// lines, and a length error (an Exact path whose length is off the optimum by more than the
// tolerance). Any-angle planners (Theta*, PSO) may legitimately be SHORTER than the 8-connected
// optimum: that is reported as `shorter_than_optimum_max`, never as an error; only a length
// above optimum + tolerance is one.
#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "planning/planner.hpp"

namespace swarmmap::planning {

struct ScenarioProblem {
  Cell start;
  Cell goal;
  double optimal_length = 0;  ///< cells
  int line = 0;               ///< source line, for messages
};

/// Failures of one status: how many, and the source lines of the first 20.
struct ScenarioFailures {
  std::size_t count = 0;
  std::vector<int> lines;
};

struct ScenarioSummary {
  std::size_t problems = 0;
  std::size_t mismatches = 0;     ///< failures + length_errors
  std::size_t failures = 0;       ///< results that are not Exact
  std::size_t length_errors = 0;  ///< Exact results off the optimum (see above)
  /// Max |length - optimal| (cells) over every problem, a failure counting as infinite; over
  /// Exact results the excess only for any-angle planners (being shorter is no error).
  double max_abs_error = 0;
  double max_abs_error_solved = 0;      ///< the same over Exact results only (cells)
  double shorter_than_optimum_max = 0;  ///< any-angle: max (optimal - length) > 0, cells
  /// How far from optimal the solved problems are (metaheuristics need not be optimal): over
  /// Exact results with optimal > 0, the max and the sum of length / optimal, and their count.
  double length_over_optimal_max = 0;
  double length_over_optimal_sum = 0;
  std::size_t length_over_optimal_count = 0;
  double median_query_us = 0;           ///< median of PlanStats::time_us
  double total_s = 0;                   ///< sum of query times (s)
  std::uint64_t expansions = 0;         ///< total
  std::vector<int> mismatch_lines;      ///< source lines of the first 20 mismatches
  std::vector<int> length_error_lines;  ///< source lines of the first 20 length errors
  std::map<std::string, ScenarioFailures> failures_by_status;  ///< key: to_string(status)
};

inline constexpr double kScenarioTolerance = 1e-4;
inline constexpr std::size_t kScenarioLinesKept = 20;

/// Options for the stochastic planners (seed included); the rest of PlanProblem is set per
/// problem (8-connected, no corner cutting).
struct ScenarioPlannerParams {
  AntColonyParams aco;
  ParticleSwarmParams pso;
};

/// Solves every problem with `algorithm`. A start or goal outside the map is an
/// Error(source, line) before anything runs. `progress(done, total)`, when set, is called after
/// each problem.
ScenarioSummary run_scenarios(const GridMap& map, const std::vector<ScenarioProblem>& problems,
                              Algorithm algorithm, const std::string& source,
                              const ScenarioPlannerParams& params = {},
                              const std::function<void(std::size_t, std::size_t)>& progress = {});

/// Adds `part` (another map's problems of the same run) into `total`; medians are not merged.
void merge_summary(ScenarioSummary& total, const ScenarioSummary& part);

}  // namespace swarmmap::planning

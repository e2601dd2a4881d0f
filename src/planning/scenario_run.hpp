// Runs a set of benchmark problems with known optimal lengths (Moving AI .scen files, read by
// world/movingai_map.hpp) through one planner and scores them. A result is a mismatch when it is
// not Exact, or when its length differs from the optimum by more than the tolerance; for
// any-angle and stochastic planners (Theta*, ACO, PSO) only a length ABOVE optimum + tolerance
// counts (any-angle paths may be shorter than the 8-connected optimum).
#pragma once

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

struct ScenarioSummary {
  std::size_t problems = 0;
  std::size_t mismatches = 0;
  double max_abs_error = 0;         ///< max |length - optimal| over Exact results (cells)
  double median_query_us = 0;       ///< median of PlanStats::time_us
  double total_s = 0;               ///< sum of query times (s)
  std::uint64_t expansions = 0;     ///< total
  std::vector<int> mismatch_lines;  ///< source lines of the first 20 mismatches
};

inline constexpr double kScenarioTolerance = 1e-4;

/// Solves every problem with `algorithm` (8-connected, no corner cutting). A start or goal
/// outside the map is an Error(source, line) before anything runs.
ScenarioSummary run_scenarios(const GridMap& map, const std::vector<ScenarioProblem>& problems,
                              Algorithm algorithm, const std::string& source,
                              std::uint64_t seed = 1);

}  // namespace swarmmap::planning

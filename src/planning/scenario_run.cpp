#include "planning/scenario_run.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace swarmmap::planning {

ScenarioSummary run_scenarios(const GridMap& map, const std::vector<ScenarioProblem>& problems,
                              Algorithm algorithm, const std::string& source, std::uint64_t seed) {
  for (const auto& p : problems) {
    if (!map.in_bounds(p.start))
      throw Error(source, p.line,
                  "start (" + std::to_string(p.start.x) + ", " + std::to_string(p.start.y) +
                      ") is outside the map");
    if (!map.in_bounds(p.goal))
      throw Error(source, p.line,
                  "goal (" + std::to_string(p.goal.x) + ", " + std::to_string(p.goal.y) +
                      ") is outside the map");
  }
  const bool upper_only = algorithm == Algorithm::ThetaStar || algorithm == Algorithm::Aco ||
                          algorithm == Algorithm::Pso;
  Planner planner(map);
  ScenarioSummary s;
  s.problems = problems.size();
  std::vector<double> times;
  times.reserve(problems.size());
  for (const auto& p : problems) {
    PlanProblem pr;
    pr.query.start = p.start;
    pr.query.goal = p.goal;
    pr.algorithm = algorithm;
    pr.aco.seed = seed;
    pr.pso.seed = seed;
    const PlanResult r = planner.solve(pr);
    times.push_back(r.stats.time_us);
    s.expansions += r.stats.expansions;
    bool bad = r.status != PlanStatus::Exact;
    if (!bad) {
      const double err = r.stats.length_cells - p.optimal_length;
      s.max_abs_error = std::max(s.max_abs_error, std::abs(err));
      bad = upper_only ? err > kScenarioTolerance : std::abs(err) > kScenarioTolerance;
    }
    if (bad) {
      ++s.mismatches;
      if (s.mismatch_lines.size() < 20) s.mismatch_lines.push_back(p.line);
    }
  }
  for (double t : times) s.total_s += t * 1e-6;
  if (!times.empty()) {
    const std::size_t mid = times.size() / 2;
    std::nth_element(times.begin(), times.begin() + mid, times.end());
    s.median_query_us = times[mid];
    if (times.size() % 2 == 0) {
      const double lo = *std::max_element(times.begin(), times.begin() + mid);
      s.median_query_us = 0.5 * (lo + times[mid]);
    }
  }
  return s;
}

}  // namespace swarmmap::planning

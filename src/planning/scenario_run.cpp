#include "planning/scenario_run.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"

namespace swarmmap::planning {
namespace {
void keep_line(std::vector<int>& lines, int line) {
  if (lines.size() < kScenarioLinesKept) lines.push_back(line);
}
}  // namespace

ScenarioSummary run_scenarios(const GridMap& map, const std::vector<ScenarioProblem>& problems,
                              Algorithm algorithm, const std::string& source,
                              const ScenarioPlannerParams& params,
                              const std::function<void(std::size_t, std::size_t)>& progress) {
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
  // Any-angle paths may be shorter than the 8-connected optimum; ACO walks the grid, so its
  // length is held to the optimum both ways like the graph searches.
  const bool any_angle = algorithm == Algorithm::ThetaStar || algorithm == Algorithm::Pso;
  Planner planner(map);
  ScenarioSummary s;
  s.problems = problems.size();
  std::vector<double> times;
  times.reserve(problems.size());
  std::size_t done = 0;
  for (const auto& p : problems) {
    PlanProblem pr;
    pr.query.start = p.start;
    pr.query.goal = p.goal;
    pr.algorithm = algorithm;
    pr.aco = params.aco;
    pr.pso = params.pso;
    const PlanResult r = planner.solve(pr);
    times.push_back(r.stats.time_us);
    s.expansions += r.stats.expansions;
    if (r.status != PlanStatus::Exact) {
      ++s.failures;
      ++s.mismatches;
      keep_line(s.mismatch_lines, p.line);
      auto& f = s.failures_by_status[to_string(r.status)];
      ++f.count;
      keep_line(f.lines, p.line);
      s.max_abs_error = std::numeric_limits<double>::infinity();
    } else {
      const double err = r.stats.length_cells - p.optimal_length;
      if (p.optimal_length > 0) {
        const double ratio = r.stats.length_cells / p.optimal_length;
        s.length_over_optimal_max = std::max(s.length_over_optimal_max, ratio);
        s.length_over_optimal_sum += ratio;
        ++s.length_over_optimal_count;
      }
      const double counted = any_angle ? std::max(0.0, err) : std::abs(err);
      if (any_angle && err < 0)
        s.shorter_than_optimum_max = std::max(s.shorter_than_optimum_max, -err);
      s.max_abs_error_solved = std::max(s.max_abs_error_solved, counted);
      s.max_abs_error = std::max(s.max_abs_error, counted);
      if (counted > kScenarioTolerance) {
        ++s.length_errors;
        ++s.mismatches;
        keep_line(s.mismatch_lines, p.line);
        keep_line(s.length_error_lines, p.line);
      }
    }
    if (progress) progress(++done, problems.size());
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

void merge_summary(ScenarioSummary& t, const ScenarioSummary& s) {
  t.problems += s.problems;
  t.mismatches += s.mismatches;
  t.failures += s.failures;
  t.length_errors += s.length_errors;
  t.max_abs_error = std::max(t.max_abs_error, s.max_abs_error);
  t.max_abs_error_solved = std::max(t.max_abs_error_solved, s.max_abs_error_solved);
  t.shorter_than_optimum_max = std::max(t.shorter_than_optimum_max, s.shorter_than_optimum_max);
  t.length_over_optimal_max = std::max(t.length_over_optimal_max, s.length_over_optimal_max);
  t.length_over_optimal_sum += s.length_over_optimal_sum;
  t.length_over_optimal_count += s.length_over_optimal_count;
  t.total_s += s.total_s;
  t.expansions += s.expansions;
  for (int l : s.mismatch_lines) keep_line(t.mismatch_lines, l);
  for (int l : s.length_error_lines) keep_line(t.length_error_lines, l);
  for (const auto& [status, f] : s.failures_by_status) {
    auto& tf = t.failures_by_status[status];
    tf.count += f.count;
    for (int l : f.lines) keep_line(tf.lines, l);
  }
}

}  // namespace swarmmap::planning

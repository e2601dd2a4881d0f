#include "planning/planner.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "core/text.hpp"

namespace swarmmap::planning {

const char* to_string(Algorithm a) {
  switch (a) {
    case Algorithm::Dijkstra:
      return "dijkstra";
    case Algorithm::AStar:
      return "astar";
    case Algorithm::Jps:
      return "jps";
    case Algorithm::ThetaStar:
      return "thetastar";
    case Algorithm::Aco:
      return "aco";
    case Algorithm::Pso:
      return "pso";
  }
  return "unknown";
}

std::optional<Algorithm> parse_algorithm(const std::string& name) {
  for (Algorithm a : {Algorithm::Dijkstra, Algorithm::AStar, Algorithm::Jps, Algorithm::ThetaStar,
                      Algorithm::Aco, Algorithm::Pso})
    if (name == to_string(a)) return a;
  return std::nullopt;
}

std::vector<std::string> algorithm_names() {
  std::vector<std::string> out;
  for (Algorithm a : {Algorithm::Dijkstra, Algorithm::AStar, Algorithm::Jps, Algorithm::ThetaStar,
                      Algorithm::Aco, Algorithm::Pso})
    out.emplace_back(to_string(a));
  return out;
}

std::string unknown_algorithm_message(const std::string& name) {
  const auto names = algorithm_names();
  return fmt::format("unknown algorithm {} (algorithms: {}){}", quote_text(name),
                     fmt::join(names, ", "), did_you_mean(name, names));
}

void Planner::prepare(Algorithm a) {
  switch (a) {
    case Algorithm::Dijkstra:
    case Algorithm::AStar:
      search_.prepare();
      break;
    case Algorithm::Jps:
      if (jps_stale_) {
        jps_ = JumpPointSearch(*map_);
        jps_stale_ = false;
      }
      jps_.prepare();
      break;
    case Algorithm::ThetaStar:
      theta_.prepare();
      break;
    case Algorithm::Aco:
    case Algorithm::Pso:
      break;  // they allocate per query
  }
}

PlanResult Planner::solve(const PlanProblem& pr, const Termination& term) {
  switch (pr.algorithm) {
    case Algorithm::Dijkstra:
      return search_.solve(pr.query, Heuristic::Zero, term);
    case Algorithm::AStar:
      return search_.solve(pr.query, Heuristic::Matching, term);
    case Algorithm::Jps:
      if (jps_stale_) {
        jps_ = JumpPointSearch(*map_);
        jps_stale_ = false;
      }
      return jps_.solve(pr.query, term);
    case Algorithm::ThetaStar:
      return theta_.solve(pr.query, term);
    case Algorithm::Aco:
      return ant_colony_path(*map_, pr.query, pr.aco, term);
    case Algorithm::Pso:
      return particle_swarm_path(*map_, pr.query, pr.pso, term);
  }
  return {};
}

PlanResult solve(const GridMap& map, const PlanProblem& problem, const Termination& termination) {
  Planner p(map);
  return p.solve(problem, termination);
}

}  // namespace swarmmap::planning

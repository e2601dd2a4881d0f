// The one entry point: solve(problem, termination) -> {status, path, stats} for every grid
// planner. A Planner keeps each algorithm's buffers, so repeated queries on one map (a Moving AI
// scenario file, a robot replanning) allocate nothing once warm.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "planning/ant_colony_path.hpp"
#include "planning/graph_search.hpp"
#include "planning/grid_map.hpp"
#include "planning/jump_point_search.hpp"
#include "planning/particle_swarm_path.hpp"
#include "planning/plan_types.hpp"
#include "planning/termination.hpp"
#include "planning/theta_star.hpp"

namespace swarmmap::planning {

enum class Algorithm { Dijkstra, AStar, Jps, ThetaStar, Aco, Pso };

/// "dijkstra", "astar", "jps", "thetastar", "aco", "pso".
const char* to_string(Algorithm a);
/// Parses one of the names above; nullopt otherwise.
std::optional<Algorithm> parse_algorithm(const std::string& name);
/// Every algorithm's name, in the order above.
std::vector<std::string> algorithm_names();
/// "unknown algorithm 'x' (algorithms: dijkstra, ...)", with "did you mean" for a near spelling.
std::string unknown_algorithm_message(const std::string& name);

struct PlanProblem {
  PlanQuery query;
  Algorithm algorithm = Algorithm::AStar;
  AntColonyParams aco;      ///< used by Algorithm::Aco
  ParticleSwarmParams pso;  ///< used by Algorithm::Pso
};

class Planner {
 public:
  /// The map must outlive the planner.
  explicit Planner(const GridMap& map) : map_(&map), search_(map), jps_(map), theta_(map) {}
  PlanResult solve(const PlanProblem& problem, const Termination& termination = {});
  /// Does now the set-up the first solve() of this algorithm would do (buffers sized to the map,
  /// JPS's jump table), so that solve()'s time_us is the query's own. Optional.
  void prepare(Algorithm algorithm);
  const GridMap& map() const { return *map_; }
  /// The map was rebuilt in place (GridMap::assign): what JPS derived from it is rebuilt at its
  /// next query; the searches' buffers are kept (they resize only when the map grows).
  void map_changed() { jps_stale_ = true; }

 private:
  const GridMap* map_;
  GraphSearch search_;
  JumpPointSearch jps_;
  bool jps_stale_ = false;
  ThetaStar theta_;
};

/// One-shot form of Planner::solve.
PlanResult solve(const GridMap& map, const PlanProblem& problem,
                 const Termination& termination = {});

}  // namespace swarmmap::planning

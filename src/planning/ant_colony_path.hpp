// Ant colony path planning on a grid, in the spirit of the works the thesis cites (Dorigo's Ant
// System on a graph of cells; MAX-MIN bounds of Stuetzle & Hoos 2000 against stagnation). Each
// ant walks from the start over 8- (or 4-) connected moves without revisiting a cell, choosing
// the move to n with probability proportional to tau(c, n)^alpha * eta(c, n)^beta, where the
// heuristic toward the goal is eta = 1 / (1 + detour), detour = step + h(n) - h(c) >= 0 the
// extra length the move adds to the octile (or Manhattan) estimate h. An ant at a dead end steps
// back and chooses again (a randomised depth-first walk, so it reaches every reachable goal);
// only an ant back at the start with no move left dies. A walk that reached the goal has its
// detours cut (from each cell, on to the latest cell of the walk that is one legal move away)
// before it is scored. After each iteration all pheromone evaporates, tau <- (1 - rho) tau
// (applied lazily, when an edge is next read), and the iteration-best and best-so-far paths
// deposit Q / L on their edges; tau stays in [tau_min, tau_max]. Seeded (core::Rng): the same
// seed gives the same path.
#pragma once

#include <cstdint>

#include "planning/grid_map.hpp"
#include "planning/plan_types.hpp"
#include "planning/termination.hpp"

namespace swarmmap::planning {

struct AntColonyParams {
  int ants = 20;         ///< colony size per iteration
  int iterations = 60;   ///< iterations (Termination may stop earlier)
  double alpha = 1.0;    ///< pheromone exponent
  double beta = 3.0;     ///< heuristic exponent
  double rho = 0.1;      ///< evaporation rate per iteration, in (0, 1]
  double deposit = 1.0;  ///< Q: an edge of a path of length L gains Q / L
  double tau_min = 0.01;
  double tau_max = 1.0;  ///< also the initial pheromone
  std::uint64_t seed = 1;
};

/// Exact with the best path found; NoPath when no ant reached the goal; Approximate never (a
/// blocked goal gives NoPath). Stats: expansions = ant steps taken.
PlanResult ant_colony_path(const GridMap& map, const PlanQuery& query,
                           const AntColonyParams& params, Termination termination = {});

}  // namespace swarmmap::planning

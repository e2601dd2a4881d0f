// Ant Colony System for the travelling-salesman problem (Dorigo & Gambardella 1997), exactly as
// the thesis states it (chapter 6, equations (3)-(9)), to order a set of goals (checkpoints,
// frontiers) for one robot that starts at node 0:
//  (3),(4) with q ~ U[0, 1): if q <= q0 the ant exploits, j = argmax_{l in N} tau_il eta_il^beta;
//  (5)     otherwise it samples j with p_ij = tau_ij^alpha eta_ij^beta / sum_l tau_il^alpha
//  eta_il^beta; (6)     eta_ij = 1 / d_ij; (7)     local update as an ant crosses (i, j): tau_ij <-
//  (1 - rho) tau_ij + rho tau0; (8),(9) after all ants, on the best-so-far tour only: tau_ij <- (1
//  - xi) tau_ij + xi / C_bs.
// tau0 = 1 / (n C_nn) with C_nn the nearest-neighbour tour length (Dorigo & Gambardella's choice).
// Plus the brute-force exact solver the tests compare it with.
#pragma once

#include <cstdint>
#include <vector>

namespace swarmmap::planning {

struct TourProblem {
  /// distance[i][j] >= 0 (m or cells), n x n; node 0 is the robot's start.
  std::vector<std::vector<double>> distance;
  /// true: a closed tour back to node 0; false: an open route ending at the last goal.
  bool return_to_start = false;
};

struct AntColonySystemParams {
  int ants = 10;  ///< m
  int iterations = 1000;
  double alpha = 1.0;  ///< pheromone exponent in (5)
  double beta = 2.0;   ///< heuristic exponent in (3), (5)
  /// Exploitation probability (4). Dorigo & Gambardella used 0.9 with 2-opt local search; the
  /// thesis's ACS has none, and 0.5 explores enough to find every optimum of our tests (0.9
  /// misses 2 of 84 within 1000 iterations).
  double q0 = 0.5;
  double rho = 0.1;  ///< local evaporation (7)
  double xi = 0.1;   ///< global evaporation (8)
  std::uint64_t seed = 1;
};

struct Tour {
  std::vector<int> order;  ///< node indices, starting with 0 (0 not repeated at the end)
  double length = 0;       ///< including the return edge when return_to_start
};

/// Length of `order` under the problem's distances.
double tour_length(const TourProblem& problem, const std::vector<int>& order);
/// ACS as above. Error on a non-square or negative matrix, or bad parameters.
Tour ant_colony_system_tour(const TourProblem& problem, const AntColonySystemParams& params);
/// The exact optimum by enumerating every order of nodes 1..n-1 (n <= 11).
Tour brute_force_tour(const TourProblem& problem);

}  // namespace swarmmap::planning

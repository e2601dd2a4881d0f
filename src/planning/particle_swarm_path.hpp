// Particle swarm path planning (Kennedy & Eberhart 1995; the thesis's equations (1) and (2)).
// A particle X is K waypoints (2K coordinates in cells); its path is the polyline start ->
// round(waypoints) -> goal through cell centres. Fitness (minimised) = polyline length +
// collision_penalty x (cells the polyline touches that are blocked, line_of_sight.hpp). Update,
// per dimension with r1, r2 ~ U[0, 1) drawn from a seeded core::Rng stream:
//   V <- w V + c1 r1 (pbest - X) + c2 r2 (gbest - X)     (1)
//   X <- X + V                                           (2)
// with |V| clamped to v_max and X to the grid. The best collision-free polyline found is then
// shortened by dropping waypoints whose neighbours see each other (never longer).
#pragma once

#include <cstdint>

#include "planning/grid_map.hpp"
#include "planning/plan_types.hpp"
#include "planning/termination.hpp"

namespace swarmmap::planning {

struct ParticleSwarmParams {
  int particles = 60;
  int iterations = 200;
  int waypoints = 3;              ///< K
  double inertia = 0.7;           ///< w
  double c1 = 1.5;                ///< cognitive coefficient
  double c2 = 1.5;                ///< social coefficient
  double v_max_fraction = 0.2;    ///< v_max = this x max(width, height) cells per iteration
  double collision_penalty = -1;  ///< per blocked cell; < 0 means width + height
  int restarts = 3;               ///< independent swarms (own streams); the best wins
  std::uint64_t seed = 1;
};

/// Exact with a collision-free any-angle path (turning points only); NoPath when every swarm's
/// best still collides. Stats: expansions = fitness evaluations.
PlanResult particle_swarm_path(const GridMap& map, const PlanQuery& query,
                               const ParticleSwarmParams& params, Termination termination = {});

}  // namespace swarmmap::planning

// Particle swarm path planning (Kennedy & Eberhart 1995; the thesis's equations (1) and (2)).
// A particle X is K waypoints (2K coordinates in cells); its path is the polyline start ->
// round(waypoints) -> goal through cell centres. Fitness (minimised) = polyline length +
// collision_penalty x (cells the polyline touches that are blocked, line_of_sight.hpp). Update,
// per dimension with r1, r2 ~ U[0, 1) drawn from a seeded core::Rng stream:
//   V <- w V + c1 r1 (pbest - X) + c2 r2 (gbest - X)     (1)
//   X <- X + V                                           (2)
// with |V| clamped to v_max and X to the grid.
//
// Initialisation (issue 14 item 21). The thesis draws waypoints uniformly over the grid
// (PsoInit::Uniform): on a route of a few hundred cells through clutter no polyline of a few
// random waypoints is free, and the swarm ends colliding (no_path where A* finds a path). The
// default, PsoInit::FeasibleSeed, first finds one free path by greedy best-first search on the
// octile distance to the goal (Doran & Michie 1966: complete on a finite grid, not optimal),
// string-pulls it to its turning points (each kept point the farthest one the previous sees),
// splits its longest segments until it has at least `waypoints` points, and sets K to that
// count. Particle 0 is that seed, the others the seed moved by up to seed_spread cells per
// coordinate. The swarm then runs (1) and (2) unchanged. Whatever its particles do, the best
// collision-free polyline any particle has had is kept, and that is the result: it is never
// worse than the seed, so a path is returned whenever one exists. That polyline is shortened by
// dropping waypoints whose neighbours see each other (never longer).
//
// A swarm stops early when its gbest has not gained 0.001 cells in stall_iterations iterations.
#pragma once

#include <cstdint>

#include "planning/grid_map.hpp"
#include "planning/plan_types.hpp"
#include "planning/termination.hpp"

namespace swarmmap::planning {

enum class PsoInit {
  FeasibleSeed,  ///< particles around a free seed path (default; never fails on a reachable goal)
  Uniform,       ///< the thesis's: waypoints uniform over the grid
};

struct ParticleSwarmParams {
  int particles = 60;
  int iterations = 200;
  int waypoints = 3;     ///< K (Uniform); the least K (FeasibleSeed: the seed's turning points)
  double inertia = 0.7;  ///< w
  double c1 = 1.5;       ///< cognitive coefficient
  double c2 = 1.5;       ///< social coefficient
  double v_max_fraction = 0.2;    ///< v_max = this x max(width, height) cells per iteration
  double collision_penalty = -1;  ///< per blocked cell; < 0 means width + height
  int restarts = 3;               ///< independent swarms (own streams); the best wins
  PsoInit init = PsoInit::FeasibleSeed;
  double seed_spread = 2.0;   ///< FeasibleSeed: initial offset of particles 1.., cells (>= 0)
  int stall_iterations = 50;  ///< stop a swarm after this many iterations without a better gbest
  std::uint64_t seed = 1;
};

/// Exact with a collision-free any-angle path (turning points only); NoPath when no path exists
/// (FeasibleSeed: the seed search exhausted the start's component) or, with Uniform, when no
/// particle ever had a collision-free polyline. Stats: expansions = fitness evaluations plus
/// the seed search's expansions.
PlanResult particle_swarm_path(const GridMap& map, const PlanQuery& query,
                               const ParticleSwarmParams& params, Termination termination = {});

}  // namespace swarmmap::planning

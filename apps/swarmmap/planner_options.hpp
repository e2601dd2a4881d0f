// The stochastic planners' parameters as CLI options, shared by `plan` and `scen` so that both
// spell them the same (--aco-ants, --pso-waypoints, ...). Defaults are the library's
// (planning/ant_colony_path.hpp, particle_swarm_path.hpp), shown in --help.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "cli_checks.hpp"
#include "planning/ant_colony_path.hpp"
#include "planning/particle_swarm_path.hpp"

namespace swarmmap::cli {

inline void add_stochastic_planner_options(CLI::App& app, planning::AntColonyParams& aco,
                                           planning::ParticleSwarmParams& pso) {
  const char* g = "ACO (--algo aco)";
  app.add_option("--aco-ants", aco.ants, "ants per iteration")
      ->capture_default_str()
      ->check(integer_in(1, 100000))
      ->group(g);
  app.add_option("--aco-iterations", aco.iterations, "iterations")
      ->capture_default_str()
      ->check(integer_in(1, 1000000))
      ->group(g);
  app.add_option("--aco-alpha", aco.alpha, "pheromone exponent")
      ->capture_default_str()
      ->check(number_in(0, 100))
      ->group(g);
  app.add_option("--aco-beta", aco.beta, "heuristic exponent")
      ->capture_default_str()
      ->check(number_in(0, 100))
      ->group(g);
  app.add_option("--aco-rho", aco.rho, "evaporation per iteration, in (0, 1]")
      ->capture_default_str()
      ->check(number_in(0, 1, true))
      ->group(g);
  app.add_option("--aco-deposit", aco.deposit,
                 "deposit Q: an edge of a path of length L gains Q / L")
      ->capture_default_str()
      ->check(number_in(0, 1e6, true))
      ->group(g);
  app.add_option("--aco-tau-min", aco.tau_min, "pheromone floor (MAX-MIN), > 0")
      ->capture_default_str()
      ->check(number_in(0, 1e6, true))
      ->group(g);
  app.add_option("--aco-tau-max", aco.tau_max, "pheromone ceiling and initial value, >= tau-min")
      ->capture_default_str()
      ->check(number_in(0, 1e6, true))
      ->group(g);
  const char* h = "PSO (--algo pso)";
  app.add_option("--pso-particles", pso.particles, "particles per swarm")
      ->capture_default_str()
      ->check(integer_in(1, 100000))
      ->group(h);
  app.add_option("--pso-iterations", pso.iterations, "iterations per swarm")
      ->capture_default_str()
      ->check(integer_in(1, 1000000))
      ->group(h);
  app.add_option("--pso-waypoints", pso.waypoints, "waypoints per particle (K)")
      ->capture_default_str()
      ->check(integer_in(1, 1000))
      ->group(h);
  app.add_option("--pso-restarts", pso.restarts, "independent swarms; the best wins")
      ->capture_default_str()
      ->check(integer_in(1, 1000))
      ->group(h);
  app.add_option("--pso-inertia", pso.inertia, "inertia weight w")
      ->capture_default_str()
      ->check(number_in(0, 10))
      ->group(h);
  app.add_option("--pso-c1", pso.c1, "cognitive coefficient c1")
      ->capture_default_str()
      ->check(number_in(0, 10))
      ->group(h);
  app.add_option("--pso-c2", pso.c2, "social coefficient c2")
      ->capture_default_str()
      ->check(number_in(0, 10))
      ->group(h);
  app.add_option("--pso-v-max", pso.v_max_fraction,
                 "velocity bound, as a fraction of the larger grid side per iteration")
      ->capture_default_str()
      ->check(number_in(0, 10, true))
      ->group(h);
  app.add_option("--pso-penalty", pso.collision_penalty,
                 "fitness added per blocked cell a path touches; < 0: width + height")
      ->capture_default_str()
      ->check(number_in(-1, 1e9))
      ->group(h);
  app.add_option_function<std::string>(
         "--pso-init",
         [&pso](const std::string& v) {
           pso.init = v == "uniform" ? planning::PsoInit::Uniform : planning::PsoInit::FeasibleSeed;
         },
         "seed: particles around a free greedy path (never fails on a reachable goal); "
         "uniform: the thesis's uniform waypoints")
      ->check(CLI::IsMember({"seed", "uniform"}))
      ->default_str("seed")
      ->group(h);
  app.add_option("--pso-seed-spread", pso.seed_spread,
                 "with --pso-init seed: initial offset of the other particles, cells")
      ->capture_default_str()
      ->check(number_in(0, 1e6))
      ->group(h);
  app.add_option("--pso-stall", pso.stall_iterations,
                 "stop a swarm after this many iterations without a better global best")
      ->capture_default_str()
      ->check(integer_in(1, 1000000))
      ->group(h);
}

}  // namespace swarmmap::cli

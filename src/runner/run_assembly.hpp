// Assembling a scenario run: the world loaded, the simulator with every robot at its start
// (start noise applied), each robot's start offset (its first GPS reading, the thesis's), the
// mission goal resolved against the world, and one Agent (brain) per robot with its deployment.
// Errors (bad world, unknown start or goal, a robot overlapping geometry) name the scenario file.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "agent/agent.hpp"
#include "runner/scenario.hpp"
#include "sim/simulator.hpp"
#include "world/load_world.hpp"

namespace swarmmap::runner {

/// behaviour.goal against the world.
struct ResolvedGoal {
  bool at_start = false;  ///< each robot's own start
  Vec2 center;            ///< world frame (m), when not at_start
  double radius_m = 0.2;
};

struct RunAssembly {
  /// The world and an empty simulator over it (assemble_run adds the rest).
  RunAssembly(world::LoadedWorld world, const Scenario& scenario);
  RunAssembly(const RunAssembly&) = delete;
  RunAssembly& operator=(const RunAssembly&) = delete;

  world::LoadedWorld loaded;
  sim::Simulator sim;
  std::vector<std::string> names;  ///< robot names, by index
  std::vector<Vec2> offsets;       ///< each robot frame's origin in the world (m)
  ResolvedGoal goal;
  bool team = false;   ///< the mission shares maps: a fusion node joins, address = robot count
  int fusion_id = -1;  ///< the fusion node's radio address (-1 without a team)
  std::vector<std::unique_ptr<agent::Agent>> agents;

  const world::World& world() const { return loaded.world; }
  int robots() const { return static_cast<int>(names.size()); }
};

/// Builds everything a run needs on the loaded world (world::load_world(scenario.world)).
std::unique_ptr<RunAssembly> assemble_run(const Scenario& scenario, world::LoadedWorld world);

}  // namespace swarmmap::runner

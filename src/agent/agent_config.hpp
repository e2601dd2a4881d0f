// What a brain is told by the scenario's `behaviour` section: its mission, the explorer, the
// estimator and the map (each read by the module that owns it), navigation and the goal. Read
// strictly (unknown keys, wrong types and out-of-range values are Errors naming file, line and
// key); written back with every default filled in for scenario.resolved.yaml. Keys are documented
// in docs/behaviour.md.
#pragma once

#include <string>

#include <yaml-cpp/yaml.h>

#include "agent/mission.hpp"
#include "agent/navigator_config.hpp"
#include "core/config.hpp"
#include "estimation/estimation_config.hpp"
#include "explore/explorer_config.hpp"
#include "mapping/map_config.hpp"

namespace swarmmap::agent {

struct AgentConfig {
  std::vector<PhaseSpec> mission{{MissionPhase::Explore, 300.0}};
  explore::ExplorerConfig explorer;         ///< behaviour.explorer (explore/)
  estimation::EstimationConfig estimation;  ///< behaviour.estimation (estimation/)
  mapping::MapConfig mapping;               ///< behaviour.mapping (mapping/)
  NavigatorConfig navigation;               ///< plan and follow phases
  GoalSpec goal;                            ///< where plan and follow go
};

/// Reads a `behaviour` map. duration_s is the run's duration, used when the mission does not set
/// its own phase lengths.
AgentConfig read_agent_config(ConfigNode node, double duration_s);
/// The same settings as YAML (every key, defaults included).
YAML::Node to_yaml(const AgentConfig& config);

}  // namespace swarmmap::agent

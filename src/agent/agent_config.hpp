// What a brain is told by the scenario's `behaviour` section: its mission, the explorer's
// parameters, the estimator and the obstacle-point mapping. Read strictly (unknown keys, wrong
// types and out-of-range values are Errors naming file, line and key); written back with every
// default filled in for scenario.resolved.yaml. Keys are documented in docs/behaviour.md.
#pragma once

#include <string>

#include <yaml-cpp/yaml.h>

#include "agent/mission.hpp"
#include "agent/navigator_config.hpp"
#include "core/config.hpp"
#include "estimation/thesis_dead_reckoning.hpp"
#include "explore/thesis_explorer_config.hpp"
#include "mapping/obstacle_points.hpp"

namespace swarmmap::agent {

struct AgentConfig {
  std::vector<PhaseSpec> mission{{MissionPhase::Explore, 300.0}};
  explore::ThesisExplorerConfig explorer;
  estimation::DeadReckoningMode dead_reckoning = estimation::DeadReckoningMode::Segment;
  std::string point_sensors = "front5";  ///< subset name (mapping::sensor_subset)
  mapping::ObstaclePointConfig points;   ///< .sensors is filled from point_sensors
  int point_every_steps = 1;             ///< take obstacle points every N control steps
  double workspace_cell_m = 0.1;         ///< the thesis matrix's cell (m)
  NavigatorConfig navigation;            ///< plan and follow phases
  GoalSpec goal;                         ///< where plan and follow go
};

/// Reads a `behaviour` map. duration_s is the run's duration, used when the mission does not set
/// its own phase lengths.
AgentConfig read_agent_config(ConfigNode node, double duration_s);
/// The same settings as YAML (every key, defaults included).
YAML::Node to_yaml(const AgentConfig& config);

}  // namespace swarmmap::agent

// A scenario: which world, which robots (profile, start), what their brains do, for how long,
// with which seed, and what to record. Read strictly from YAML (docs/scenarios.md): every key has
// a default or is required, an unknown key or a bad value is an Error naming file, line and key.
// `--set KEY=VALUE` overrides are applied to the YAML tree before it is read, so they are checked
// the same way. Paths inside a scenario are relative to the scenario file.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "agent/agent_config.hpp"
#include "core/pose2.hpp"
#include "sim/robot_profile.hpp"

namespace swarmmap::runner {

struct ScenarioRobot {
  std::string name;                 ///< "r0"
  std::string profile;              ///< as written (a profile name or a path)
  sim::RobotProfile loaded;         ///< the profile read
  std::string start;                ///< a start name of the world, or "" when given as a pose
  int start_index = 0;              ///< which pose of a multi-pose start set
  std::optional<Pose2> start_pose;  ///< explicit [x, y, yaw_rad]
};

struct ScenarioOutputs {
  int trajectory_every_steps = 10;       ///< trajectory.csv sample period (steps)
  double collision_episode_gap_s = 1.0;  ///< see docs/metrics.md
  bool workspace = true;                 ///< workspace_<robot>.csv and points_<robot>.csv
  bool node_series = true;               ///< nodes_<robot>.csv
};

struct Scenario {
  std::string path;  ///< the file read ("" for text)
  std::string name;
  std::string world;  ///< resolved world path
  std::uint64_t seed = 1;
  double duration_s = 300.0;
  double dt_s = 0.0;  ///< 0 = the first robot's profile step, else 0.003 s
  std::vector<ScenarioRobot> robots;
  agent::AgentConfig behaviour;
  ScenarioOutputs outputs;
  YAML::Node source;  ///< the YAML after overrides (for the resolved file)
};

/// Reads a scenario file with overrides ("a.b=value") applied first.
Scenario load_scenario(const std::string& path, const std::vector<std::string>& overrides = {});
/// Reads from text; `name` stands for the file, `base_dir` resolves relative paths.
Scenario parse_scenario(const std::string& text, const std::string& name,
                        const std::string& base_dir,
                        const std::vector<std::string>& overrides = {});

/// The scenario with every default filled in (scenario.resolved.yaml).
YAML::Node resolved_yaml(const Scenario& s);

}  // namespace swarmmap::runner

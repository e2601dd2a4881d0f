// Robot profiles: profiles/NAME.yaml, strictly read (an unknown key, a wrong type or an
// out-of-range value is an Error naming the file, line and key). The format is documented in
// docs/robot-profiles.md; each profile becomes a RobotDescription plus the simulation step the
// robot was designed for. A profile can `extends: NAME` another and give only what differs.
#pragma once

#include <optional>
#include <string>

#include "core/config.hpp"
#include "core/robot_description.hpp"

namespace swarmmap::sim {

struct RobotProfile {
  RobotDescription description;
  double control_step_s = 0.0;  ///< the step the profile asks for (s); 0 = not stated
  /// From a `webots_step` block (0 = none): the world's basicTimeStep and the controller's
  /// step() argument (ms); control_step_s is then webots_control_period_ms() of them.
  double webots_basic_time_step_ms = 0.0;
  double webots_controller_step_ms = 0.0;
  std::string path;  ///< the file it was read from
  /// What the distance sensors were built from, for a profile that `extends` this one: the
  /// defaults block over the built-in defaults, its ring radius (m) and the list's entries.
  DistanceSensorSpec sensor_defaults;
  double sensor_ring_radius_m = 0.0;
  std::optional<ConfigNode> sensor_entries;
};

/// Reads a `motion_model` block over `model` (keys not given keep their value): the profile's
/// block, or a scenario robot entry's block laid over its profile's (docs/robot-profiles.md).
void read_motion_model(ConfigNode node, MotionModelSpec& model);

/// Reads a profile file.
RobotProfile load_robot_profile(const std::string& path);
/// Reads a profile from YAML text; `name` stands for the file in messages and is the default
/// profile name.
RobotProfile parse_robot_profile(const std::string& text, const std::string& name);
/// Reads a profile from a parsed node (for scenario files that embed one).
RobotProfile read_robot_profile(ConfigNode root, const std::string& default_name);

/// Resolves a profile: a path to an existing file is returned as is; otherwise NAME is looked up
/// as profiles/NAME.yaml in the current directory and its parents, then beside the running
/// executable and its parents (the repository root holds profiles/). An Error naming the places
/// looked when it is nowhere.
std::string find_profile(const std::string& name_or_path);

/// find_profile then load_robot_profile.
RobotProfile load_robot_profile_named(const std::string& name_or_path);

}  // namespace swarmmap::sim

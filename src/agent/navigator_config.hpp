// Reading and writing the Navigator's settings (behaviour.navigation) and the mission goal
// (behaviour.goal), strictly, like the rest of the behaviour section (docs/behaviour.md).
#pragma once

#include <optional>
#include <string>

#include <yaml-cpp/yaml.h>

#include "agent/navigator.hpp"
#include "core/config.hpp"
#include "core/vec2.hpp"

namespace swarmmap::agent {

/// Where a mission goes. `start`: back to where the robot started (a disc of radius
/// start_radius_m around it); a name: a goal disc of the world ("checkpoint"); or a disc given
/// in world coordinates. The runner resolves names against the world. In a team mission the
/// fusion node's merged-map message carries the goal, as in the thesis, and it wins.
struct GoalSpec {
  std::string name = "start";  ///< "start", a world goal's name, or "" when `center` is set
  std::optional<Vec2> center;  ///< world frame (m)
  /// m: the disc's radius; unset = 0.2 m for `start` and `center`, the world's for a name.
  std::optional<double> radius_m;
  int line = 0;  ///< where it was read (for messages about unknown names)
};

NavigatorConfig read_navigator_config(ConfigNode node);
YAML::Node to_yaml(const NavigatorConfig& config);

GoalSpec read_goal_spec(ConfigNode node);
YAML::Node to_yaml(const GoalSpec& goal);

}  // namespace swarmmap::agent

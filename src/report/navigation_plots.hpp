// The plots of a mission's plan-and-follow part, in the world frame (m) over the faint true
// world: one robot's map with its planned route and the
// path it really drove; and a team's merged map with every robot's route, driven path and the
// goal disc.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/vec2.hpp"
#include "world/world.hpp"

namespace swarmmap::report {

struct GoalDiscView {
  Vec2 center;  ///< world frame (m)
  double radius_m = 0.0;
};

/// One robot's route on its map: all in the world frame (m).
struct RobotNavigationView {
  std::string name;
  std::vector<Vec2> first_route;  ///< the route planned first
  std::vector<Vec2> last_route;   ///< the route followed at the end (after replans), may be empty
  std::vector<Vec2> driven;       ///< true positions while following
  bool reached = false;
  std::string end_reason;
};

/// One robot: its map points, its route(s), its driven path, the goal.
void plot_robot_navigation(const world::World& world, const std::vector<Vec2>& map_points,
                           const RobotNavigationView& robot, const GoalDiscView& goal,
                           const std::string& path);

/// A team: the merged map, every robot's first route and driven path, the goal.
void plot_team_navigation(const world::World& world, const std::vector<Vec2>& merged_points,
                          const std::vector<RobotNavigationView>& robots, const GoalDiscView& goal,
                          const std::string& path);

}  // namespace swarmmap::report

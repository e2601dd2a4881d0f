#include "agent/agent_state.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "estimation/estimator_registry.hpp"
#include "explore/explorer_registry.hpp"
#include "mapping/map_registry.hpp"
#include "mapping/occupancy_grid_map.hpp"
#include "team/map_share.hpp"
#include "team/wire.hpp"

namespace swarmmap::agent {

namespace {
control::DriveLimits drive_limits(const RobotDescription& d, const AgentConfig& c) {
  // What the brain believes of its drive; it cruises no faster than the explorer's wheel speed
  // (the thesis's 8 rad/s), whatever the motors could do.
  // behaviour.navigation.cruise_wheel_speed_rad_s, when set, replaces that limit (a frontier
  // explorer has no base speed of its own).
  const double cruise = c.navigation.cruise_wheel_speed_rad_s > 0
                            ? c.navigation.cruise_wheel_speed_rad_s
                            : c.explorer.thesis.base_wheel_speed_rad_s;
  return {d.wheel_radius_m, estimation::believed_axle_m(d),
          std::min(d.max_wheel_speed_rad_s, cruise)};
}
// The swept corridor ahead: the body itself. It must stay narrower than the clearance the
// route planner keeps (robot radius plus half a cell), or an obstacle the route passes at that
// clearance would stop the robot as if it stood in the way.
double corridor_half_width(const RobotDescription& d) {
  return d.body_radius_m;
}
}  // namespace

AgentState::AgentState(const RobotDescription& description, AgentConfig cfg, const Rng& rng,
                       AgentDeployment d)
    : config(std::move(cfg)),
      deployment(d),
      estimator(estimation::make_estimator(description, config.estimation)),
      odometry(description.wheel_radius_m, estimation::believed_axle_m(description)),
      explorer(explore::make_explorer(description, config.explorer, rng)),
      map(mapping::make_map(description, config.mapping)),
      nav_map(mapping::make_map(description, config.mapping)),
      navigator(drive_limits(description, config), config.navigation),
      explore_navigator(drive_limits(description, config), config.navigation),
      front(description, corridor_half_width(description), config.mapping.points),
      goal(d.goal_world - d.start_offset_m),
      goal_radius(d.goal_radius_m) {
  map_grid = dynamic_cast<mapping::OccupancyGridMap*>(map.get());
  nav_map_grid = dynamic_cast<mapping::OccupancyGridMap*>(nav_map.get());
  if (config.estimation.scan_to_map.enabled)
    scan_to_map = std::make_unique<ScanToMap>(description, config.estimation.scan_to_map,
                                              config.mapping.grid_cell_m);
}

void AgentState::event(AgentEventKind kind, std::string detail, EventData data) {
  AgentEvent e;
  e.kind = kind;
  e.estimate = estimate();
  e.detail = std::move(detail);
  e.data = std::move(data);
  events.push_back(std::move(e));
}

void AgentState::end_exploration() {
  if (navigating) return;
  estimator->begin_free_motion();
  navigating = true;
  // A team robot goes back on what the team mapped (its view), else on its own map.
  nav_map = team_view ? team_view->map().clone() : map->clone();
  nav_map_grid = dynamic_cast<mapping::OccupancyGridMap*>(nav_map.get());
  nav_keyframe_map = keyframe_map;  // the clone holds the keyframes inserted so far
}

void AgentState::insert_readings(const SensorFrame& frame, bool also_nav) {
  if (estimator->keyframe_scans()) {
    // read_agent_config requires the occupancy grid for such estimators.
    if (map_grid) keyframe_map.sync(*estimator, *map_grid);
    if (also_nav && nav_map_grid)
      nav_keyframe_map.sync(*estimator, *nav_map_grid, !outcome.merged_map);
    return;
  }
  map->insert(estimate(), frame);
  if (team_view && !navigating) team_view->insert(estimate(), frame);
  if (also_nav) nav_map->insert(estimate(), frame);
}

const mapping::Map& AgentState::explore_map() {
  if (!team_view || !map_grid) return *map;
  team_view->sync(*map_grid, fused_source ? fused_source() : nullptr);
  return team_view->map();
}

void AgentState::end_navigation(double t, const std::string& reason, bool reached) {
  if (!outcome.end_reason.empty()) return;
  outcome.end_reason = reason;
  outcome.reached = reached;
  outcome.ended_at_s = t;
  event(AgentEventKind::Navigation, reason);
}

void AgentState::plan(double t) {
  navigator.start(*nav_map, estimate(), goal, goal_radius);
  outcome.planned = true;
  outcome.planned_at_s = t;
  outcome.route_length_m = navigator.first_route().length_m;
  if (navigator.done())
    end_navigation(t, navigator.end_reason(), navigator.state() == NavigationState::Reached);
  else
    event(AgentEventKind::Route, fmt::format("planned {:.2f} m ({} waypoints, {})",
                                             outcome.route_length_m, navigator.route().size(),
                                             planning::to_string(navigator.first_route().status)));
}

void AgentState::send_map(double t, Outbox& outbox) {
  const team::ObstaclePointsMsg m =
      team::points_report(*map, deployment.node_id, deployment.start_offset_m);
  outbox.push_back(team::encode(m, deployment.node_id, deployment.fusion_node));
  last_sent_s = t;
  event(AgentEventKind::Share,
        fmt::format("sent {} points to node {}", m.points.size(), deployment.fusion_node));
}

bool AgentState::receive_merged_map(const Inbox& inbox) {
  for (const Message& m : inbox) {
    std::optional<team::MergedMapMsg> merged;
    try {
      merged = team::decode_merged_map(m);
    } catch (const team::WireError& e) {
      event(AgentEventKind::Share, std::string("dropped a malformed merged map: ") + e.what());
      continue;
    }
    if (!merged) continue;
    // World frame to this robot's frame: subtract the start offset (axes are aligned by the
    // compass, as in the thesis).
    const Vec2 o = deployment.start_offset_m;
    team::adopt_merged_map(*merged, o, *nav_map);
    if (deployment.use_team_goal) {
      goal = merged->goal.center - o;
      goal_radius = merged->goal.radius_m;
    }
    outcome.merged_map = true;
    event(AgentEventKind::Share, fmt::format("received the merged map: {} points from {} robots",
                                             merged->points.size(), merged->contributors));
    return true;
  }
  return false;
}

}  // namespace swarmmap::agent

#include "explore/frontier_explorer_agent.hpp"

#include <fmt/format.h>

#include "mapping/occupancy_grid_map.hpp"

namespace swarmmap::explore {

ExplorerOutput FrontierExplorerAgent::explore(const ExplorerInput& in) {
  ExplorerOutput out;
  if (ended_) return out;
  const double t = in.frame.time_s;
  const auto* grid = dynamic_cast<const mapping::OccupancyGridMap*>(&in.map);
  if (!grid) {
    ended_ = true;
    out.end = ExplorationEnd{"stuck", fmt::format("the frontier explorer needs the occupancy_grid "
                                                  "map, not '{}'",
                                                  in.map.kind())};
    return out;
  }
  // The navigator gave up on the goal being driven to: tell the explorer once.
  if (in.goal.state == GoalState::Failed && goal_id_ != 0 && failure_reported_id_ != goal_id_) {
    failure_reported_id_ = goal_id_;
    fe_.report_goal_failed(t, in.goal.reason);
  }
  if (!have_snapshot_ || fe_.wants_map(in.estimate, t)) {
    snapshot_ = grid->known_snapshot(2);
    snapshot_version_ = grid->version();
    have_snapshot_ = true;
  }
  const FrontierDecision& d = fe_.update(snapshot_, in.estimate, t, snapshot_version_);
  switch (d.action) {
    case FrontierDecision::Action::Goal:
      goal_id_ = d.goal_id;
      out.goal = d.goal_m;
      break;
    case FrontierDecision::Action::Wait:
      out.command = {0.0, 0.0};
      break;
    case FrontierDecision::Action::Done:
      ended_ = true;
      break;
  }
  if (ended_) {
    const auto& e = fe_.end();
    out.end = ExplorationEnd{
        to_string(e.reason),
        fmt::format("{} at ({:.2f}, {:.2f}) m, t {:.1f} s; {} goals, {} frontiers left ({} "
                    "unreachable, {} given up)",
                    e.why, e.where_m.x, e.where_m.y, e.t_s, fe_.stats().goals_chosen,
                    e.frontiers_left.size(), e.unreachable_frontiers, e.given_up_frontiers)};
  }
  return out;
}

}  // namespace swarmmap::explore

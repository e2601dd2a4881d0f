#include "explore/frontier_explorer_agent.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "mapping/occupancy_grid_map.hpp"

namespace swarmmap::explore {

namespace {

void put_counts(EventData& d, const FrontierEvent& e) {
  d.integer("frontiers", e.frontiers)
      .integer("candidates", e.candidates)
      .integer("blacklisted", e.blacklisted)
      .integer("unreachable", e.unreachable)
      .integer("beyond", e.beyond)
      .integer("given_up", e.given_up)
      .integer("enclosed", e.enclosed);
}

ExplorerEvent to_explorer_event(const FrontierEvent& e) {
  ExplorerEvent out;
  EventData& d = out.data;
  if (e.kind == FrontierEvent::Kind::Goal) {
    out.kind = ExplorerEvent::Kind::Goal;
    out.detail = fmt::format(
        "goal {} ({}) at ({:.2f}, {:.2f}) m: frontier of {} cells, cost {:.2f} m, gain {:.3f}, "
        "score {:.3f}",
        e.goal_id, e.reason, e.goal_m.x, e.goal_m.y, e.size_cells, e.path_cost_m, e.gain, e.score);
    d.text("reason", e.reason);
    if (!e.why.empty()) d.text("why", e.why);
    d.integer("goal_id", e.goal_id)
        .integer("previous_goal_id", e.previous_goal_id)
        .num("goal_x_m", e.goal_m.x)
        .num("goal_y_m", e.goal_m.y)
        .integer("goal_cell_x", e.goal_cell.x)
        .integer("goal_cell_y", e.goal_cell.y)
        .num("centroid_x_m", e.centroid_m.x)
        .num("centroid_y_m", e.centroid_m.y)
        .integer("size_cells", e.size_cells)
        .num("path_cost_m", e.path_cost_m)
        .num("gain", e.gain)
        .num("utility", e.utility)
        .num("score", e.score);
  } else {
    out.kind = ExplorerEvent::Kind::Wait;
    out.detail = fmt::format("wait ({}): {}", e.reason, e.why);
    d.text("reason", e.reason).text("why", e.why);
  }
  d.num("robot_x_m", e.robot_m.x).num("robot_y_m", e.robot_m.y);
  put_counts(d, e);
  return out;
}

}  // namespace

void FrontierExplorerAgent::plug(mapping::CellStateGrid& snap) const {
  for (const Vec2& p : plugs_) {
    const int cx = snap.geometry.cell_x(p.x), cy = snap.geometry.cell_y(p.y);
    for (int y = cy - 1; y <= cy + 1; ++y)
      for (int x = cx - 1; x <= cx + 1; ++x)
        if (snap.geometry.in_bounds(x, y)) snap.cells(x, y) = mapping::CellState::Occupied;
  }
}

ExplorerOutput FrontierExplorerAgent::explore(const ExplorerInput& in) {
  ExplorerOutput out;
  if (ended_) return out;
  const double t = in.frame.time_s;
  const auto* grid = dynamic_cast<const mapping::OccupancyGridMap*>(&in.map);
  if (!grid) {
    ended_ = true;
    out.end = ExplorationEnd{"stuck",
                             fmt::format("the frontier explorer needs the occupancy_grid "
                                         "map, not '{}'",
                                         in.map.kind()),
                             {}};
    return out;
  }
  // The navigator gave up on the goal being driven to: tell the explorer once.
  if (in.goal.state == GoalState::Failed && goal_id_ != 0 && failure_reported_id_ != goal_id_) {
    failure_reported_id_ = goal_id_;
    if (fe_.config().follow_route && in.goal.blocked_at_m) plugs_.push_back(*in.goal.blocked_at_m);
    fe_.report_goal_failed(t, in.goal.reason);
  }
  // Arrival at the goal: turn to face its frontier before the explorer judges the arrival.
  const FrontierExplorerConfig& cfg = fe_.config();
  if (cfg.look_at_frontier_rad > 0 && goal_id_ != 0 && centroid_goal_id_ == goal_id_ &&
      looked_id_ != goal_id_ && distance(in.estimate.position, goal_m_) <= cfg.goal_tolerance_m) {
    looked_id_ = goal_id_;
    const Vec2 d = centroid_m_ - in.estimate.position;
    if (d.norm() > 1e-6 &&
        std::abs(wrap_angle(std::atan2(d.y, d.x) - in.estimate.yaw)) > cfg.look_at_frontier_rad) {
      looking_ = true;
      look_start_s_ = t;
      ++arrival_turns_;
    }
  }
  if (looking_) {
    const Vec2 d = centroid_m_ - in.estimate.position;
    const double err = wrap_angle(std::atan2(d.y, d.x) - in.estimate.yaw);
    // Done within a tenth of a radian (a cone is 0.44 rad wide), or at the time bound.
    if (std::abs(err) <= 0.1 || t - look_start_s_ >= cfg.look_timeout_s) {
      looking_ = false;
    } else {
      // Full speed down to half a radian, then in proportion, at least a sixth of it.
      const double w = cfg.look_wheel_speed_rad_s * std::clamp(std::abs(err) / 0.5, 1.0 / 6.0, 1.0);
      out.command = err > 0 ? WheelCommand{-w, w} : WheelCommand{w, -w};
      return out;
    }
  }
  if (!have_snapshot_ || fe_.wants_map(in.estimate, t)) {
    snapshot_ = grid->known_snapshot(2);
    snapshot_version_ = grid->version();
    if (!plugs_.empty()) {
      plug(snapshot_);
      // A new plug is a change the grid's version does not count.
      snapshot_version_ += static_cast<std::uint64_t>(plugs_.size()) << 40;
    }
    have_snapshot_ = true;
  }
  const FrontierDecision& d = fe_.update(snapshot_, in.estimate, t, snapshot_version_);
  if (fe_.has_events())
    for (const FrontierEvent& e : fe_.take_events()) {
      if (e.kind == FrontierEvent::Kind::Goal) {
        centroid_m_ = e.centroid_m;
        centroid_goal_id_ = e.goal_id;
      }
      out.events.push_back(to_explorer_event(e));
    }
  switch (d.action) {
    case FrontierDecision::Action::Goal:
      goal_id_ = d.goal_id;
      goal_m_ = d.goal_m;
      out.goal = d.goal_m;
      if (fe_.config().follow_route && !d.path_m.empty()) {
        if (fe_.stats().choices != route_choices_) {
          route_choices_ = fe_.stats().choices;
          if (d.path_m != route_) {
            route_ = d.path_m;
            ++route_id_;
          }
        }
        out.route = &route_;
        out.route_id = route_id_;
      }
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
                    e.frontiers_left.size(), e.unreachable_frontiers, e.given_up_frontiers),
        {}};
    const FrontierExplorerStats& st = fe_.stats();
    out.end->data.text("reason", to_string(e.reason))
        .text("why", e.why)
        .num("t_s", e.t_s)
        .num("where_x_m", e.where_m.x)
        .num("where_y_m", e.where_m.y)
        .num("robot_x_m", in.estimate.position.x)
        .num("robot_y_m", in.estimate.position.y)
        .integer("frontiers_left", static_cast<std::int64_t>(e.frontiers_left.size()))
        .integer("unreachable", e.unreachable_frontiers)
        .integer("given_up", e.given_up_frontiers)
        .integer("enclosed", e.enclosed_frontiers)
        .integer("goals_chosen", st.goals_chosen)
        .integer("goals_reached", st.goals_reached)
        .integer("reached_not_cleared", st.reached_not_cleared)
        .integer("stalls", st.stalls)
        .integer("navigator_failures", st.navigator_failures)
        .integer("blacklist_entries", st.blacklist_entries)
        .integer("routes_blocked", st.routes_blocked)
        .integer("looks", st.looks)
        .integer("retired_cells", st.retired_cells);
    if (cfg.look_at_frontier_rad > 0) out.end->data.integer("arrival_turns", arrival_turns_);
  }
  return out;
}

}  // namespace swarmmap::explore

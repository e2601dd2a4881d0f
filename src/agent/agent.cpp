#include "agent/agent.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "estimation/compass_heading.hpp"
#include "team/map_share.hpp"
#include "team/wire.hpp"

namespace swarmmap::agent {

namespace {
double odometry_axle(const RobotDescription& d) {
  return d.odometry_axle_m > 0 ? d.odometry_axle_m : d.axle_length_m;
}
mapping::ObstaclePointConfig point_config(const AgentConfig& c) {
  mapping::ObstaclePointConfig p = c.points;
  p.sensors = mapping::sensor_subset(c.point_sensors);
  return p;
}
control::DriveLimits drive_limits(const RobotDescription& d, const AgentConfig& c) {
  // What the brain believes of its drive; it cruises no faster than the explorer's wheel speed
  // (the thesis's 8 rad/s), whatever the motors could do.
  return {d.wheel_radius_m, odometry_axle(d),
          std::min(d.max_wheel_speed_rad_s, c.explorer.base_wheel_speed_rad_s)};
}
// The swept corridor ahead: the body itself. It must stay narrower than the clearance the
// route planner keeps (robot radius plus half a cell), or an obstacle the route passes at that
// clearance would stop the robot as if it stood in the way.
double corridor_half_width(const RobotDescription& d) {
  return d.body_radius_m;
}
}  // namespace

Agent::Agent(const RobotDescription& description, AgentConfig config, Rng rng,
             AgentDeployment deployment)
    : config_(std::move(config)),
      deployment_(deployment),
      mission_(config_.mission),
      explorer_(description, config_.explorer, rng.derive("thesis_explorer")),
      dead_reckoning_(description.wheel_radius_m, config_.dead_reckoning),
      odometry_(description.wheel_radius_m, odometry_axle(description)),
      point_extractor_(description, point_config(config_)),
      follow_reckoning_(description.wheel_radius_m, estimation::DeadReckoningMode::Continuous),
      navigator_(drive_limits(description, config_), config_.navigation),
      front_(description, corridor_half_width(description)),
      goal_(deployment.goal_world - deployment.start_offset_m),
      goal_radius_(deployment.goal_radius_m) {}

double Agent::heading(const SensorFrame& frame) const {
  // Without a compass the brain falls back on its own wheel odometry heading.
  return frame.has_compass ? estimation::heading_from_compass(frame.compass) : odometry_.pose().yaw;
}

void Agent::event(AgentEventKind kind, std::string detail) {
  AgentEvent e;
  e.kind = kind;
  e.estimate = estimate();
  e.detail = std::move(detail);
  events_.push_back(std::move(e));
}

void Agent::end_navigation(double t, const std::string& reason, bool reached) {
  if (!outcome_.end_reason.empty()) return;
  outcome_.end_reason = reason;
  outcome_.reached = reached;
  outcome_.ended_at_s = t;
  event(AgentEventKind::Navigation, reason);
}

bool Agent::receive_merged_map(const Inbox& inbox) {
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
    const Vec2 o = deployment_.start_offset_m;
    nav_points_.clear();
    nav_points_.reserve(merged->points.size());
    for (const Vec2& p : merged->points) nav_points_.push_back(p - o);
    if (deployment_.use_team_goal) {
      goal_ = merged->goal.center - o;
      goal_radius_ = merged->goal.radius_m;
    }
    outcome_.merged_map = true;
    event(AgentEventKind::Share, fmt::format("received the merged map: {} points from {} robots",
                                             merged->points.size(), merged->contributors));
    return true;
  }
  return false;
}

void Agent::enter_phase(MissionPhase p, double t, Outbox& outbox) {
  if (p != MissionPhase::Explore && p != MissionPhase::Scan && !navigating_) {
    // Exploring is over: close the segment in progress and estimate every step from here on.
    dead_reckoning_.end_segment();
    follow_reckoning_.reset(dead_reckoning_.pose().position, last_wheels_, last_heading_);
    navigating_ = true;
    nav_points_ = points_;
  }
  const Pose2 est = estimate();
  auto plan = [&] {
    navigator_.start(nav_points_, est, goal_, goal_radius_);
    outcome_.planned = true;
    outcome_.planned_at_s = t;
    outcome_.route_length_m = navigator_.first_route().length_m;
    if (navigator_.done())
      end_navigation(t, navigator_.end_reason(), navigator_.state() == NavigationState::Reached);
    else
      event(AgentEventKind::Route,
            fmt::format("planned {:.2f} m ({} waypoints, {})", outcome_.route_length_m,
                        navigator_.route().size(),
                        planning::to_string(navigator_.first_route().status)));
  };
  switch (p) {
    case MissionPhase::Share:
      if (deployment_.fusion_node >= 0) {
        send_points(t, outbox);
      } else {
        event(AgentEventKind::Share, "no fusion node to share with");
      }
      break;
    case MissionPhase::Plan:
      plan();
      break;
    case MissionPhase::Follow:
      if (!outcome_.planned) plan();
      break;
    case MissionPhase::Done:
      if (outcome_.planned && outcome_.end_reason.empty())
        end_navigation(t, "not followed: the mission has no follow phase", false);
      break;
    default:
      break;
  }
}

void Agent::send_points(double t, Outbox& outbox) {
  team::ObstaclePointsMsg m{deployment_.node_id, deployment_.start_offset_m, points_};
  outbox.push_back(team::encode(m, deployment_.node_id, deployment_.fusion_node));
  last_sent_s_ = t;
  event(AgentEventKind::Share,
        fmt::format("sent {} points to node {}", points_.size(), deployment_.fusion_node));
}

WheelCommand Agent::step(const SensorFrame& frame, const Inbox& inbox, Outbox& outbox) {
  events_.clear();
  const double dt = started_ ? frame.time_s - last_time_s_ : 0.0;
  last_time_s_ = frame.time_s;
  if (!started_) {
    started_ = true;
    const double h = heading(frame);
    dead_reckoning_.reset({0.0, 0.0}, frame.wheel_angle_rad, h);
    odometry_.reset(Pose2(0.0, 0.0, h), frame.wheel_angle_rad);
  } else {
    odometry_.update(frame.wheel_angle_rad);
  }
  const double h = heading(frame);
  last_wheels_ = frame.wheel_angle_rad;
  last_heading_ = h;
  if (navigating_)
    follow_reckoning_.observe(frame.wheel_angle_rad, h, true);
  else
    dead_reckoning_.observe(frame.wheel_angle_rad, h, straight_);

  // Has the current phase finished (by what the brain did or received)?
  const double t = frame.time_s;
  bool finished = false;
  switch (mission_.phase()) {
    case MissionPhase::Share:
      finished = receive_merged_map(inbox);
      // The radio may lose messages: without an answer, send again every resend period.
      if (!finished && deployment_.fusion_node >= 0 && t - last_sent_s_ >= kShareResendS)
        send_points(t, outbox);
      break;
    case MissionPhase::Plan:
      finished = true;  // it planned when entered
      break;
    case MissionPhase::Follow:
      finished = navigator_.done();
      break;
    default:
      break;
  }
  const MissionPhase before = mission_.phase();
  if (mission_.update(t, finished)) {
    if (mission_.last_timed_out()) {
      if (before == MissionPhase::Share)
        event(AgentEventKind::Share,
              "no merged map within the share phase's time limit: planning on the robot's own map");
      if (before == MissionPhase::Follow)
        end_navigation(
            t,
            fmt::format("timeout: the follow phase's {:.0f} s ran out", t - outcome_.planned_at_s),
            false);
    }
    event(AgentEventKind::MissionPhase, to_string(mission_.phase()));
    enter_phase(mission_.phase(), t, outbox);
  }

  WheelCommand cmd{};
  const bool take_points = steps_ % config_.point_every_steps == 0;
  switch (mission_.phase()) {
    case MissionPhase::Explore: {
      cmd = explorer_.step(frame, h);
      const explore::ExplorerStep& s = explorer_.last();
      if (s.emergency_brake) event(AgentEventKind::EmergencyBrake, "emergency_brake");
      if (s.node) {
        const double d = dead_reckoning_.end_segment();
        AgentEvent e{AgentEventKind::Node,
                     explorer_.nodes(),
                     estimate(),
                     d,
                     s.decision ? s.decision->steps_45 : 0,
                     s.decision ? explore::to_string(s.decision->reason) : ""};
        e.readings_cm = explorer_.readings_cm(frame);
        events_.push_back(e);
      }
      // Straight motion: commanded driving, or coasting to a stop after it.
      straight_ = s.driving || s.phase == explore::ExplorerPhase::Stopping;
      // Thesis: obstacle points at every step while driving and turning.
      if (take_points) point_extractor_.append(estimate(), frame.distance_values, points_);
      break;
    }
    case MissionPhase::Follow: {
      straight_ = false;
      if (navigator_.done()) break;
      // Keep mapping on the way: what the robot senses now (another robot, a wall the shared
      // map missed) enters the map the next replan uses.
      if (take_points) {
        const std::size_t before_n = points_.size();
        point_extractor_.append(estimate(), frame.distance_values, points_);
        nav_points_.insert(nav_points_.end(), points_.begin() + static_cast<long>(before_n),
                           points_.end());
      }
      cmd = navigator_.step(nav_points_, estimate(), dt, frame.bumper[0] || frame.bumper[1],
                            front_(frame));
      if (navigator_.replans() != outcome_.replans) {
        outcome_.replans = navigator_.replans();
        event(AgentEventKind::Route, fmt::format("replanned ({}): {:.2f} m", outcome_.replans,
                                                 navigator_.current_plan().length_m));
      }
      if (navigator_.done())
        end_navigation(t, navigator_.end_reason(), navigator_.state() == NavigationState::Reached);
      break;
    }
    default:
      straight_ = false;
      break;
  }
  ++steps_;
  return cmd;
}

mapping::WorkspaceMatrix Agent::workspace() const {
  mapping::WorkspaceSpec spec;
  spec.cell_m = config_.workspace_cell_m;
  return mapping::build_workspace(points_, spec);
}

}  // namespace swarmmap::agent

#include "agent/agent.hpp"

#include <fmt/format.h>

#include "agent/mission_phases.hpp"
#include "estimation/compass_heading.hpp"
#include "explore/frontier_explorer_agent.hpp"

namespace swarmmap::agent {

Agent::Agent(const RobotDescription& description, AgentConfig config, Rng rng,
             AgentDeployment deployment)
    : s_(description, std::move(config), rng, deployment), mission_(s_.config.mission) {}

double Agent::heading(const SensorFrame& frame) const {
  // Without a compass the brain falls back on its own wheel odometry heading.
  return frame.has_compass ? estimation::heading_from_compass(frame.compass)
                           : s_.odometry.pose().yaw;
}

bool Agent::attach_team(std::function<const mapping::OccupancyGrid*()> fused) {
  if (!s_.map_grid || s_.estimator->keyframe_scans()) return false;
  s_.fused_source = std::move(fused);
  s_.team_view.emplace(*s_.map_grid, s_.deployment.start_offset_m);
  return true;
}

explore::FrontierExplorer* Agent::frontier_explorer() {
  auto* f = dynamic_cast<explore::FrontierExplorerAgent*>(s_.explorer.get());
  return f ? &f->frontier_explorer() : nullptr;
}

const explore::FrontierExplorer* Agent::frontier_explorer() const {
  const auto* f = dynamic_cast<const explore::FrontierExplorerAgent*>(s_.explorer.get());
  return f ? &f->frontier_explorer() : nullptr;
}

WheelCommand Agent::step(const SensorFrame& frame, const Inbox& inbox, Outbox& outbox) {
  s_.events.clear();
  const double dt = started_ ? frame.time_s - last_time_s_ : 0.0;
  last_time_s_ = frame.time_s;
  if (!started_) {
    started_ = true;
    const double h = heading(frame);
    s_.estimator->reset(Pose2(0.0, 0.0, h), frame.wheel_angle_rad);
    s_.odometry.reset(Pose2(0.0, 0.0, h), frame.wheel_angle_rad);
  } else {
    s_.odometry.update(frame.wheel_angle_rad);
  }
  const double h = heading(frame);
  s_.estimator->predict(
      {frame.time_s, frame.wheel_angle_rad, s_.straight,
       frame.has_gyro ? std::optional<double>(frame.gyro_z_rad_s) : std::nullopt});
  s_.estimator->update_heading({h, frame.has_compass});
  if (s_.scan_to_map) s_.scan_to_map->step(frame, *s_.estimator, *s_.map);
  s_.estimator->update_frame(frame);

  const StepInput in{
      frame, inbox, outbox, frame.time_s, dt, h, steps_ % s_.config.mapping.every_steps == 0};
  // Has the current phase finished (by what the brain did or received)?
  const MissionPhase before = mission_.phase();
  const bool finished = phase_handler(before).finished(s_, in);
  if (mission_.update(in.t_s, finished)) {
    if (mission_.last_timed_out()) phase_handler(before).timed_out(s_, in);
    s_.event(AgentEventKind::MissionPhase, to_string(mission_.phase()));
    const PhaseHandler& next = phase_handler(mission_.phase());
    if (!next.explores()) s_.end_exploration();
    next.enter(s_, in);
  }
  const WheelCommand cmd = phase_handler(mission_.phase()).step(s_, in);
  ++steps_;
  return cmd;
}

mapping::WorkspaceMatrix Agent::workspace() const {
  mapping::WorkspaceSpec spec;
  spec.cell_m = s_.config.mapping.cell_m;
  return mapping::build_workspace(s_.map->obstacle_points(), spec);
}

}  // namespace swarmmap::agent

#include "agent/agent.hpp"

#include "estimation/compass_heading.hpp"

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
}  // namespace

Agent::Agent(const RobotDescription& description, AgentConfig config, Rng rng)
    : config_(std::move(config)),
      mission_(config_.mission),
      explorer_(description, config_.explorer, rng.derive("thesis_explorer")),
      dead_reckoning_(description.wheel_radius_m, config_.dead_reckoning),
      odometry_(description.wheel_radius_m, odometry_axle(description)),
      point_extractor_(description, point_config(config_)) {}

double Agent::heading(const SensorFrame& frame) const {
  // Without a compass the brain falls back on its own wheel odometry heading.
  return frame.has_compass ? estimation::heading_from_compass(frame.compass) : odometry_.pose().yaw;
}

WheelCommand Agent::step(const SensorFrame& frame, const Inbox& /*inbox: unused by the thesis
                                                                   explorer*/
                         ,
                         Outbox& /*outbox*/) {
  events_.clear();
  if (!started_) {
    started_ = true;
    const double h = heading(frame);
    dead_reckoning_.reset({0.0, 0.0}, frame.wheel_angle_rad, h);
    odometry_.reset(Pose2(0.0, 0.0, h), frame.wheel_angle_rad);
  } else {
    odometry_.update(frame.wheel_angle_rad);
  }
  const double h = heading(frame);
  dead_reckoning_.observe(frame.wheel_angle_rad, h, straight_);

  if (mission_.update(frame.time_s))
    events_.push_back(
        {AgentEventKind::MissionPhase, 0, estimate(), 0.0, 0, to_string(mission_.phase())});

  WheelCommand cmd{};
  if (mission_.phase() == MissionPhase::Explore) {
    cmd = explorer_.step(frame, h);
    const explore::ExplorerStep& s = explorer_.last();
    if (s.emergency_brake)
      events_.push_back({AgentEventKind::EmergencyBrake, 0, estimate(), 0.0, 0, "emergency_brake"});
    if (s.node) {
      const double d = dead_reckoning_.end_segment();
      AgentEvent e{AgentEventKind::Node, explorer_.nodes(), estimate(), d,
                   s.decision ? s.decision->steps_45 : 0,
                   s.decision ? explore::to_string(s.decision->reason) : ""};
      e.readings_cm = explorer_.readings_cm(frame);
      events_.push_back(e);
    }
    // Straight motion: commanded driving, or coasting to a stop after it.
    straight_ = s.driving || s.phase == explore::ExplorerPhase::Stopping;
    // Thesis: obstacle points at every step while driving and turning.
    if (steps_ % config_.point_every_steps == 0)
      point_extractor_.append(estimate(), frame.distance_values, points_);
  } else {
    straight_ = false;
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

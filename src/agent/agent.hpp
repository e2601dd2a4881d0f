// One robot's brain. Each control step it receives its SensorFrame and the messages addressed to
// it, and returns a WheelCommand (and messages). Inside (agent_state.hpp): an estimator
// (estimation/estimator.hpp, behaviour.estimation.kind) fed the wheels and the compass, plain
// wheel odometry beside it, the robot's map (mapping/map.hpp, behaviour.mapping.kind) fed the
// readings at the estimated pose, an explorer (explore/explorer.hpp, behaviour.explorer.kind),
// and the mission, whose phases (mission_phases.hpp) share the map with the fusion node (team
// missions), plan the route and follow it with the Navigator. THE ONE RULE (DESIGN.md): nothing
// here sees ground truth; the estimate lives in the robot's own frame, starting at (0, 0) with
// the compass heading (the thesis's frame).
#pragma once

#include <cstdint>
#include <vector>

#include "agent/agent_state.hpp"
#include "agent/mission.hpp"
#include "core/rng.hpp"
#include "core/sensor_frame.hpp"
#include "explore/frontier_explorer.hpp"
#include "mapping/workspace_matrix.hpp"

namespace swarmmap::agent {

class Agent {
 public:
  /// `rng` is this robot's stream (derived from the run seed and the robot's name).
  Agent(const RobotDescription& description, AgentConfig config, Rng rng,
        AgentDeployment deployment = {});

  /// Makes this a team robot (team.protocol dsct): `fused` gives the team's fused grid as the
  /// robot's team map layer holds it (common frame; null while no master answers), and the
  /// explorer plans on the own grid with it overlaid (agent/team_view.hpp). An occupancy grid
  /// map with per-step readings only (a keyframe estimator's map is rebuilt, not overlaid):
  /// false, and the robot explores on its own map, otherwise.
  bool attach_team(std::function<const mapping::OccupancyGrid*()> fused);
  /// The team view, for a team robot.
  const TeamView* team_view() const { return s_.team_view ? &*s_.team_view : nullptr; }

  /// One control step.
  WheelCommand step(const SensorFrame& frame, const Inbox& inbox, Outbox& outbox);

  /// The estimator's pose (robot frame: starts at (0, 0)).
  Pose2 estimate() const { return s_.estimate(); }
  const estimation::Estimator& estimator() const { return *s_.estimator; }
  /// The scan-to-map updates' counts (behaviour.estimation.scan_to_map), when enabled.
  const ScanToMapStats* scan_to_map_stats() const {
    return s_.scan_to_map ? &s_.scan_to_map->stats() : nullptr;
  }
  /// Plain wheel odometry, for comparison (robot frame).
  const Pose2& odometry() const { return s_.odometry.pose(); }
  /// Events of the last step.
  const std::vector<AgentEvent>& events() const { return s_.events; }
  /// The robot's own map, and the one routes are planned on: the robot's map, or the team's
  /// merged map (robot frame) once received, plus everything sensed since.
  const mapping::Map& map() const { return *s_.map; }
  const mapping::Map& navigation_map() const { return *s_.nav_map; }
  /// Every obstacle point of the robot's map so far (robot frame, m).
  std::vector<Vec2> obstacle_points() const { return s_.map->obstacle_points(); }
  std::vector<Vec2> navigation_points() const { return s_.nav_map->obstacle_points(); }
  /// The goal in the robot frame, and the route being followed (robot frame, m).
  Vec2 goal() const { return s_.goal; }
  double goal_radius_m() const { return s_.goal_radius; }
  const std::vector<Vec2>& route() const { return s_.navigator.route(); }
  const PlannedRoute& first_route() const { return s_.navigator.first_route(); }
  const NavigationOutcome& navigation() const { return s_.outcome; }
  const AgentDeployment& deployment() const { return s_.deployment; }
  /// Why exploring ended, once the explorer said so.
  const std::optional<explore::ExplorationEnd>& exploration_end() const {
    return s_.exploration_end;
  }
  /// The thesis workspace matrix of the points so far (origin: the points' lower-left corner).
  mapping::WorkspaceMatrix workspace() const;
  MissionPhase phase() const { return mission_.phase(); }
  /// Thesis explorer nodes so far.
  std::int64_t nodes() const { return s_.nodes; }
  const AgentConfig& config() const { return s_.config; }
  /// The explorer (behaviour.explorer.kind), read-only: the viewer draws a frontier
  /// explorer's frontiers and goal.
  const explore::Explorer* explorer() const { return s_.explorer.get(); }
  /// The frontier explorer (behaviour.explorer.kind frontier), or null: the team's coordination
  /// reads its frontiers and sets the teammates' targets it steers clear of (set_team_targets).
  explore::FrontierExplorer* frontier_explorer();
  const explore::FrontierExplorer* frontier_explorer() const;

 private:
  double heading(const SensorFrame& frame) const;

  AgentState s_;
  Mission mission_;
  double last_time_s_ = 0.0;
  bool started_ = false;
  std::int64_t steps_ = 0;
};

}  // namespace swarmmap::agent

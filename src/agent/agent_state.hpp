// Everything one robot's brain holds, and the actions its mission phases share (planning,
// sharing, ending the navigation, recording events). The Agent owns one; the phase handlers
// (mission_phases.hpp) act on it. Robot frame throughout: the estimate starts at (0, 0).
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "agent/agent_config.hpp"
#include "agent/agent_event.hpp"
#include "agent/front_clearance.hpp"
#include "agent/keyframe_map.hpp"
#include "agent/mailbox.hpp"
#include "agent/navigator.hpp"
#include "agent/scan_to_map.hpp"
#include "agent/team_view.hpp"
#include "core/rng.hpp"
#include "core/robot_description.hpp"
#include "estimation/estimator.hpp"
#include "estimation/wheel_odometry.hpp"
#include "explore/explorer.hpp"
#include "mapping/map.hpp"

namespace swarmmap::mapping {
class OccupancyGridMap;
}

namespace swarmmap::agent {

/// What a robot knows from being deployed, not from sensing: its radio address, the fusion
/// node's, where its frame's origin lies in the world (the thesis sends this "start offset" to
/// the supervisor) and the mission goal in the world frame.
struct AgentDeployment {
  int node_id = 0;
  int fusion_node = -1;  ///< -1: no fusion node (a share phase then ends at its time limit)
  Vec2 start_offset_m;   ///< world position of the robot frame's origin (m)
  Vec2 goal_world;       ///< m
  double goal_radius_m = 0.2;
  bool use_team_goal = true;  ///< take the goal the fusion node sends with the merged map
};

/// How the plan/follow part of the mission went (robot frame).
struct NavigationOutcome {
  bool planned = false;
  bool reached = false;  ///< the navigator believes it reached the goal
  double planned_at_s = -1.0, ended_at_s = -1.0;
  double route_length_m = 0.0;  ///< the first route planned
  int replans = 0;              ///< so far (kept up to date while following)
  std::string end_reason;       ///< "" while running; "reached" or why not
  bool merged_map = false;      ///< a team mission received the merged map
};

/// One control step's inputs, as the phases see them.
struct StepInput {
  const SensorFrame& frame;
  const Inbox& inbox;
  Outbox& outbox;
  double t_s;        ///< mission time
  double dt_s;       ///< since the previous step
  double heading;    ///< compass (or wheel-odometry) heading (rad)
  bool take_points;  ///< insert this step's readings into the map
};

struct AgentState {
  AgentState(const RobotDescription& description, AgentConfig config, const Rng& rng,
             AgentDeployment deployment);

  AgentConfig config;
  AgentDeployment deployment;
  std::unique_ptr<estimation::Estimator> estimator;
  estimation::WheelOdometry odometry;  ///< beside the estimator, for comparison and no-compass
  /// behaviour.estimation.scan_to_map: pose updates from the range readings against the map.
  std::unique_ptr<ScanToMap> scan_to_map;
  std::unique_ptr<explore::Explorer> explorer;
  std::unique_ptr<mapping::Map> map;      ///< the robot's own
  std::unique_ptr<mapping::Map> nav_map;  ///< what routes are planned on (own or team's + own)
  /// map and nav_map as occupancy grids (null for another kind), cast once where they are made
  /// rather than at every mapping step.
  mapping::OccupancyGridMap* map_grid = nullptr;
  mapping::OccupancyGridMap* nav_map_grid = nullptr;
  /// A team robot's fused grid (team.protocol dsct: its team map layer's, common frame), asked
  /// for every explore step; and the view of the own grid with it that the explorer and its
  /// navigator plan on (agent/team_view.hpp). Both unset otherwise.
  std::function<const mapping::OccupancyGrid*()> fused_source;
  std::optional<TeamView> team_view;
  KeyframeMap keyframe_map;      ///< map from the estimator's keyframes (kind slam)
  KeyframeMap nav_keyframe_map;  ///< the same for nav_map
  Navigator navigator;           ///< plan and follow phases
  Navigator explore_navigator;   ///< goals an explorer asks for
  std::optional<Vec2> explore_goal;
  int explore_route_id = 0;  ///< the explorer route being followed (ExplorerOutput::route_id)
  explore::GoalFeedback explore_feedback;
  std::optional<explore::ExplorationEnd> exploration_end;
  FrontClearance front;
  Vec2 goal;
  double goal_radius = 0.0;
  NavigationOutcome outcome;
  std::vector<AgentEvent> events;
  std::int64_t nodes = 0;   ///< thesis explorer nodes so far
  bool navigating = false;  ///< exploring is over (the estimator drives free curves)
  bool straight = false;    ///< the motion since the last frame was a straight segment
  double last_sent_s = 0.0;
  static constexpr double kShareResendS = 5.0;  // s between sends while no merged map came

  Pose2 estimate() const { return estimator->pose(); }
  void event(AgentEventKind kind, std::string detail, EventData data = {});
  /// Exploring is over: the estimator closes its segment and estimates every step from here
  /// on; routes are planned on a copy of the robot's map.
  void end_exploration();
  /// What exploring plans on: the team view brought up to the fused grid, else the own map.
  const mapping::Map& explore_map();
  /// This step's readings into the robot's map (and nav_map when also_nav): at the estimate, or,
  /// for an estimator that keeps keyframe scans (SLAM), its keyframes at their corrected poses
  /// (KeyframeMap: the map rebuilt when the graph moved them).
  void insert_readings(const SensorFrame& frame, bool also_nav);
  /// Plans the mission's route from the estimate (the plan phase, or follow without one).
  void plan(double t_s);
  void end_navigation(double t_s, const std::string& reason, bool reached);
  /// Sends the robot's map to the fusion node.
  void send_map(double t_s, Outbox& outbox);
  /// Takes the merged map (and the team goal) from the inbox; true when one came.
  bool receive_merged_map(const Inbox& inbox);
};

}  // namespace swarmmap::agent

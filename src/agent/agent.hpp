// One robot's brain. Each control step it receives its SensorFrame and the messages addressed to
// it, and returns a WheelCommand (and messages). Inside: heading from the compass, the thesis dead
// reckoning and wheel odometry side by side, obstacle points at the estimated pose, the mission
// and its explorer; after exploring, the map sharing with the fusion node (team missions), the
// route planning and the Navigator that follows the route to the goal. THE ONE RULE (DESIGN.md):
// nothing here sees ground truth; the estimate lives in the robot's own frame, starting at (0, 0)
// with the compass heading (the thesis's frame).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "agent/agent_config.hpp"
#include "agent/front_clearance.hpp"
#include "agent/mailbox.hpp"
#include "agent/mission.hpp"
#include "agent/navigator.hpp"
#include "core/rng.hpp"
#include "core/robot_description.hpp"
#include "core/sensor_frame.hpp"
#include "estimation/thesis_dead_reckoning.hpp"
#include "estimation/wheel_odometry.hpp"
#include "explore/thesis_explorer.hpp"
#include "mapping/obstacle_points.hpp"
#include "mapping/workspace_matrix.hpp"

namespace swarmmap::agent {

enum class AgentEventKind { Node, EmergencyBrake, MissionPhase, Route, Navigation, Share };

/// Something the brain did this step, for the recorder (events.jsonl) and the metrics.
struct AgentEvent {
  AgentEventKind kind = AgentEventKind::Node;
  std::int64_t node = 0;   ///< node number (1-based) for Node events
  Pose2 estimate;          ///< the estimate after the event (robot frame, m, rad)
  double segment_m = 0.0;  ///< Node: length of the segment just closed (m)
  int turn_steps_45 = 0;   ///< Node: the turn decided (45 deg steps)
  std::string detail;      ///< turn reason, the new mission phase, what happened
  /// Node: the readings the decision was made on (cm from the centre, ds_0..ds_5).
  std::array<double, 6> readings_cm{};
};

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

class Agent {
 public:
  /// `rng` is this robot's stream (derived from the run seed and the robot's name).
  Agent(const RobotDescription& description, AgentConfig config, Rng rng,
        AgentDeployment deployment = {});

  /// One control step.
  WheelCommand step(const SensorFrame& frame, const Inbox& inbox, Outbox& outbox);

  /// The estimate (robot frame: starts at (0, 0)): the thesis dead reckoning while exploring;
  /// after that the same equations applied every step (the route follower does not drive only
  /// straight segments), continuing from the last node.
  Pose2 estimate() const { return navigating_ ? follow_reckoning_.pose() : dead_reckoning_.pose(); }
  /// Plain wheel odometry, for comparison (robot frame).
  const Pose2& odometry() const { return odometry_.pose(); }
  /// Events of the last step.
  const std::vector<AgentEvent>& events() const { return events_; }
  /// Every obstacle point so far (robot frame, m).
  const std::vector<Vec2>& obstacle_points() const { return points_; }
  /// The map the route is planned on: the robot's points, or the team's merged points (robot
  /// frame) once received, plus everything sensed since.
  const std::vector<Vec2>& navigation_points() const { return nav_points_; }
  /// The goal in the robot frame, and the route being followed (robot frame, m).
  Vec2 goal() const { return goal_; }
  double goal_radius_m() const { return goal_radius_; }
  const std::vector<Vec2>& route() const { return navigator_.route(); }
  const PlannedRoute& first_route() const { return navigator_.first_route(); }
  const NavigationOutcome& navigation() const { return outcome_; }
  const AgentDeployment& deployment() const { return deployment_; }
  /// The thesis workspace matrix of the points so far (origin: the points' lower-left corner).
  mapping::WorkspaceMatrix workspace() const;
  MissionPhase phase() const { return mission_.phase(); }
  std::int64_t nodes() const { return explorer_.nodes(); }
  const explore::ThesisExplorer& explorer() const { return explorer_; }
  const AgentConfig& config() const { return config_; }

 private:
  double heading(const SensorFrame& frame) const;
  void enter_phase(MissionPhase p, double t, Outbox& outbox);
  bool receive_merged_map(const Inbox& inbox);
  void end_navigation(double t, const std::string& reason, bool reached);
  void event(AgentEventKind kind, std::string detail);
  void send_points(double t, Outbox& outbox);
  static constexpr double kShareResendS = 5.0;  // s between sends while no merged map came

  AgentConfig config_;
  AgentDeployment deployment_;
  Mission mission_;
  explore::ThesisExplorer explorer_;
  estimation::ThesisDeadReckoning dead_reckoning_;
  estimation::WheelOdometry odometry_;
  mapping::ObstaclePointExtractor point_extractor_;
  std::vector<Vec2> points_;
  std::vector<AgentEvent> events_;
  estimation::ThesisDeadReckoning follow_reckoning_;
  Navigator navigator_;
  FrontClearance front_;
  std::vector<Vec2> nav_points_;
  Vec2 goal_;
  double goal_radius_ = 0.0;
  NavigationOutcome outcome_;
  bool navigating_ = false;  // the estimate is follow_reckoning_
  double last_time_s_ = 0.0;
  std::array<double, 2> last_wheels_{0.0, 0.0};
  double last_heading_ = 0.0;
  double last_sent_s_ = 0.0;
  bool started_ = false;
  bool straight_ = false;  // the motion since the last frame was a straight segment
  std::int64_t steps_ = 0;
};

}  // namespace swarmmap::agent

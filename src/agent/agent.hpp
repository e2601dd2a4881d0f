// One robot's brain. Each control step it receives its SensorFrame and the messages addressed to
// it, and returns a WheelCommand (and messages). Inside: heading from the compass, the thesis dead
// reckoning and wheel odometry side by side, obstacle points at the estimated pose, the mission
// and its explorer. THE ONE RULE (DESIGN.md): nothing here sees ground truth; the estimate lives
// in the robot's own frame, starting at (0, 0) with the compass heading (the thesis's frame).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "agent/agent_config.hpp"
#include "agent/mailbox.hpp"
#include "agent/mission.hpp"
#include "core/rng.hpp"
#include "core/robot_description.hpp"
#include "core/sensor_frame.hpp"
#include "estimation/thesis_dead_reckoning.hpp"
#include "estimation/wheel_odometry.hpp"
#include "explore/thesis_explorer.hpp"
#include "mapping/obstacle_points.hpp"
#include "mapping/workspace_matrix.hpp"

namespace swarmmap::agent {

enum class AgentEventKind { Node, EmergencyBrake, MissionPhase };

/// Something the brain did this step, for the recorder (events.jsonl) and the metrics.
struct AgentEvent {
  AgentEventKind kind = AgentEventKind::Node;
  std::int64_t node = 0;   ///< node number (1-based) for Node events
  Pose2 estimate;          ///< the estimate after the event (robot frame, m, rad)
  double segment_m = 0.0;  ///< Node: length of the segment just closed (m)
  int turn_steps_45 = 0;   ///< Node: the turn decided (45 deg steps)
  std::string detail;      ///< turn reason, or the new mission phase
  /// Node: the readings the decision was made on (cm from the centre, ds_0..ds_5).
  std::array<double, 6> readings_cm{};
};

class Agent {
 public:
  /// `rng` is this robot's stream (derived from the run seed and the robot's name).
  Agent(const RobotDescription& description, AgentConfig config, Rng rng);

  /// One control step.
  WheelCommand step(const SensorFrame& frame, const Inbox& inbox, Outbox& outbox);

  /// Thesis dead-reckoning estimate (robot frame: starts at (0, 0)).
  Pose2 estimate() const { return dead_reckoning_.pose(); }
  /// Plain wheel odometry, for comparison (robot frame).
  const Pose2& odometry() const { return odometry_.pose(); }
  /// Events of the last step.
  const std::vector<AgentEvent>& events() const { return events_; }
  /// Every obstacle point so far (robot frame, m).
  const std::vector<Vec2>& obstacle_points() const { return points_; }
  /// The thesis workspace matrix of the points so far (origin: the points' lower-left corner).
  mapping::WorkspaceMatrix workspace() const;
  MissionPhase phase() const { return mission_.phase(); }
  std::int64_t nodes() const { return explorer_.nodes(); }
  const explore::ThesisExplorer& explorer() const { return explorer_; }
  const AgentConfig& config() const { return config_; }

 private:
  double heading(const SensorFrame& frame) const;

  AgentConfig config_;
  Mission mission_;
  explore::ThesisExplorer explorer_;
  estimation::ThesisDeadReckoning dead_reckoning_;
  estimation::WheelOdometry odometry_;
  mapping::ObstaclePointExtractor point_extractor_;
  std::vector<Vec2> points_;
  std::vector<AgentEvent> events_;
  bool started_ = false;
  bool straight_ = false;  // the motion since the last frame was a straight segment
  std::int64_t steps_ = 0;
};

}  // namespace swarmmap::agent

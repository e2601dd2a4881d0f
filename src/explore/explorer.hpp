// An explorer: what every exploration strategy offers the agent while its mission explores, so
// that the thesis's reactive rules and a frontier explorer are interchangeable. Each control step
// it gets the frame, the heading, the estimate and the robot's own map, and answers with either a
// wheel command or a goal to go to (the agent plans and follows the route with its Navigator and
// reports back through GoalFeedback), and, once exploring is over, the reason (ExplorationEnd).
// Frame: the robot's own (the estimate's and the map's); units m, rad, s. No ground truth.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/event_data.hpp"
#include "core/pose2.hpp"
#include "core/sensor_frame.hpp"
#include "mapping/map.hpp"

namespace swarmmap::explore {

/// How the last goal the explorer asked for is going (kept by the agent's navigator).
enum class GoalState { None, Driving, Reached, Failed };
struct GoalFeedback {
  GoalState state = GoalState::None;
  std::string reason;  ///< Failed: why (the navigator's end reason)
  /// Failed because something the robot sensed ahead kept it from going on: where that was
  /// (robot frame, m), when the navigator knows (a followed explorer route, Navigator::follow).
  std::optional<Vec2> blocked_at_m;
};

struct ExplorerInput {
  const SensorFrame& frame;
  double heading_rad;       ///< the compass heading (or the odometry's without a compass)
  Pose2 estimate;           ///< the estimator's pose
  const mapping::Map& map;  ///< the robot's own map, up to the previous step (this step's readings
                            ///< go in after the explorer, at the estimate it leaves)
  GoalFeedback goal;        ///< the last goal's progress
};

/// Why exploring ended (an `exploration_end` event in events.jsonl).
struct ExplorationEnd {
  std::string reason;   ///< one word: "explored", "time_up", "stuck" (issue 10 section 5)
  std::string detail;   ///< what and where, for people
  EventData data = {};  ///< the figures behind it (events.jsonl `data`); may be empty
};

/// Something an explorer decided that the run should record (events.jsonl), beside its command.
struct ExplorerEvent {
  enum class Kind {
    Goal,  ///< a new goal chosen (`exploration_goal`)
    Wait,  ///< waiting, and why (`exploration_wait`)
  };
  Kind kind = Kind::Goal;
  std::string detail;  ///< one line for people
  EventData data;      ///< the figures (robot frame, m, s)
};

/// The thesis explorer's node: a stop between straight segments and the turn decided there.
struct ThesisNode {
  std::int64_t node = 0;                ///< 1-based
  int turn_steps_45 = 0;                ///< the turn decided (45 deg steps)
  std::string reason;                   ///< the turn rule that decided
  std::array<double, 6> readings_cm{};  ///< ds_0..ds_5 from the centre (cm)
};

struct ExplorerOutput {
  WheelCommand command;      ///< used unless `goal` is set
  std::optional<Vec2> goal;  ///< drive there (robot frame, m) instead; a new value replans
  /// With `goal`: the explorer's own route there (robot frame, m, robot first), to be followed
  /// as given instead of planned anew; a new route_id is a new route. Valid for this step.
  const std::vector<Vec2>* route = nullptr;
  int route_id = 0;
  /// Straight-line motion since the previous step (the thesis dead reckoning's segments).
  bool straight = false;
  /// A stop between straight segments was completed: the estimator closes its segment.
  bool segment_end = false;
  bool emergency_brake = false;           ///< the thesis prototype 2's brake fired
  std::optional<ThesisNode> thesis_node;  ///< the thesis explorer's node, with segment_end
  std::optional<ExplorationEnd> end;      ///< set once: exploring is over (the mission moves on)
  std::vector<ExplorerEvent> events;      ///< decided this step (usually none)
};

class Explorer {
 public:
  virtual ~Explorer() = default;
  /// One control step.
  virtual ExplorerOutput explore(const ExplorerInput& input) = 0;
  /// The kind's name (behaviour.explorer.kind).
  virtual const char* kind() const = 0;
};

}  // namespace swarmmap::explore

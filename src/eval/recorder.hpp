// The evaluator's log of a run: per step the true pose, the estimate and the GPS of each robot;
// per node the thesis error, the position error and the drift; events (collisions, nodes, turns,
// mission phases). It owns ground truth, so it lives outside the brain; the runner feeds it.
// Metrics accumulate as the run goes, so a 60-minute run at 3 ms steps (1.2 M steps per robot)
// keeps only the decimated trajectory in memory.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/event_data.hpp"
#include "core/pose2.hpp"
#include "eval/dithering.hpp"
#include "eval/run_metrics.hpp"
#include "world/world.hpp"

namespace swarmmap::eval {

/// The segment length of rpe_m_per_m (m of true path): a 3pi+ crosses a thesis map's section
/// (about 1 m) in one segment, so the RPE measures the drift over one room-scale move.
inline constexpr double kRpeSegmentM = 1.0;

struct RecorderConfig {
  int trajectory_every_steps = 10;  ///< keep one trajectory sample every N steps (>= 1)
  /// Contact begins closer than this (s) to the previous one of the same robot belong to the
  /// same collision episode (Box2D restarts contacts while a body slides along a wall).
  double collision_episode_gap_s = 1.0;
  /// A collision episode is a crash when the body's true speed falls below this fraction of its
  /// speed in the step before the episode's first contact, at some step from that contact to
  /// crash_window_s after the episode's last contact begin; otherwise a graze.
  double crash_speed_fraction = 0.5;
  double crash_window_s = 0.3;
  /// Below this speed before the contact (m/s) the body had no progress to lose (a robot
  /// turning on the spot brushing a wall): a graze.
  double crash_min_speed_m_s = 0.02;
  /// Nodes in one place (eval/dithering.hpp): dithering_start / dithering_end events and the
  /// robots' dithering_s.
  DitheringConfig dithering;
};

struct TrajectorySample {
  double time_s = 0.0;
  int robot = 0;
  Pose2 truth;              ///< world frame (m, rad)
  Pose2 estimate;           ///< estimate in the world frame (robot frame + start offset)
  std::optional<Vec2> gps;  ///< world frame (m)
};

struct RecordedEvent {
  double time_s = 0.0;
  int robot = 0;
  std::string kind;  ///< "collision", "node", "dithering_start", "emergency_brake", ...
  std::string detail;
  Vec2 where;      ///< true position (m), or the contact point for collisions
  EventData data;  ///< the brain's generic payload (events.jsonl `data`); empty: none
};

class Recorder {
 public:
  /// The world gives the arena corner (thesis error) and the sections; Error for a bad config.
  Recorder(const world::World& world, std::vector<std::string> robot_names, RecorderConfig config);

  /// The offset that takes robot `robot`'s own estimate frame (starting at (0, 0)) to the world:
  /// the thesis uses the first GPS reading. Call before the first step of that robot.
  void set_start_offset(int robot, Vec2 offset_m);

  /// One simulation step of one robot. estimate_robot_frame: the brain's estimate (robot frame).
  void record_step(int robot, std::int64_t step, double time_s, const Pose2& truth,
                   const Pose2& estimate_robot_frame, std::optional<Vec2> gps);
  /// A node reported by the brain this step (call after record_step of the same step).
  void record_node(int robot, double time_s, std::int64_t node, const Pose2& truth,
                   const Pose2& estimate_robot_frame, std::optional<Vec2> gps,
                   const std::string& detail);
  /// A contact that began this step.
  void record_collision(int robot, double time_s, const std::string& with, Vec2 point);
  /// Any other event.
  void record_event(int robot, double time_s, const std::string& kind, const std::string& detail,
                    Vec2 where, EventData data = {});

  /// The run's metrics so far (wall_time_s left 0: the runner sets it).
  RunMetrics metrics(double sim_time_s) const;

  const std::vector<TrajectorySample>& trajectory() const { return trajectory_; }
  const std::vector<RecordedEvent>& events() const { return events_; }
  /// Moves the events recorded since the last call out (for line-by-line events.jsonl).
  std::vector<RecordedEvent> take_new_events();
  /// The lower-left corner the thesis error is measured from (m).
  Vec2 arena_corner() const { return corner_; }

 private:
  struct PerRobot {
    Vec2 offset;
    std::optional<Vec2> last_truth;
    double travelled_m = 0.0;
    double sq_error_sum = 0.0;
    std::int64_t samples = 0;
    double error_max = 0.0;
    double error_last = 0.0;
    std::int64_t collisions = 0, contacts = 0;
    std::optional<double> last_contact_s;
    std::optional<double> last_step_s;
    double speed_m_s = 0.0;  ///< true speed over the last recorded step
    bool episode_open = false, episode_crash = false;
    double episode_speed_before = 0.0;
    std::int64_t grazes = 0, crashes = 0;
    std::vector<SectionEntry> sections;
    std::vector<bool> entered;
    std::vector<NodeMetrics> nodes;
    DitheringDetector dithering;
  };
  Vec2 to_world(int robot, const Pose2& estimate_robot_frame) const;

  const world::World& world_;
  std::vector<std::string> names_;
  RecorderConfig config_;
  Vec2 corner_;
  std::vector<std::pair<Vec2, Vec2>> section_boxes_;  // min, max of each section's polygon
  std::vector<PerRobot> robots_;
  std::vector<TrajectorySample> trajectory_;
  std::vector<RecordedEvent> events_;
  std::size_t events_taken_ = 0;
};

}  // namespace swarmmap::eval

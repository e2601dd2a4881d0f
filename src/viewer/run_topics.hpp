// A finished run directory (src/runner/run.hpp) as Foxglove topics, with every message's time:
//   /world/map               foxglove.Grid   ground truth rasterised from the run's world, t = 0
//   /team/map                foxglove.Grid   map_team.yaml, at the `fusion` event (team runs)
//   /events                  foxglove.Log    events.jsonl, one message per line, at its t_s
//   /<robot>/tf              foxglove.FrameTransform  world -> <robot>, the true pose
//   /<robot>/true_pose       foxglove.PoseInFrame     trajectory.csv true_*, frame "world"
//   /<robot>/estimated_pose  foxglove.PoseInFrame     trajectory.csv est_*, frame "world"
//   /<robot>/map             foxglove.Grid   map_<robot>.yaml (int8: -1 unknown, 0 free, 100
//                                            occupied), at its first `share` event, else the end
//   /<robot>/route           foxglove.SceneUpdate     route_<robot>.csv, at its first `route` event
// Poses are state: at any time t the pose is interpolated linearly between the two recorded
// samples around t (yaw along the shorter arc), so replay moves smoothly at any speed and a
// time that is a sample's gives exactly that sample. Times are simulated seconds from 0 as
// nanoseconds.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace swarmmap::viewer {

enum class ChannelKind {
  TrueTransform,  ///< FrameTransform of a robot's true pose
  TruePose,       ///< PoseInFrame, true pose
  EstimatedPose,  ///< PoseInFrame, the brain's estimate moved into the world frame
  Timed,          ///< a list of whole messages, each with its time
};

struct Channel {
  int id = 0;
  std::string topic;
  std::string schema_name;  ///< "foxglove.Grid", ...
  ChannelKind kind = ChannelKind::Timed;
  int robot = -1;              ///< index into RunTopics::robots(), -1 for run-wide topics
  bool every_message = false;  ///< true: a client gets each message (logs); false: state, the
                               ///< latest one at its time is enough
};

struct TimedMessage {
  std::int64_t t_ns = 0;
  std::shared_ptr<const std::string> json;
};

struct PoseSample {
  double t_s = 0;
  double true_x = 0, true_y = 0, true_yaw = 0;  ///< m, m, rad
  double est_x = 0, est_y = 0, est_yaw = 0;     ///< m, m, rad
};

class RunTopics {
 public:
  /// Reads the run directory. Error naming the file and line for a missing trajectory.csv, a
  /// malformed line or map; a world that cannot be loaded only leaves out /world/map (warning).
  static RunTopics load(const std::string& run_dir);

  const std::string& name() const { return name_; }
  const std::vector<std::string>& robots() const { return robots_; }
  const std::vector<Channel>& channels() const { return channels_; }
  const std::vector<std::string>& warnings() const { return warnings_; }
  std::int64_t start_ns() const { return 0; }
  std::int64_t end_ns() const { return end_ns_; }
  /// The robot body radius (m) from the resolved scenario, for drawing.
  double robot_radius_m() const { return robot_radius_m_; }

  /// A state channel's message at time t: the pose interpolated at t, or the latest timed
  /// message at or before t; nullopt when there is none yet.
  std::shared_ptr<const std::string> state_at(int channel, std::int64_t t_ns) const;
  /// Timed messages with from < t <= to, oldest first (every_message channels).
  std::vector<const TimedMessage*> between(int channel, std::int64_t from_ns,
                                           std::int64_t to_ns) const;
  /// The recorded pose of a robot interpolated at t (s), for tests and the pose channels.
  PoseSample pose_at(int robot, double t_s) const;

 private:
  std::string name_;
  std::vector<std::string> robots_;
  std::vector<Channel> channels_;
  std::vector<std::vector<TimedMessage>> timed_;  ///< per channel id (Timed channels)
  std::vector<std::vector<PoseSample>> poses_;    ///< per robot, in time order
  std::vector<std::string> warnings_;
  std::int64_t end_ns_ = 0;
  double robot_radius_m_ = 0.0485;
};

/// Base64 (RFC 4648, with padding) of bytes, for Grid.data.
std::string base64(const std::string& bytes);

}  // namespace swarmmap::viewer

// A finished run directory (src/runner/run.hpp) as Foxglove topics, with every message's time:
//   /world/map               foxglove.Grid   ground truth rasterised from the run's world, t = 0
//   /team/map                foxglove.Grid   map_team.yaml, at the `fusion` event (team runs)
//   /events                  foxglove.Log    events.jsonl, one message per line, at its t_s
//   /<robot>/tf              foxglove.FrameTransform  world -> <robot>, the true pose
//   /<robot>/true_pose       foxglove.PoseInFrame     trajectory.csv true_*, frame "world"
//   /<robot>/estimated_pose  foxglove.PoseInFrame     trajectory.csv est_*, frame "world"
//   /<robot>/map             foxglove.Grid   map_<robot>.yaml (int8: -1 unknown, 0 free, 100
//                                            occupied), at its first `share` event, else the end
//   /<robot>/grid            foxglove.Grid   viewer.jsonl `grid` (occupancy-grid robots): the
//                                            robot's trinary belief (int8 -1/0/100), <= 1 Hz
//   /<robot>/route           foxglove.SceneUpdate     viewer.jsonl `route` records (else
//                                            route_<robot>.csv, at its first `route` event)
//   /<robot>/rays            foxglove.SceneUpdate     viewer.jsonl `rays`, 10 Hz
//   /<robot>/frontiers       foxglove.SceneUpdate     viewer.jsonl `frontiers` (frontier explorer)
//   /team/topology           foxglove.SceneUpdate     viewer.jsonl `topology`: the radio links
//                                            drawn between the nodes' true positions at t
// Live mode (`swarmmap run --serve`) builds the same topics as the run goes from the same
// records (RunTopics::live, ingest), plus `pose` and `event` lines in place of trajectory.csv
// and events.jsonl; docs/viewer.md has the formats.
// Poses are state: at any time t the pose is interpolated linearly between the two recorded
// samples around t (yaw along the shorter arc), so replay moves smoothly at any speed and a
// time that is a sample's gives exactly that sample. Times are simulated seconds from 0 as
// nanoseconds.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "world/load_world.hpp"

namespace swarmmap::viewer {

enum class ChannelKind {
  TrueTransform,  ///< FrameTransform of a robot's true pose
  TruePose,       ///< PoseInFrame, true pose
  EstimatedPose,  ///< PoseInFrame, the brain's estimate moved into the world frame
  Topology,       ///< SceneUpdate, the radio links at t between the nodes' positions at t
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

/// A grid's cells over the world (m): cell (0, 0)'s south-west corner at (x0, y0).
struct GridGeometry {
  double x0 = 0, y0 = 0, cell = 0.05;
  int width = 0, height = 0;
};

/// The world's ground truth rasterised at cell_m: its /world/map message and geometry. Error
/// when the world cannot be loaded.
struct WorldGrid {
  std::string message;  ///< foxglove.Grid JSON at t = 0
  GridGeometry geometry;
};
WorldGrid world_grid(const std::string& world_path, double cell_m,
                     const world::LoadOptions& options = {});

/// What a live run's topics are, known before it starts.
struct LiveSetup {
  std::string name;
  std::vector<std::string> robots;
  double robot_radius_m = 0.0485;
  std::optional<WorldGrid> world;  ///< /world/map; its geometry is also the live maps' grid
  bool team = false;               ///< /team/map (the merged map, once made)
  bool topology = false;           ///< /team/topology
  std::vector<bool> frontiers;     ///< per robot: /<robot>/frontiers (frontier explorer)
  std::vector<bool> grids;         ///< per robot: /<robot>/grid (mapping.kind occupancy_grid)
};

/// The radio links at a time: nodes (robots by name, or "fusion"), links between node indices.
struct TopologyState {
  std::int64_t t_ns = 0;
  std::vector<std::string> nodes;
  std::optional<std::array<double, 2>> fusion;  ///< the fusion node's position (m)
  std::vector<std::array<int, 2>> links;
};

class RunTopics {
 public:
  RunTopics();
  ~RunTopics();
  RunTopics(RunTopics&&) noexcept;
  RunTopics& operator=(RunTopics&&) noexcept;

  /// A live run's topics, empty until records are ingested.
  static RunTopics live(const LiveSetup& setup);
  /// Live: one record (a viewer.jsonl line, or a `pose` or `event` line); records come in time
  /// order. Error naming `where` for a malformed one.
  void ingest(const std::string& line, const std::string& where = "live");
  /// Live: the maps changed since their last message go out now (at the end of the run).
  void flush();
  bool is_live() const { return live_; }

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
  struct Ingest;
  friend struct Ingest;
  std::string name_;
  bool live_ = false;
  std::unique_ptr<Ingest> ingest_;  ///< record state (points, maps pending), for live runs
  std::vector<TopologyState> topology_;
  std::vector<std::string> robots_;
  std::vector<Channel> channels_;
  std::vector<std::vector<TimedMessage>> timed_;  ///< per channel id (Timed channels)
  std::vector<std::vector<PoseSample>> poses_;    ///< per robot, in time order
  std::vector<std::string> warnings_;
  std::int64_t end_ns_ = 0;

  void add_channel(std::string topic, std::string schema, ChannelKind kind, int robot,
                   std::vector<TimedMessage> msgs = {}, bool every = false);
  void drain_ingested();
  std::shared_ptr<const std::string> topology_at(std::int64_t t_ns) const;
  double robot_radius_m_ = 0.0485;
};

/// Base64 (RFC 4648, with padding) of bytes, for Grid.data.
std::string base64(const std::string& bytes);

}  // namespace swarmmap::viewer

// What the viewer needs that the other run files do not hold, recorded during the run into
// viewer.jsonl (format in docs/viewer.md), so that `swarmmap serve` replays what a live viewer
// showed, every kPeriodS of simulated time: each robot's distance-sensor rays (true sensor pose
// to the hit point, or to the sensor's range when nothing was seen), its obstacle points in the
// world frame as they grow (a delta: the points from index `from` on), a frontier explorer's
// frontiers and goal (when they change), the team's radio topology (who is in range of whom,
// when it changes) and the fusion node's merged map (when it is made). A robot mapping on the
// log-odds occupancy grid (mapping.kind occupancy_grid) also has its whole trinary grid recorded
// every kGridPeriodS when it changed (run-length encoded, world frame), and at the run's end.
//
// Live viewing (`swarmmap run --serve`): the same records, plus the trajectory samples and events
// the eval::Recorder holds, go every period to a `LiveOut` that must never block (it hands them
// to the server's bounded queue and says whether it took them). A frame it refuses is dropped;
// what is cumulative (points, events, poses) goes in the next frame, so a live viewer loses
// intermediate poses and rays only. Read-only on the simulation and the brains: recording never
// changes a run, and writes nothing when disabled.
#pragma once

#include <cstdint>
#include <cstdio>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "agent/agent.hpp"
#include "core/line_file.hpp"
#include "core/vec2.hpp"
#include "eval/recorder.hpp"
#include "sim/simulator.hpp"

namespace swarmmap::runner {

/// One period's records for a live viewer: JSON lines (no newline) in viewer.jsonl's format,
/// plus `pose` and `event` lines (docs/viewer.md, "Live frames").
struct ViewerFrame {
  double t_s = 0.0;
  std::vector<std::string> lines;
};
/// Takes a frame without blocking; false when it was dropped.
using LiveOut = std::function<bool(ViewerFrame&&)>;

/// The radio as the topology sees it: nodes within range_m of each other can talk.
struct TopologyNodes {
  double range_m = 0.0;    ///< the radio's range (m; infinity: everyone hears everyone)
  bool fusion = false;     ///< the fusion node is a node (team missions)
  Vec2 fusion_position_m;  ///< where it stands (m, world)
  bool record = false;     ///< record the topology (runs with a radio: two nodes or more)
};

class ViewerRecording {
 public:
  static constexpr double kPeriodS = 0.1;  ///< 10 Hz: smooth at 1x, a bounded file
  /// Occupancy grids: every 10th record (1 s; 0.99 s at a 3 ms step), a whole grid is kilobytes.
  static constexpr double kGridPeriodS = 1.0;

  /// path "" disables the file. offsets: each robot's brain-to-world offset (m), as the
  /// evaluator's; dt_s: the simulation step (s).
  ViewerRecording(const std::string& path, std::vector<std::string> names,
                  std::vector<Vec2> offsets, double dt_s, TopologyNodes topology = {},
                  LiveOut live = {});
  ~ViewerRecording();
  ViewerRecording(const ViewerRecording&) = delete;
  ViewerRecording& operator=(const ViewerRecording&) = delete;

  /// Called once per step k at time t (s), after the brains stepped and before physics.
  void step(std::int64_t k, double t_s, const sim::Simulator& sim,
            const std::vector<std::unique_ptr<agent::Agent>>& agents, const eval::Recorder& rec);
  /// The fusion node made the merged map (world frame, m) at t_s.
  void merged(double t_s, const std::vector<Vec2>& points);
  /// After the last step (t = the run's end, s): the points added since the last record, so the
  /// recorded points end equal to points_<robot>.csv; flushes the file.
  void finish(double t_s, const std::vector<std::unique_ptr<agent::Agent>>& agents,
              const eval::Recorder& rec);

  /// Live frames refused so far.
  std::int64_t live_dropped() const { return live_dropped_; }

 private:
  std::unique_ptr<LineFile> f_;  ///< viewer.jsonl (whole lines only, core/line_file.hpp)
  std::vector<std::string> names_;
  std::vector<Vec2> offsets_;
  int every_;
  int every_grid_;  ///< steps between grid records (a multiple of every_)
  TopologyNodes topo_;
  LiveOut live_;
  std::vector<std::size_t> points_sent_;  ///< per robot, how many points are recorded
  std::vector<Vec2> last_point_;          ///< per robot, the last recorded point (brain frame)
  std::vector<int> frontier_choice_;      ///< per robot, the explorer's choices at the last record
  struct RouteSeen {
    std::size_t first = 0, now = 0;
    Vec2 front, back;
    bool operator==(const RouteSeen& o) const {
      return first == o.first && now == o.now && front.x == o.front.x && front.y == o.front.y &&
             back.x == o.back.x && back.y == o.back.y;
    }
  };
  std::vector<std::uint64_t> grid_version_;  ///< per robot, its map's version at the last grid
  std::vector<bool> grid_seen_;              ///< per robot, a grid record was written
  std::vector<RouteSeen> route_seen_;        ///< per robot, the routes at the last record
  std::vector<std::uint8_t> links_;          ///< the last recorded topology (pairs, row-major)
  bool have_links_ = false;
  std::string line_;
  /// Per robot, its points at this record (brain frame): the point map's own list, or a copy
  /// (points_copy_) for other maps; null before the first record.
  std::vector<const std::vector<Vec2>*> points_now_;
  std::vector<std::vector<Vec2>> points_copy_;
  // Live: what the last frame taken carried.
  ViewerFrame frame_;
  std::vector<std::size_t> live_points_;         ///< per robot, points the live viewer has
  std::vector<Vec2> live_last_, live_last_now_;  ///< per robot, the last of them (brain frame)
  /// The last state records: frontiers per robot, routes per robot, topology, merged, grids
  /// per robot.
  std::vector<std::string> live_state_;
  std::size_t live_poses_ = 0, live_events_ = 0;
  bool live_resync_ = false;  ///< a frame was dropped: resend the whole state
  std::int64_t live_dropped_ = 0;

  void emit(std::string& line);  ///< to the file and the live frame
  /// The robot maps on an occupancy grid: its map is recorded as `grid` records, not points.
  static bool has_grid(const agent::Agent& agent);
  /// Points the record's points (points_now_[i]) at robot i's current obstacle points.
  void take_points(std::size_t i, const agent::Agent& agent);
  void write_points(std::size_t robot, double t_s, const std::vector<Vec2>& points);
  void write_frontiers(std::size_t robot, double t_s, const agent::Agent& agent);
  void write_route(std::size_t robot, double t_s, const agent::Agent& agent);
  void write_grid(std::size_t robot, double t_s, const agent::Agent& agent);
  void write_topology(double t_s, const sim::Simulator& sim);
  void send_live(double t_s, const eval::Recorder& rec);
};

}  // namespace swarmmap::runner

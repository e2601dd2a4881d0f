// What one run scored: per robot, per node and over the run. Key names mirror metrics.json
// (docs/metrics.md); every length in m, time in s, ratio in %.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/vec2.hpp"

namespace swarmmap::eval {

/// One node (a stop between straight segments).
struct NodeMetrics {
  std::int64_t node = 0;  ///< 1-based
  double time_s = 0.0;
  Vec2 estimate_arena;   ///< estimate from the arena's lower-left corner (m)
  Vec2 reference_arena;  ///< GPS (or truth without GPS) from the corner (m)
  std::optional<double> thesis_error_pct;
  double position_error_m = 0.0;  ///< |estimate - truth| (m)
  double travelled_m = 0.0;       ///< true path length so far (m)
  double drift_pct = 0.0;         ///< position_error_m / travelled_m * 100 (0 before any motion)
};

struct SectionEntry {
  std::string section;         ///< section name ("1" ... "9")
  double first_entry_s = 0.0;  ///< first time the robot centre was inside it
};

/// The plan-and-follow part of a mission (present when the mission plans a route).
struct NavigationMetrics {
  bool goal_reached = false;             ///< true pose inside the goal disc when following ended
  std::optional<double> time_to_goal_s;  ///< from the first plan to the navigator's arrival
  double route_length_m = 0.0;           ///< the first route planned
  double driven_length_m = 0.0;          ///< true path length while following
  double tracking_rmse_m = 0.0;          ///< true position to the route being followed, RMS
  double tracking_max_m = 0.0;
  std::int64_t collisions_following = 0;        ///< contact begins while following (any body)
  std::int64_t robot_collisions_following = 0;  ///< of which with another robot
  int replans = 0;
  std::string end_reason;              ///< "reached" or why not
  double final_goal_distance_m = 0.0;  ///< true position to the goal centre at the end
  bool merged_map = false;             ///< planned on the team's merged map
};

/// Scan-to-map pose updates over a run (behaviour.estimation.scan_to_map; docs/metrics.md):
/// windows closed, matches fused, and why the others were not.
struct ScanToMapMetrics {
  std::int64_t windows = 0, accepted = 0;
  std::int64_t few_returns = 0, no_map = 0, poor_score = 0, degenerate = 0, gated = 0;
  double mean_returns = 0.0;      ///< returns per window
  double mean_constrained = 0.0;  ///< constrained directions (of 3) per accepted match
  /// |measured - predicted position| of the matches that reached the gate (m): with the EKF
  /// much better than the matches, this is about the matches' own error.
  double mean_innovation_m = 0.0;
};

struct RobotMetrics {
  std::string name;
  double distance_m = 0.0;
  std::int64_t nodes = 0;
  std::int64_t collisions = 0;          ///< collision episodes (see docs/metrics.md)
  std::int64_t collision_contacts = 0;  ///< raw contact begins
  /// The episodes split (docs/metrics.md): a crash stops the body's progress (its speed falls
  /// below crash_speed_fraction of its speed before the contact while the contact lasts), a
  /// graze is a touch the body slides through. grazes + crashes = collisions.
  std::int64_t grazes = 0;
  std::int64_t crashes = 0;
  std::vector<SectionEntry> sections_entered;  ///< in order of first entry
  double thesis_error_pct_max = 0.0;
  double position_error_m_max = 0.0;
  double position_error_m_final = 0.0;
  double drift_pct = 0.0;
  double ate_rmse_m = 0.0;
  /// Relative pose error per metre of true path over segments of kRpeSegmentM (recorder.hpp,
  /// eval/relative_pose_error.hpp); empty when the true path is shorter than one segment.
  std::optional<double> rpe_m_per_m;
  std::optional<double> rpe_rad_per_m;  ///< the same for the heading (rad per m)
  std::vector<NodeMetrics> node_series;
  /// Time spent dithering, nodes in one place (eval/dithering.hpp, docs/metrics.md) (s), and
  /// the number of such episodes.
  double dithering_s = 0.0;
  std::int64_t dithering_episodes = 0;
  std::optional<NavigationMetrics> navigation;
  std::optional<ScanToMapMetrics> scan_to_map;  ///< when enabled
};

/// The radio's counts over the run (team missions).
struct RadioMetrics {
  std::int64_t sent = 0, delivered = 0, lost = 0, out_of_range = 0;
  std::int64_t blocked = 0;        ///< receivers behind too many walls or below sensitivity
  std::int64_t queue_dropped = 0;  ///< dropped at the sender (backlog longer than allowed)
  std::int64_t bytes_sent = 0;     ///< payload bytes accepted for sending
  std::int64_t bytes_delivered = 0;
  std::vector<std::int64_t> bytes_sent_by_node;  ///< per radio address (robots, then fusion)
  /// With team.protocol dsct: the robots' TeamLink decode counters, summed over the robots.
  std::optional<std::vector<std::pair<std::string, std::int64_t>>> decode;
};

struct RunMetrics {
  double sim_time_s = 0.0;
  double wall_time_s = 0.0;       ///< set by the runner; the only non-deterministic key
  double real_time_factor = 0.0;  ///< sim_time_s / wall_time_s
  std::vector<RobotMetrics> robots;
  std::optional<RadioMetrics> radio;  ///< when the run had a fusion node
};

/// metrics.json (docs/metrics.md). The per-node series is left out unless with_nodes.
nlohmann::json to_json(const RunMetrics& m, bool with_nodes = false);

}  // namespace swarmmap::eval

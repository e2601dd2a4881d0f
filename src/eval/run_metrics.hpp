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

struct RobotMetrics {
  std::string name;
  double distance_m = 0.0;
  std::int64_t nodes = 0;
  std::int64_t collisions = 0;                 ///< collision episodes (see docs/metrics.md)
  std::int64_t collision_contacts = 0;         ///< raw contact begins
  std::vector<SectionEntry> sections_entered;  ///< in order of first entry
  double thesis_error_pct_max = 0.0;
  double position_error_m_max = 0.0;
  double position_error_m_final = 0.0;
  double drift_pct = 0.0;
  double ate_rmse_m = 0.0;
  std::vector<NodeMetrics> node_series;
};

struct RunMetrics {
  double sim_time_s = 0.0;
  double wall_time_s = 0.0;       ///< set by the runner; the only non-deterministic key
  double real_time_factor = 0.0;  ///< sim_time_s / wall_time_s
  std::vector<RobotMetrics> robots;
};

/// metrics.json (docs/metrics.md). The per-node series is left out unless with_nodes.
nlohmann::json to_json(const RunMetrics& m, bool with_nodes = false);

}  // namespace swarmmap::eval

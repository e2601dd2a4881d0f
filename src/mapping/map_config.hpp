// behaviour.mapping: which map the brain keeps (docs/behaviour.md) and its settings. One table
// (map_config.cpp) reads, writes back and documents every key; a new map kind adds its settings
// there and itself to map_registry.cpp.
#pragma once

#include <string>

#include <yaml-cpp/yaml.h>

#include "core/config.hpp"
#include "mapping/obstacle_points.hpp"

namespace swarmmap::mapping {

struct MapConfig {
  std::string kind = "points";     ///< a name of map_kinds()
  std::string sensors = "front5";  ///< sensor subset name (sensor_subset)
  ObstaclePointConfig points;      ///< .sensors is filled from `sensors` when read
  int every_steps = 1;             ///< insert readings every N control steps
  double cell_m = 0.1;             ///< the thesis workspace matrix's cell (m, run outputs)
  /// Kind occupancy_grid: the grid's cell edge (m) and whether the body's own disc is cleared.
  double grid_cell_m = 0.025;
  bool footprint_free = true;
};

/// Reads a `behaviour.mapping` map strictly (Errors at their line).
MapConfig read_map_config(ConfigNode node);
/// Every setting, defaults included, in reading order.
YAML::Node to_yaml(const MapConfig& config);
/// The keys as a markdown table (docs/behaviour.md).
std::string map_keys_markdown();

}  // namespace swarmmap::mapping

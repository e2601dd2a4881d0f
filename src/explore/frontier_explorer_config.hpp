// Settings of the frontier explorer (frontier_explorer.hpp), read strictly from
// `behaviour.explorer` with `kind: frontier`. Every key, its unit, default and range is listed
// in docs/exploration.md (one table); the reader and the writer below follow that table.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "core/config.hpp"

namespace swarmmap::explore {

/// How a frontier's information gain is measured.
enum class FrontierGain {
  UnknownArea,     ///< unknown area (m^2) within sensor_range_m of the goal cell
  FrontierLength,  ///< frontier size x cell edge (m), explore_lite's measure
};

struct FrontierExplorerConfig {
  // Frontier rules.
  double min_frontier_length_m = 0.1;   ///< frontiers with fewer cells than ceil(len / cell) drop
  double goal_fallback_radius_m = 0.3;  ///< goal search around the centroid when no free cell
                                        ///< next to the frontier is reachable (m)
  // Path cost on the inflated grid (planning/costmap.hpp).
  double robot_radius_m = 0.0485;     ///< inscribed radius: closer to a wall is blocked (m)
  double inflation_radius_m = 0.15;   ///< costmap decay reaches this far (m)
  double cost_scaling_factor = 10.0;  ///< costmap decay rate k (1/m)
  double cost_weight = 1.0;           ///< step cost x (1 + cost_weight * cost / 252)
  double start_snap_radius_m = 0.1;   ///< a robot cell that is blocked searches this far (m)
  // Choice: score = gain_scale * gain - potential_scale * path_cost_m, largest wins.
  FrontierGain gain = FrontierGain::UnknownArea;
  double sensor_range_m = 1.2;   ///< range of the mapping sensor, for UnknownArea (m)
  double gain_scale = 1.0;       ///< per m^2 (UnknownArea) or per m (FrontierLength)
  double potential_scale = 1.0;  ///< per m of path
  /// A reachable frontier whose gain is below this (m^2, or m for FrontierLength) is too small
  /// to drive to: never chosen, and when only such frontiers are left the run ends `explored`.
  /// 0 = every frontier counts.
  double min_gain = 0.0;
  /// The enclosed-unknown test: a frontier cell is enterable when it is Unknown, at least
  /// robot_radius_m from every Occupied cell (below the costmap's inscribed cost) and next to
  /// (4-neighbour) a Free cell that is too. A reachable frontier without an enterable cell is
  /// `enclosed` (its unknown side lies inside a wall or a box, or in the band in front of a wall
  /// face, behind a gap narrower than the robot): never chosen, and when only such frontiers
  /// are left (with unreachable, given-up and too-small ones) the run ends `explored`. With
  /// min_gain > 0 the Unknown cells reachable from the enterable ones (4-connected, each itself
  /// enterable but for the Free neighbour) are counted too, by a flood bounded at min_gain's
  /// cells: a frontier whose enterable unknown holds less than min_gain (a pocket the ring's
  /// cones left amid free space) is `too_small`, whatever its disc's count. 0 = off.
  int enclosed_test = 1;
  // Goals, blacklist, stall.
  double goal_tolerance_m = 0.05;    ///< the goal is reached within this distance (m)
  double blacklist_radius_m = 0.2;   ///< an entry covers goals within this distance (m)
  double blacklist_time_s = 60.0;    ///< an entry expires after this (s)
  int max_goal_attempts = 3;         ///< blacklisted this often at one place: given up for good
  int max_consecutive_failures = 5;  ///< goals in a row not reached: the run ends `stuck`
  double stall_timeout_s = 10.0;     ///< no progress for this long: the goal failed (s)
  double progress_min_m = 0.05;      ///< a decrease of the goal distance that counts (m)
  int progress_min_cells = 10;       ///< newly known cells that count as progress
  double replan_period_s = 1.0;      ///< map read and choice at most this often, absent events (s)
  double time_limit_s = 0.0;         ///< `time_up` after this long (s); 0 = no limit
  // Retiring frontier cells the sensors cannot observe (surface cells, cells behind thin walls,
  // under the sensor's minimum range): a frontier cell within retire_radius_m of the robot, on a
  // line of sight over known-free cells, looked at from retire_looks viewpoints (each at least
  // retire_look_spacing_m or retire_look_turn_rad from the previous) and still unknown, stops
  // being a frontier cell for good. retire_radius_m = 0 turns it off.
  // Off by default: it assumes a sensor that sees all around (a lidar); with a ring of six 25 deg
  // ToF cones the cells between the cones stay unknown near the robot, and retiring them ended a
  // map 1 run `explored` at 88 s with 2.5 % explored (docs/exploration.md).
  double retire_radius_m = 0.0;
  int retire_looks = 3;
  double retire_look_spacing_m = 0.1;
  double retire_look_turn_rad = 0.5;
  // Looking at the frontier on arrival (FrontierExplorerAgent): a sensor ring of narrow cones
  // sees a frontier only when a cone points at it, and a route's last heading need not. On
  // reaching a goal whose frontier's centroid lies more than look_at_frontier_rad off the heading,
  // the robot turns on the spot toward it (at look_wheel_speed_rad_s, for at most look_timeout_s)
  // before the explorer judges the arrival (cleared, or reached without clearing). 0 = off.
  double look_at_frontier_rad = 0.0;
  double look_wheel_speed_rad_s = 5.0;
  double look_timeout_s = 4.0;
  // follow_route 1 (FrontierExplorerAgent): the agent's navigator follows the explorer's own route
  // (known-free cells only, kept robot_radius_m off walls) instead of planning one of its own
  // (which may cut through unknown space), and a route the robot's sensors find blocked ahead
  // fails at once and plugs the explorer's map there (a cell and its neighbours Occupied for the
  // rest of the run): a wall the map has as free (a thin wall a cone sensor's grazing rays
  // cleared) is then closed for the frontier choice, instead of luring it back again and again.
  int follow_route = 0;
};

/// Range and cross-key checks; an Error naming the setting otherwise.
void validate(const FrontierExplorerConfig& config);

/// Reads `behaviour.explorer` (a map with `kind: frontier`) strictly: unknown keys, wrong types
/// and values out of range are Errors naming file, line and key.
FrontierExplorerConfig read_frontier_explorer_config(ConfigNode node);

/// Every key with its value (for scenario.resolved.yaml), `kind: frontier` included.
YAML::Node write_frontier_explorer_config(const FrontierExplorerConfig& config);

/// One row of the key table (the reader's and writer's own), for docs and their test.
struct FrontierConfigKey {
  std::string key;
  std::string default_value;
  std::string range;
  std::string doc;
};
std::vector<FrontierConfigKey> frontier_explorer_config_keys();

}  // namespace swarmmap::explore

#include "explore/frontier_explorer_config.hpp"

#include <cmath>
#include <limits>
#include <string>

#include <fmt/format.h>

#include "core/error.hpp"

namespace swarmmap::explore {

namespace {

// The one table of numeric keys: the reader, the writer and the key list of the docs all walk it,
// so a key cannot be read without being written back and documented.
struct RealKey {
  const char* key;
  double FrontierExplorerConfig::*member;
  double lo, hi;
  const char* doc;
};
struct IntKey {
  const char* key;
  int FrontierExplorerConfig::*member;
  int lo, hi;
  const char* doc;
};

using C = FrontierExplorerConfig;
const RealKey kReal[] = {
    {"min_frontier_length_m", &C::min_frontier_length_m, 0.0, 100.0,
     "frontiers shorter than this (cells x cell edge) are dropped (m)"},
    {"goal_fallback_radius_m", &C::goal_fallback_radius_m, 0.0, 100.0,
     "no reachable free cell next to a frontier: the reachable cell nearest its centroid within "
     "this distance is its goal (m)"},
    {"robot_radius_m", &C::robot_radius_m, 1e-6, 10.0,
     "inscribed radius: cells closer than this to an occupied cell are blocked (m)"},
    {"inflation_radius_m", &C::inflation_radius_m, 1e-6, 10.0,
     "the costmap's cost decays to 0 at this distance from walls (m), >= robot_radius_m"},
    {"cost_scaling_factor", &C::cost_scaling_factor, 0.0, 1e3,
     "decay rate k of the costmap, cost = 252 exp(-k (d - r)) (1/m)"},
    {"cost_weight", &C::cost_weight, 0.0, 1e3,
     "a step into a cell of cost c costs (1 + cost_weight c / 252) times its length"},
    {"start_snap_radius_m", &C::start_snap_radius_m, 0.0, 10.0,
     "a robot cell that is blocked or unknown searches the nearest traversable cell this far (m)"},
    {"sensor_range_m", &C::sensor_range_m, 1e-3, 1e3,
     "range of the mapping sensor; the unknown_area gain counts unknown cells within it (m)"},
    {"gain_scale", &C::gain_scale, 0.0, 1e6, "weight of the gain (per m^2, or per m)"},
    {"min_gain", &C::min_gain, 0.0, 1e6,
     "a reachable frontier gaining less than this (m^2, or m) is too small to go to; only such "
     "left: `explored`"},
    {"potential_scale", &C::potential_scale, 0.0, 1e6, "weight of the path cost (per m)"},
    {"goal_tolerance_m", &C::goal_tolerance_m, 1e-6, 10.0, "the goal is reached this close (m)"},
    {"blacklist_radius_m", &C::blacklist_radius_m, 1e-6, 100.0,
     "a blacklist entry covers goals this close to it (m)"},
    {"blacklist_time_s", &C::blacklist_time_s, 1e-6, 1e9, "a blacklist entry expires after (s)"},
    {"stall_timeout_s", &C::stall_timeout_s, 1e-6, 1e9,
     "no progress for this long and the goal has failed (s)"},
    {"progress_min_m", &C::progress_min_m, 1e-6, 100.0,
     "a decrease of the distance to the goal of this much is progress (m)"},
    {"replan_period_s", &C::replan_period_s, 1e-6, 1e9,
     "the map is read and the frontier chosen at most this often, absent events (s)"},
    {"time_limit_s", &C::time_limit_s, 0.0, 1e9, "the run ends `time_up` after this (s); 0 = none"},
    {"retire_radius_m", &C::retire_radius_m, 0.0, 100.0,
     "a frontier cell this close to the robot on a line of sight over free cells is looked at; "
     "0 = never retire (m)"},
    {"retire_look_spacing_m", &C::retire_look_spacing_m, 1e-6, 100.0,
     "a new look needs the robot this far from the previous look's position (m), or"},
    {"retire_look_turn_rad", &C::retire_look_turn_rad, 1e-6, 10.0,
     "this much turned from the previous look's heading (rad)"},
    {"look_at_frontier_rad", &C::look_at_frontier_rad, 0.0, 3.2,
     "on arrival, a frontier centroid this far off the heading is turned to first; 0 = off (rad)"},
    {"look_wheel_speed_rad_s", &C::look_wheel_speed_rad_s, 1e-3, 1e3,
     "wheel speed of that turn on the spot (rad/s)"},
    {"look_timeout_s", &C::look_timeout_s, 0.0, 1e3, "the turn ends after this at the latest (s)"},
};
const IntKey kInt[] = {
    {"max_goal_attempts", &C::max_goal_attempts, 1, 1000,
     "blacklisted this often at one place, a goal is given up for good"},
    {"max_consecutive_failures", &C::max_consecutive_failures, 1, 100000,
     "this many goals in a row not reached and the run ends `stuck`"},
    {"progress_min_cells", &C::progress_min_cells, 1, 100000000,
     "this many newly known cells is progress"},
    {"follow_route", &C::follow_route, 0, 1,
     "1: the navigator follows the explorer's route; sensed blockages plug the explorer's map"},
    {"enclosed_test", &C::enclosed_test, 0, 1,
     "1: a reachable frontier the robot cannot enter (no unknown cell robot_radius_m off walls "
     "next to such a free cell) is `enclosed`, never chosen; with min_gain, enterable unknown "
     "below it is too small"},
    {"retire_looks", &C::retire_looks, 1, 255,
     "a frontier cell looked at this often and still unknown is retired (no frontier cell again)"},
};

const char* gain_name(FrontierGain g) {
  return g == FrontierGain::FrontierLength ? "frontier_length" : "unknown_area";
}

std::string num(double v) {
  std::string s = std::to_string(v);
  s.erase(s.find_last_not_of('0') + 1);
  if (!s.empty() && s.back() == '.') s.pop_back();
  return s;
}

}  // namespace

void validate(const FrontierExplorerConfig& c) {
  for (const RealKey& k : kReal) {
    const double v = c.*k.member;
    if (!(v >= k.lo && v <= k.hi))
      throw Error(std::string("frontier explorer: ") + k.key + " = " + num(v) + " is outside [" +
                  num(k.lo) + ", " + num(k.hi) + "]");
  }
  for (const IntKey& k : kInt) {
    const int v = c.*k.member;
    if (v < k.lo || v > k.hi)
      throw Error(std::string("frontier explorer: ") + k.key + " = " + std::to_string(v) +
                  " is outside [" + std::to_string(k.lo) + ", " + std::to_string(k.hi) + "]");
  }
  if (c.inflation_radius_m < c.robot_radius_m)
    throw Error("frontier explorer: inflation_radius_m must be >= robot_radius_m");
  if (c.gain_scale + c.potential_scale <= 0)
    throw Error("frontier explorer: gain_scale and potential_scale are both 0 (no choice left)");
  if (c.replan_period_s >= c.stall_timeout_s)
    throw Error(
        "frontier explorer: replan_period_s must be < stall_timeout_s (progress is "
        "measured at each map read)");
}

FrontierExplorerConfig read_frontier_explorer_config(ConfigNode n) {
  n.require_map();
  FrontierExplorerConfig c;
  n.get_choice("kind", "frontier", {"frontier"});
  for (const RealKey& k : kReal) c.*k.member = n.get_in_range(k.key, c.*k.member, k.lo, k.hi);
  for (const IntKey& k : kInt) c.*k.member = n.get_int_in_range(k.key, c.*k.member, k.lo, k.hi);
  c.gain = n.get_choice("gain", gain_name(c.gain), {"unknown_area", "frontier_length"}) ==
                   "frontier_length"
               ? FrontierGain::FrontierLength
               : FrontierGain::UnknownArea;
  n.finish();
  // Cross-key rules name the explorer node's line.
  try {
    validate(c);
  } catch (const Error& e) {
    throw n.error(e.message());
  }
  return c;
}

YAML::Node write_frontier_explorer_config(const FrontierExplorerConfig& c) {
  YAML::Node n;
  n["kind"] = "frontier";
  for (const RealKey& k : kReal) n[k.key] = c.*k.member;
  for (const IntKey& k : kInt) n[k.key] = c.*k.member;
  n["gain"] = gain_name(c.gain);
  return n;
}

std::vector<FrontierConfigKey> frontier_explorer_config_keys() {
  const FrontierExplorerConfig d;
  std::vector<FrontierConfigKey> keys;
  keys.push_back({"kind", "frontier", "frontier", "selects this explorer"});
  for (const RealKey& k : kReal)
    keys.push_back({k.key, num(d.*k.member), fmt::format("[{}, {}]", num(k.lo), num(k.hi)), k.doc});
  for (const IntKey& k : kInt)
    keys.push_back(
        {k.key, std::to_string(d.*k.member), fmt::format("[{}, {}]", k.lo, k.hi), k.doc});
  keys.push_back(
      {"gain", gain_name(d.gain), "unknown_area, frontier_length", "what the gain term measures"});
  return keys;
}

}  // namespace swarmmap::explore

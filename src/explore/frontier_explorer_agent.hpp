// The frontier explorer (frontier_explorer.hpp) behind the Explorer interface (kind `frontier`):
// each control step it asks the FrontierExplorer whether a choice is due, reads the robot's
// occupancy grid only then (a snapshot of every cell the map knows), and turns the decision into
// the agent's terms: a goal for the agent's explore navigator, standing still while the explorer
// waits, or the end of exploring with its reason (explored / time_up / stuck) and where and why.
// A navigator failure on the current goal is reported back once (report_goal_failed), so the
// goal is blacklisted and another chosen. With look_at_frontier_rad > 0, a robot reaching its goal
// first turns on the spot to face the goal's frontier (a ring of narrow cones sees only where
// it points), then the explorer judges the arrival. Robot frame, m, s; it needs the
// `occupancy_grid` map kind (behaviour.mapping.kind), which read_agent_config checks.
#pragma once

#include <cstdint>
#include <vector>

#include "explore/explorer.hpp"
#include "explore/frontier_explorer.hpp"

namespace swarmmap::explore {

class FrontierExplorerAgent final : public Explorer {
 public:
  explicit FrontierExplorerAgent(const FrontierExplorerConfig& config) : fe_(config) {}

  ExplorerOutput explore(const ExplorerInput& input) override;
  const char* kind() const override { return "frontier"; }

  const FrontierExplorer& frontier_explorer() const { return fe_; }
  /// For team coordination (set_team_targets).
  FrontierExplorer& frontier_explorer() { return fe_; }

 private:
  FrontierExplorer fe_;
  mapping::CellStateGrid snapshot_;
  std::uint64_t snapshot_version_ = 0;
  bool have_snapshot_ = false;
  int goal_id_ = 0;              ///< the decision's goal being driven to
  int failure_reported_id_ = 0;  ///< the goal whose navigator failure was reported
  bool ended_ = false;
  // Looking at the frontier on arrival (look_at_frontier_rad).
  Vec2 goal_m_;
  Vec2 centroid_m_;           ///< the current goal's frontier centroid (its Goal event's)
  int centroid_goal_id_ = 0;  ///< the goal whose centroid that is
  int looked_id_ = 0;         ///< the goal whose arrival was looked at
  bool looking_ = false;
  double look_start_s_ = 0.0;
  int arrival_turns_ = 0;
  // follow_route: the route handed out, and the plugs (map frame, m).
  std::vector<Vec2> route_;
  int route_id_ = 0;
  int route_choices_ = -1;  ///< stats().choices when the route was last compared
  std::vector<Vec2> plugs_;
  void plug(mapping::CellStateGrid& snapshot) const;
};

}  // namespace swarmmap::explore

// The frontier explorer (frontier_explorer.hpp) behind the Explorer interface (kind `frontier`):
// each control step it asks the FrontierExplorer whether a choice is due, reads the robot's
// occupancy grid only then (a snapshot of every cell the map knows), and turns the decision into
// the agent's terms: a goal for the agent's explore navigator, standing still while the explorer
// waits, or the end of exploring with its reason (explored / time_up / stuck) and where and why.
// A navigator failure on the current goal is reported back once (report_goal_failed), so the
// goal is blacklisted and another chosen. Robot frame, m, s; it needs the `occupancy_grid` map
// kind (behaviour.mapping.kind), which read_agent_config checks.
#pragma once

#include <cstdint>

#include "explore/explorer.hpp"
#include "explore/frontier_explorer.hpp"

namespace swarmmap::explore {

class FrontierExplorerAgent final : public Explorer {
 public:
  explicit FrontierExplorerAgent(const FrontierExplorerConfig& config) : fe_(config) {}

  ExplorerOutput explore(const ExplorerInput& input) override;
  const char* kind() const override { return "frontier"; }

  const FrontierExplorer& frontier_explorer() const { return fe_; }

 private:
  FrontierExplorer fe_;
  mapping::CellStateGrid snapshot_;
  std::uint64_t snapshot_version_ = 0;
  bool have_snapshot_ = false;
  int goal_id_ = 0;              ///< the decision's goal being driven to
  int failure_reported_id_ = 0;  ///< the goal whose navigator failure was reported
  bool ended_ = false;
};

}  // namespace swarmmap::explore

// A run's team network: the radio every message travels through (sim::RadioMedium, true
// positions: the radio is physics) and, when the mission shares maps, the fusion node (the
// thesis's supervisor, team::FusionCentre) at its fixed position with the address after the
// robots. Each step: deliver() fills the inboxes, robots send(), then the fusion node steps.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "agent/mailbox.hpp"
#include "eval/run_metrics.hpp"
#include "runner/radio_transport.hpp"
#include "runner/run_assembly.hpp"
#include "runner/scenario.hpp"
#include "sim/radio_medium.hpp"
#include "team/fusion_centre.hpp"
#include "team/team_mapping.hpp"

namespace swarmmap::runner {

class TeamNetwork {
 public:
  TeamNetwork(const Scenario& scenario, const RunAssembly& run);

  /// Messages due at t_s reach their receivers; robot i's inbox is inbox(i).
  void deliver(double t_s, const sim::Simulator& sim);
  const agent::Inbox& inbox(int robot) const { return inboxes_[robot]; }
  /// Robot i's messages of this step, sent from where it stands.
  void send(int robot, const agent::Outbox& outbox, double t_s);
  /// The fusion node's step (after the robots'); true when it answered for the first time.
  bool step_fusion(double t_s);

  /// The fusion node, when the mission shares maps.
  const std::optional<team::FusionCentre>& fusion() const { return fusion_; }
  Vec2 fusion_position() const { return fusion_pos_; }
  /// With team.protocol dsct: robot i's team map layer steps after its brain, on its own grid
  /// (the brain's DSCT link and map sharing; its transport is this network's radio).
  void step_team(int robot, double t_s, const agent::Agent& agent);
  bool dsct() const { return !teams_.empty(); }
  team::TeamMapping& team_of(int robot) { return *teams_[robot]; }
  /// The radio's counters, for team missions.
  std::optional<eval::RadioMetrics> metrics() const;

 private:
  int n_;
  bool team_;
  std::optional<team::FusionCentre> fusion_;
  Vec2 fusion_pos_;
  sim::RadioMedium radio_;
  std::vector<agent::Inbox> inboxes_;
  std::vector<Vec2> positions_;
  std::vector<std::unique_ptr<RadioTransport>> transports_;  ///< protocol dsct: one per robot
  std::vector<std::unique_ptr<team::TeamMapping>> teams_;
};

}  // namespace swarmmap::runner

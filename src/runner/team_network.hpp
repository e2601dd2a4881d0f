// A run's team network: the radio every message travels through (sim::RadioMedium, true
// positions: the radio is physics) and, when the mission shares maps, the fusion node (the
// thesis's supervisor, team::FusionCentre) at its fixed position with the address after the
// robots. Each step: deliver() fills the inboxes, robots send(), then the fusion node steps.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "agent/mailbox.hpp"
#include "eval/run_metrics.hpp"
#include "runner/radio_transport.hpp"
#include "runner/run_assembly.hpp"
#include "runner/scenario.hpp"
#include "sim/radio_medium.hpp"
#include "team/frontier_coordination.hpp"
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
  /// (the brain's DSCT link and map sharing; its transport is this network's radio); returns
  /// the protocol's events of the step (the failure metrics are taken from them).
  /// With team.coordination enabled, the robot's frontier coordination steps right after (its
  /// frontiers reported, the master's allocation applied to its explorer as teammates' targets).
  std::vector<team::DsctEvent> step_team(int robot, double t_s, agent::Agent& agent);
  /// The coordination's changes of the last step_team of robot i (exploration_coordinated,
  /// exploration_alone), for events.jsonl.
  std::vector<team::CoordinationEvent> take_coordination_events(int robot);
  /// Robot i's frontier coordination (null without team.coordination).
  const team::FrontierCoordinator* coordination(int robot) const {
    return coord_.empty() ? nullptr : coord_[robot].get();
  }

  /// A failure injected (team.failures) or undone at this step, for events.jsonl.
  struct FailureEvent {
    int robot;         ///< the robot it concerns (-1: every robot, the radio's)
    std::string kind;  ///< failure_robot_dies, failure_robot_back, failure_master_killed, ...
    std::string detail;
  };
  /// Before the step at t_s (before deliver): applies the failures due (deaths, come-backs,
  /// radio windows) and returns what changed.
  std::vector<FailureEvent> apply_failures(double t_s, const RunAssembly& run);
  /// A dead robot neither moves, nor steps its brain, nor sends or receives.
  bool dead(int robot) const { return !dead_.empty() && dead_[robot]; }
  /// metrics.json `failures`, when failures were injected: time to detect, to elect, fused
  /// cells kept across the master change, the dead robot's area re-explored (docs/team.md).
  std::optional<nlohmann::json> failure_metrics(const RunAssembly& run) const;
  /// The alignment attempts (team.unknown_start_poses) of robot i's step, for events.jsonl;
  /// the accepted ones are kept for merge_metrics().
  /// Each attempt's true overlap (the evaluator's: cells the aligned grid knows that another
  /// robot's own grid knows too, both placed by their true start offsets) is kept with it.
  std::vector<team::MergeEvent> take_merge_events(int robot, const RunAssembly& run);
  /// metrics.json `team.merging` (dsct): the alignment attempts, and for each accepted one its
  /// error against the true relative start (the evaluator's; docs/team.md); MLIF counters.
  std::optional<nlohmann::json> merge_metrics(const RunAssembly& run) const;
  bool dsct() const { return !teams_.empty(); }
  team::TeamMapping& team_of(int robot) { return *teams_[robot]; }
  const team::TeamMapping& team_of(int robot) const { return *teams_[robot]; }
  int robots() const { return n_; }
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
  std::vector<std::unique_ptr<team::FrontierCoordinator>> coord_;  ///< team.coordination
  std::vector<std::uint64_t> coord_applied_;        ///< the coordination version each explorer has
  std::vector<std::vector<Vec2>> applied_targets_;  ///< the teammates' targets each explorer has
  std::vector<bool> applied_on_;                    ///< coordinated when they were applied
  std::vector<Vec2> offsets_;                       ///< robot frame origins (common frame)
  std::vector<double> discount_radius_;             ///< each robot's explorer sensor range (m)
  bool unknown_start_poses_ = false;
  struct Merge {
    int master = -1;  ///< the robot whose alignment it was (its frame is the common one)
    team::MergeEvent e;
    std::int64_t true_overlap = -1;  ///< -1: not counted (an inherited fused grid)
  };
  std::vector<Merge> merges_;

  // Failure injection (team.failures).
  struct Death {
    int robot = -1;
    double at_s = -1, back_at_s = -1;
    bool was_master = false;
    double detected_s = -1;
    int detected_by = -1;
    double elected_s = -1;
    int new_master = -1;
    std::int64_t fused_known = -1;      ///< the dead master's fused grid, known cells
    std::int64_t kept = -1;             ///< of them known in the new master's first fused grid
    std::int64_t inherited_known = -1;  ///< the new master's inherited grid, known cells
    std::vector<Vec2> area;             ///< common frame: cells only the dead robot knew
    std::optional<mapping::OccupancyGrid> fused;  ///< the dead master's, at its death
  };
  void kill(int robot, double t_s, double back_at_s, const RunAssembly& run);
  TeamFailuresConfig failures_;
  double timeout_s_ = 0.0;
  std::vector<bool> dead_;
  std::vector<Death> deaths_;
  bool degraded_ = false, partitioned_ = false, master_kill_done_ = false, robot_dies_done_ = false;
  sim::RadioConfig radio_base_;
  std::vector<int> partition_side_;
};

}  // namespace swarmmap::runner

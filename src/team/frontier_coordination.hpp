// The exploration layer of a team robot's brain (issue 12 section 4), on top of its team map
// layer (team/team_mapping.hpp) and over the same link:
// - a member sends its master a FrontierReport every period: where it is and the frontiers it
//   can reach (common frame);
// - the master allocates targets from its own report and its members' fresh ones
//   (team/frontier_allocation.hpp: Burgard et al. 2005's utility discount, ACS visiting order)
//   and broadcasts them as one FrontierAssignment;
// - each robot then knows its own targets and the others': its explorer steers clear of the
//   others' (the same discount, explore::FrontierExplorer::set_team_targets) around each
//   teammate's first target (where it is heading), and keeps its own goal while a teammate's
//   target does not discount that goal's utility below release_utility.
// If the master is lost: an assignment is valid only from the robot's current master, of its
// term, and for stale_after_s; without one the robot explores on its own (its own frontier
// choice on its view of the fused map) until a new master answers and allocates again.
#pragma once

#include <cstdint>
#include <map>
#include <utility>
#include <vector>

#include "core/config_table.hpp"
#include "core/vec2.hpp"
#include "team/frontier_allocation.hpp"
#include "team/team_mapping.hpp"

namespace swarmmap::team {

struct FrontierCoordinationConfig {
  bool enabled = true;         ///< off: every robot explores alone on its team view
  double period_s = 1.0;       ///< reports and allocations this often (s)
  double stale_after_s = 3.0;  ///< an assignment or report older than this is not used (s)
  int max_candidates = 12;     ///< frontiers reported per robot (best first; the packet may cap)
  /// A new assignment forces a robot's explorer to choose again only when its current goal's
  /// utility (1 - the teammates' discount) falls below this; above 1: always (as before).
  double release_utility = 0.5;
  std::size_t packet_bytes = kEspNowPacketBytes;  ///< the link's largest packet (bytes)
  FrontierAllocationConfig allocation = [] {
    FrontierAllocationConfig a;
    // More than any gain (the whole 1.2 m disc unknown is 4.5 m^2): a robot's current goal
    // stays its first target unless a teammate with a better claim took it.
    a.keep_bonus_m2 = 10.0;
    // rule stays best_pair: value_first (the largest place first, each robot driving to its
    // first target) switched goals every 2 s and was not faster on map 1 (docs/study-team.md).
    return a;
  }();
};

/// The keys of `team.coordination` (scenarios; docs/team.md's table comes from it). The
/// allocation's sensor range is the frontier explorer's sensor_range_m, not a key here.
const ConfigTable<FrontierCoordinationConfig>& coordination_config_table();

struct FrontierCoordinationStats {
  std::int64_t reports_sent = 0;
  std::int64_t reports_received = 0;  ///< as master
  std::int64_t allocations = 0;       ///< as master
  std::int64_t assignments_received = 0;
  std::int64_t fallbacks = 0;  ///< times the robot lost its assignment and explored alone
};

/// Coordination changing state, for events.jsonl.
struct CoordinationEvent {
  enum class Kind {
    Coordinated,  ///< the robot follows assignments of master `master` now
    Alone,        ///< no valid assignment: the robot explores on its own
  };
  Kind kind;
  double t_s;
  int master;
};

class FrontierCoordinator {
 public:
  FrontierCoordinator(int id, FrontierCoordinationConfig config);

  /// One brain step after `team`'s at now_s: `mine` is this robot's own report (common frame;
  /// its robot field is ignored). Reads the frontier packets `team` received, sends reports or
  /// assignments.
  void step(double now_s, TeamMapping& team, const RobotFrontiers& mine);

  /// Whether step() at now_s will use `mine` (a report or an allocation is due); a caller whose
  /// report is costly to build passes an empty one otherwise.
  bool due(double now_s) const { return now_s >= next_s_; }
  /// Whether a valid assignment is held (see above): the robot explores coordinated.
  bool coordinated() const { return coordinated_; }
  /// This robot's targets (visiting order), and each other robot's first target, common frame
  /// (m); both empty when not coordinated.
  const std::vector<Vec2>& own_targets() const { return own_; }
  const std::vector<Vec2>& others_targets() const { return others_; }
  /// Bumped whenever own or others' targets change.
  std::uint64_t version() const { return version_; }
  const FrontierCoordinationStats& stats() const { return stats_; }
  const FrontierCoordinationConfig& config() const { return cfg_; }
  std::vector<CoordinationEvent> take_events() { return std::exchange(events_, {}); }

 private:
  void apply(const FrontierAssignment& a, int from_master, double now_s);
  void set_coordinated(bool on, int master, double now_s);

  int id_;
  FrontierCoordinationConfig cfg_;
  double next_s_ = 0.0;
  struct Heard {
    RobotFrontiers report;
    double t_s = 0.0;
  };
  std::map<int, Heard> reports_;  ///< as master: each member's last report
  /// As master (value_first): each robot's first target of the last allocation, and how near
  /// a reported frontier must lie to be that place (m; the explorer's blacklist radius).
  std::map<int, Vec2> last_first_;
  static constexpr double kClaimRadiusM = 0.2;
  // The assignment held.
  bool have_ = false;
  int from_master_ = -1;
  std::uint32_t term_ = 0;
  double received_s_ = 0.0;
  FrontierAssignment held_;
  bool coordinated_ = false;
  std::vector<Vec2> own_, others_;
  std::uint64_t version_ = 0;
  FrontierCoordinationStats stats_;
  std::vector<CoordinationEvent> events_;
};

/// The wire's fixed-point form of a report (mm, cm^2, cm; saturating) and back.
FrontierReport to_wire(const RobotFrontiers& r, std::size_t max_candidates);
RobotFrontiers from_wire(const FrontierReport& r, int robot);

}  // namespace swarmmap::team

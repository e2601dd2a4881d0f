// One robot's team map layer over DSCT (issue 12 sections 2-3, known start poses): what a brain
// runs to share its occupancy grid with the star. Each step it runs the robot's TeamLink, then:
// - as a member: sends its own grid to the master as deltas (MapSender), keeps the replica of
//   the master's fused grid (MapReceiver) and acknowledges both ways;
// - as master: keeps replicas of the members' grids, fuses its own grid and theirs with
//   team::fuse_log_odds every fuse period (each grid placed at its robot's known start offset in
//   the common frame), and sends the fused grid back to every member as deltas;
// - on BecameMaster: inherits its replica of the previous master's fused grid. The inherited
//   cells stay where the live grids know nothing (adding them again to the grids they came from
//   would count that evidence twice), so a master change keeps the fused map's known cells.
#pragma once

#include <cstdint>
#include <deque>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/pose2.hpp"
#include "core/vec2.hpp"
#include "mapping/map_alignment.hpp"
#include "mapping/occupancy_grid.hpp"
#include "team/dsct.hpp"
#include "team/fusion_sums.hpp"
#include "team/map_sync.hpp"
#include "team/mlif.hpp"
#include "team/team_link.hpp"
#include "team/transport.hpp"

namespace swarmmap::team {

struct TeamMappingConfig {
  DsctConfig dsct;
  double fuse_period_s = 1.0;  ///< the master fuses this often (s)
  double resend_s = 2.0;       ///< an unacknowledged delta is sent again after this (s)
  /// A member sends its grid's delta to the master at most this often (s; 0: whenever the last
  /// one was acknowledged, about every second step). The master reads the members' grids only
  /// when it fuses (fuse_period_s), so 1 s sends 38x fewer bytes and makes 20 robots 3x faster
  /// (docs/team.md "Scale"), but the mission's fused map is then up to a period staler and in the
  /// one run measured it explored worse: 0 until a multi-seed study shows it costs nothing.
  double share_period_s = 0.0;
  mapping::OccupancyGridConfig grid;  ///< the team's cell size and limits (every robot's)
  /// Unknown start poses (issue 12 section 3): the start offsets are ignored; the master's own
  /// frame is the common frame, and each member's grid joins the fusion only once
  /// mapping::MapAligner has placed it in that frame against the fused grid (Birk & Carpin's
  /// acceptance test). A rejected member is tried again every align_retry_s as the maps grow;
  /// each attempt is a MergeEvent. An inherited fused grid (a master change) is aligned to the
  /// new master's grid the same way, and dropped when rejected.
  bool unknown_start_poses = false;
  mapping::MapAlignmentConfig alignment;
  double align_retry_s = 10.0;  ///< a rejected alignment is tried again after this (s)
  /// A member is merged only when this many successive attempts (align_retry_s apart, as the
  /// maps grow) each pass the aligner's tests and place it within alignment.distinct_m and
  /// alignment.distinct_rad of the previous one: a placement that is right stays put as both
  /// maps grow, a look-alike one drifts or fails (1: the first passing attempt merges).
  int align_confirmations = 1;
  /// MLIF (team/mlif.hpp) on every fusion by the master: (a) a dropped member's grid stays in
  /// the fusion and the cells only departed robots know fade over age_out_s (then its grid
  /// leaves the fusion); (b) members send their position (PoseReport) every pose_period_s, and
  /// Occupied cells that appeared under any robot's body (its positions of the last
  /// body_trail_s, the master's own included) and were not hit again once it moved on are
  /// cleared; (c) Occupied components below min_speck_cells are removed (1: none).
  bool mlif = false;
  MlifConfig mlif_config;
  double pose_period_s = 0.5;  ///< a member reports its position this often (s)
  /// Positions this recent count as a body (s): a reading of a teammate reaches the fused grid
  /// up to a fuse period plus a delta's round trip after it was taken.
  double body_trail_s = 3.0;
};

/// One alignment attempt by the master (unknown start poses).
struct MergeEvent {
  double t_s = 0.0;
  int robot = -1;          ///< the member whose grid (or the old master whose fused grid)
  bool inherited = false;  ///< the inherited fused grid, not a member's own
  bool accepted = false;
  double omega = 0.0;  ///< Birk & Carpin's acceptance index
  Pose2 transform;     ///< the grid's frame in the master's (m, rad)
  std::int64_t overlap_cells = 0;
  std::string reason;  ///< why it was rejected ("" when accepted)
};

struct TeamMappingStats {
  std::int64_t fusions = 0;                 ///< fused grids computed (as master)
  std::int64_t fragments_sent = 0;          ///< map fragments handed to the link
  std::int64_t inherited_known_cells = -1;  ///< known cells of the fused grid inherited (-1 none)
  std::int64_t alignments = 0;              ///< alignment attempts (unknown start poses)
  std::int64_t alignments_accepted = 0;
  // MLIF (as master), summed over fusions: cells changed by each layer.
  std::int64_t mlif_aged_cells = 0;
  std::int64_t mlif_body_cells = 0;
  std::int64_t mlif_speck_cells = 0;
  std::int64_t pose_reports_sent = 0;
};

class TeamMapping {
 public:
  /// `start_offsets[id]`: robot id's frame origin in the common frame (m; the known start poses,
  /// every robot's first GPS fix). The transport outlives this object.
  TeamMapping(Transport& transport, int id, std::vector<Vec2> start_offsets,
              TeamMappingConfig config, double start_s);

  /// One brain step at now_s; `own` is this robot's grid (robot frame).
  void step(double now_s, const mapping::OccupancyGrid& own);
  /// The same, with this robot's position in its own frame (m; the brain's estimate), which the
  /// MLIF body layer uses (sent to the master as a member, kept as master).
  void step(double now_s, const mapping::OccupancyGrid& own, std::optional<Vec2> own_position);

  /// The team's fused grid as this robot knows it (common frame): its own fusion as master,
  /// else its replica of its master's, else nothing yet.
  const mapping::OccupancyGrid* fused() const;
  const TeamLink& link() const { return link_; }
  /// Sends a packet of another layer (frontier reports and assignments) over this robot's link.
  bool send(int to_address, Payload payload) { return link_.send(to_address, std::move(payload)); }
  /// The packets of other layers received since the last call (not map fragments or acks).
  std::vector<Received> take_other_packets() { return std::exchange(other_, {}); }
  /// The transport address of team member `id` (-1 when not in the member list).
  int address_of(int id) const;
  const DsctNode& node() const { return link_.node(); }
  /// The protocol's events since the last call (BecameMaster, MemberDropped, ...).
  std::vector<DsctEvent> take_events() { return std::exchange(events_, {}); }
  /// The alignment attempts since the last call (unknown start poses only).
  std::vector<MergeEvent> take_merge_events() { return std::exchange(merge_events_, {}); }
  /// Member id -> its frame in this master's frame, once accepted (unknown start poses).
  const std::map<int, Pose2>& alignments() const { return aligned_; }
  const TeamMappingStats& stats() const { return stats_; }
  const MapReceiver& receiver() const { return rx_; }

 private:
  void fuse(const mapping::OccupancyGrid& own, double now_s);
  void align_members(const mapping::OccupancyGrid& own, double now_s);
  void align_inherited(const mapping::OccupancyGrid& own, int from, double now_s);
  void send_fragments(int to_address, std::vector<MapFragment> fragments);
  /// Robot id's frame in the fused grid's frame, when known (known start offset, or accepted
  /// alignment with unknown start poses; the master's own frame is the identity then).
  std::optional<Pose2> frame_of(int id) const;
  void remember_position(int id, double now_s, Vec2 p);
  void filter(mapping::OccupancyGrid& live, const std::vector<mapping::GridInFrame>& grids,
              const std::vector<int>& ids, double now_s);

  TeamLink link_;
  int id_;
  std::vector<Vec2> offsets_;
  TeamMappingConfig cfg_;
  MapSender own_tx_;    ///< own grid to the master
  MapSender fused_tx_;  ///< fused grid to the members (as master)
  MapReceiver rx_;      ///< replicas: members' grids (as master), the master's fused grid
  mapping::OccupancyGrid fused_;
  /// The fusion's sums kept from one fusion to the next (without MLIF): fused_ holds their
  /// clamped values (or the inherited grid's where they are 0) after every fusion.
  FusionSums sums_;
  bool have_fused_ = false;
  std::optional<mapping::OccupancyGrid> inherited_;
  double next_fuse_s_ = 0.0;
  int last_master_ = -1;
  std::vector<DsctEvent> events_;
  std::vector<Received> other_;  ///< packets of other layers, for take_other_packets
  TeamMappingStats stats_;
  // Unknown start poses: accepted placements, next attempt times, the aligner's buffers.
  std::map<int, Pose2> aligned_;
  std::map<int, double> next_align_s_;
  /// Per member: the last attempt's passing placement and how many successive attempts agreed.
  std::map<int, std::pair<Pose2, int>> pending_;
  std::optional<mapping::MapAligner> aligner_;
  std::vector<MergeEvent> merge_events_;
  // MLIF: dropped members and when (master), recent positions of every robot (own frames), the
  // body layer's tags.
  std::map<int, double> departed_;
  std::map<int, std::deque<std::pair<double, Vec2>>> trail_;
  std::optional<TeammateBodyFilter> body_;
  double next_pose_s_ = 0.0;
};

}  // namespace swarmmap::team

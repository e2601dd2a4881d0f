// Map sharing over a lossy link, on top of map deltas (team/map_delta.hpp): a MapSender keeps,
// per teammate, the last map version that teammate acknowledged and sends it the delta since
// then (all of the map the first time); a MapReceiver reassembles the fragments of each sender,
// applies each complete delta to its replica of that sender's grid and answers with an Ack of
// the version. A lost fragment loses its delta: the next send (after the resend period) carries
// everything since the last acknowledged version again, so the replica catches up exactly.
#pragma once

#include <map>
#include <optional>
#include <vector>

#include "mapping/occupancy_grid.hpp"
#include "team/map_delta.hpp"
#include "team/packet.hpp"

namespace swarmmap::team {

class MapSender {
 public:
  /// `period_s`: a delta goes to a peer at most this often (s; 0: whenever the last one was
  /// acknowledged). A member's grid changes every sensor step, but the master uses it only when
  /// it fuses, so sending it more often than the fuse period sends the same chunks again and
  /// again (docs/team.md "Scale").
  explicit MapSender(std::size_t packet_bytes = kEspNowPacketBytes, double resend_s = 2.0,
                     double period_s = 0.0)
      : packet_bytes_(packet_bytes), resend_s_(resend_s), period_s_(period_s) {}

  /// The fragments to send `peer` at now_s: the delta of `grid` since its last acknowledged
  /// version, when the grid has changed since then, nothing was sent to it in the last
  /// resend period (awaiting an ack) and the last send is at least the period old. Empty
  /// otherwise.
  std::vector<MapFragment> due(int peer, const mapping::OccupancyGrid& grid, double now_s);
  /// An Ack from `peer`.
  void on_ack(int peer, const Ack& ack);
  /// The version `peer` last acknowledged (0: none).
  std::uint64_t acked(int peer) const;
  /// Forgets a peer (it left the star): the next time it is sent everything.
  void forget(int peer) { peers_.erase(peer); }

 private:
  struct Peer {
    std::uint64_t acked = 0;
    std::uint64_t sent_version = 0;
    double sent_s = -1e300;
  };
  std::size_t packet_bytes_;
  double resend_s_;
  double period_s_;
  std::map<int, Peer> peers_;
  // The fragments made in this step, by base version: a master sends one fused grid to many
  // members that mostly acknowledged the same version, and the delta (its zlib compression is
  // the team layer's main cost with 20 robots, docs/team.md "Scale") is made once per base.
  // Valid for one grid and time only, so a changed grid is never sent from the cache.
  const mapping::OccupancyGrid* cache_grid_ = nullptr;
  std::uint64_t cache_version_ = 0;
  double cache_s_ = -1e300;
  std::map<std::uint64_t, std::vector<MapFragment>> cache_;
};

class MapReceiver {
 public:
  /// Replicas are made with `grid_config` (the team's grid settings: cell size and clamping).
  explicit MapReceiver(mapping::OccupancyGridConfig grid_config = {},
                       ReassemblyConfig reassembly = {})
      : grid_config_(grid_config), reassembler_(reassembly) {}

  /// A fragment from robot `sender`; the Ack to send back when it completed a delta that was
  /// applied to the replica.
  std::optional<Ack> on_fragment(int sender, const MapFragment& f, double now_s);
  /// The replica of a sender's grid, if anything arrived from it.
  const mapping::OccupancyGrid* replica(int sender) const;
  const std::map<int, mapping::OccupancyGrid>& replicas() const { return replicas_; }
  const ReassemblyStats& reassembly_stats() const { return reassembler_.stats(); }
  /// Complete deltas refused by the replica (another cell size).
  std::int64_t refused() const { return refused_; }
  /// Complete deltas not applied: from a base the replica lacks, or older than it.
  std::int64_t gaps() const { return gaps_; }
  /// The sender's version the replica holds (0: none).
  std::uint32_t applied(int sender) const {
    const auto it = applied_.find(sender);
    return it == applied_.end() ? 0 : it->second;
  }

 private:
  mapping::OccupancyGridConfig grid_config_;
  DeltaReassembler reassembler_;
  std::map<int, mapping::OccupancyGrid> replicas_;
  std::map<int, std::uint32_t> applied_;
  std::int64_t refused_ = 0;
  std::int64_t gaps_ = 0;
};

}  // namespace swarmmap::team

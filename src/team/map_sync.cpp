#include "team/map_sync.hpp"

#include <algorithm>

namespace swarmmap::team {

std::vector<MapFragment> MapSender::due(int peer, const mapping::OccupancyGrid& grid,
                                        double now_s) {
  Peer& p = peers_[peer];
  if (grid.version() <= p.acked) return {};
  // Sent and not yet acknowledged: wait for the ack a resend period before sending again.
  if (p.sent_version > p.acked && now_s - p.sent_s < resend_s_) return {};
  if (now_s - p.sent_s < period_s_ - 1e-9) return {};
  p.sent_version = grid.version();
  p.sent_s = now_s;
  if (cache_grid_ != &grid || cache_version_ != grid.version() || cache_s_ != now_s) {
    cache_.clear();
    cache_grid_ = &grid;
    cache_version_ = grid.version();
    cache_s_ = now_s;
  }
  auto it = cache_.find(p.acked);
  if (it == cache_.end())
    it = cache_.emplace(p.acked, fragment_delta(make_delta(grid, p.acked), packet_bytes_)).first;
  return it->second;
}

void MapSender::on_ack(int peer, const Ack& ack) {
  if (ack.of != PacketType::MapFragment) return;
  Peer& p = peers_[peer];
  // The ack says what the peer holds, even when that is less than before (it restarted, or
  // missed a delta): the next delta starts there. Only versions this sender sent count.
  if (ack.value <= p.sent_version) p.acked = ack.value;
}

std::uint64_t MapSender::acked(int peer) const {
  const auto it = peers_.find(peer);
  return it == peers_.end() ? 0 : it->second.acked;
}

std::optional<Ack> MapReceiver::on_fragment(int sender, const MapFragment& f, double now_s) {
  reassembler_.expire(now_s);
  std::optional<MapDelta> d = reassembler_.add(sender, f, now_s);
  if (!d) return std::nullopt;
  std::uint32_t& applied = applied_[sender];
  // A delta from a base this replica does not have would leave holes; an older one than the
  // replica would roll cells back. Either way the ack tells the sender where the replica is.
  if (d->base_version > applied || d->version <= applied) {
    ++gaps_;
    return Ack{PacketType::MapFragment, applied};
  }
  auto it = replicas_.find(sender);
  if (it == replicas_.end())
    it = replicas_.emplace(sender, mapping::OccupancyGrid(grid_config_)).first;
  if (!apply_delta(*d, it->second)) {
    ++refused_;
    return std::nullopt;
  }
  applied = d->version;
  return Ack{PacketType::MapFragment, d->version};
}

const mapping::OccupancyGrid* MapReceiver::replica(int sender) const {
  const auto it = replicas_.find(sender);
  return it == replicas_.end() ? nullptr : &it->second;
}

}  // namespace swarmmap::team

// One robot's end of the team network: its DSCT state machine (team/dsct.hpp) bound to a
// Transport. Each step it receives every datagram, decodes it (bad packets are counted in
// decode_stats() and dropped), hands the membership packets to the protocol and keeps the others
// (map fragments, acks) for the map-sharing layer (take_packets), then steps the protocol and
// sends what it produced, stamping each packet with this robot's id and the next sequence number.
#pragma once

#include <cstdint>
#include <vector>

#include "team/dsct.hpp"
#include "team/packet.hpp"
#include "team/transport.hpp"

namespace swarmmap::team {

/// A packet that is not the protocol's, with the transport address it came from.
struct Received {
  int from = -1;
  Packet packet;
};

struct LinkStats {
  std::int64_t packets_sent = 0, bytes_sent = 0, refused = 0;
  std::int64_t packets_received = 0, bytes_received = 0;
};

class TeamLink {
 public:
  TeamLink(Transport& transport, int id, DsctConfig config, double start_s);

  /// Receive, decode, run the protocol, send: one step at now_s.
  void step(double now_s);
  /// Sends a packet of another layer (map fragments, acks) now; false when the transport refuses.
  bool send(int to, Payload payload);

  DsctNode& node() { return node_; }
  const DsctNode& node() const { return node_; }
  /// The non-protocol packets received since the last call.
  std::vector<Received> take_packets() { return std::exchange(other_, {}); }
  const DecodeStats& decode_stats() const { return decode_; }
  const LinkStats& stats() const { return stats_; }

 private:
  Transport& transport_;
  DsctNode node_;
  std::uint32_t sequence_ = 0;
  DecodeStats decode_;
  LinkStats stats_;
  std::vector<Datagram> inbox_;
  std::vector<Received> other_;
};

}  // namespace swarmmap::team

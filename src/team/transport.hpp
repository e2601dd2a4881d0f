// The team's transport (DESIGN.md, team module): bytes to an address or to everyone in reach, and
// the bytes that arrived. Implementations: the simulated radio (runner/radio_transport.hpp, over
// sim::RadioMedium), an in-memory network for tests and for running many protocol instances
// without a simulator (team/loopback_network.hpp), and later DDS. Nothing but bytes crosses it:
// the brains encode and decode packets themselves (team/packet.hpp).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace swarmmap::team {

/// One packet as it arrived: who sent it (transport address) and to whom (-1: broadcast).
struct Datagram {
  int from = -1;
  int to = -1;
  std::vector<std::uint8_t> bytes;
};

class Transport {
 public:
  static constexpr int kBroadcast = -1;
  virtual ~Transport() = default;
  /// This endpoint's address.
  virtual int address() const = 0;
  /// The largest datagram it carries (bytes); larger ones are refused by send().
  virtual std::size_t packet_bytes() const = 0;
  /// Queues bytes for `to` (an address, or kBroadcast); false when refused (too large).
  /// Delivery is never promised: the medium may lose, delay or reorder.
  virtual bool send(int to, const std::vector<std::uint8_t>& bytes) = 0;
  /// Appends every datagram that arrived since the last call, in arrival order.
  virtual void receive(std::vector<Datagram>& out) = 0;
};

}  // namespace swarmmap::team

#include "team/team_link.hpp"

namespace swarmmap::team {

TeamLink::TeamLink(Transport& transport, int id, DsctConfig config, double start_s)
    : transport_(transport), node_(id, transport.address(), config, start_s) {}

bool TeamLink::send(int to, Payload payload) {
  const Packet p{static_cast<std::uint16_t>(node_.id()), sequence_++, std::move(payload)};
  const std::vector<std::uint8_t> bytes = encode(p);
  if (!transport_.send(to, bytes)) {
    ++stats_.refused;
    return false;
  }
  ++stats_.packets_sent;
  stats_.bytes_sent += static_cast<std::int64_t>(bytes.size());
  return true;
}

void TeamLink::step(double now_s) {
  inbox_.clear();
  transport_.receive(inbox_);
  for (const Datagram& d : inbox_) {
    ++stats_.packets_received;
    stats_.bytes_received += static_cast<std::int64_t>(d.bytes.size());
    std::optional<Packet> p = decode(d.bytes, transport_.packet_bytes(), decode_);
    if (!p) continue;
    // Membership packets go to the protocol; maps, acks, poses and frontiers to the
    // layers above.
    if (p->type() == PacketType::MapFragment || p->type() == PacketType::Ack ||
        p->type() == PacketType::FrontierReport || p->type() == PacketType::FrontierAssignment ||
        p->type() == PacketType::PoseReport) {
      other_.push_back({d.from, std::move(*p)});
    } else {
      node_.receive(*p, d.from, now_s);
    }
  }
  for (Outgoing& o : node_.step(now_s)) send(o.to, std::move(o.payload));
}

}  // namespace swarmmap::team

#include "runner/radio_transport.hpp"

namespace swarmmap::runner {

void RadioTransport::accept(const std::vector<Message>& inbox) {
  for (const Message& m : inbox)
    if (m.topic == kTopicTeam && (m.to == address_ || m.to < 0))
      inbox_.push_back({m.from, m.to, m.payload});
}

bool RadioTransport::send(int to, const std::vector<std::uint8_t>& bytes) {
  if (bytes.size() > packet_bytes_) {
    ++refused_;
    return false;
  }
  radio_->send(Message{address_, to, kTopicTeam, bytes}, position_, now_s_);
  return true;
}

void RadioTransport::receive(std::vector<team::Datagram>& out) {
  for (team::Datagram& d : inbox_) out.push_back(std::move(d));
  inbox_.clear();
}

}  // namespace swarmmap::runner

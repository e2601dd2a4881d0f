// The simulated radio as a team::Transport: one endpoint per robot over the run's
// sim::RadioMedium. Team packets travel as Messages of topic kTopicTeam (the thesis's own
// messages keep their topics), sent from where the robot stands at the time the network last set
// (set_now); what the medium delivers to the robot is handed over with accept() and read by the
// robot's TeamLink with receive().
#pragma once

#include <vector>

#include "core/message.hpp"
#include "core/vec2.hpp"
#include "sim/radio_medium.hpp"
#include "team/transport.hpp"

namespace swarmmap::runner {

inline constexpr const char* kTopicTeam = "team";

class RadioTransport : public team::Transport {
 public:
  RadioTransport(sim::RadioMedium& radio, int address, std::size_t packet_bytes)
      : radio_(&radio), address_(address), packet_bytes_(packet_bytes) {}

  /// Where this robot stands and the time, for what it sends next (true pose: the radio is
  /// physics).
  void set_now(Vec2 position, double now_s) {
    position_ = position;
    now_s_ = now_s;
  }
  /// Takes the team messages of a delivered inbox (other topics are left to their readers).
  void accept(const std::vector<Message>& inbox);

  int address() const override { return address_; }
  std::size_t packet_bytes() const override { return packet_bytes_; }
  bool send(int to, const std::vector<std::uint8_t>& bytes) override;
  void receive(std::vector<team::Datagram>& out) override;
  std::int64_t refused() const { return refused_; }

 private:
  sim::RadioMedium* radio_;
  int address_;
  std::size_t packet_bytes_;
  Vec2 position_;
  double now_s_ = 0.0;
  std::vector<team::Datagram> inbox_;
  std::int64_t refused_ = 0;
};

}  // namespace swarmmap::runner

// An in-memory network of Transport endpoints, deterministic, for protocol tests and for running
// many team brains without a simulator: addresses 0 .. n - 1, a fixed latency, a loss probability
// (seeded stream), and a script of failures: a node switched off (it neither sends nor receives,
// as a dead robot) and links cut (a partition). Messages sent at t are delivered by the first
// advance(now) with now >= t + latency; a link's state is checked at delivery.
#pragma once

#include <cstdint>
#include <vector>

#include "core/rng.hpp"
#include "team/transport.hpp"

namespace swarmmap::team {

struct LoopbackStats {
  std::int64_t sent = 0, delivered = 0, lost = 0, refused = 0;
  std::int64_t cut = 0;   ///< receivers on the other side of a cut link
  std::int64_t dead = 0;  ///< sends from or deliveries to a node switched off
};

class LoopbackNetwork {
 public:
  LoopbackNetwork(int nodes, Rng rng, double latency_s = 0.0, std::size_t packet_bytes = 250);
  // Endpoints point back at their network: it stays where it was made.
  LoopbackNetwork(const LoopbackNetwork&) = delete;
  LoopbackNetwork& operator=(const LoopbackNetwork&) = delete;

  Transport& endpoint(int address) { return endpoints_[static_cast<std::size_t>(address)]; }
  int size() const { return static_cast<int>(endpoints_.size()); }

  /// The current time for sends (endpoints stamp what they send with it).
  void set_time(double now_s) { now_s_ = now_s; }
  /// Delivers everything due at now_s (and sets the time).
  void advance(double now_s);

  void set_loss(double probability) { loss_ = probability; }
  void set_alive(int address, bool alive) { alive_[static_cast<std::size_t>(address)] = alive; }
  bool alive(int address) const { return alive_[static_cast<std::size_t>(address)]; }
  /// Cuts (false) or restores (true) the link between a and b, both directions.
  void set_link(int a, int b, bool up);
  /// Cuts every link between the two groups (a partition); heal() restores all links.
  void partition(const std::vector<int>& group_a, const std::vector<int>& group_b);
  void heal();
  bool link_up(int a, int b) const { return up_[index(a, b)]; }
  const LoopbackStats& stats() const { return stats_; }

 private:
  class Endpoint : public Transport {
   public:
    Endpoint(LoopbackNetwork* net, int address) : net_(net), address_(address) {}
    int address() const override { return address_; }
    std::size_t packet_bytes() const override { return net_->packet_bytes_; }
    bool send(int to, const std::vector<std::uint8_t>& bytes) override {
      return net_->send(address_, to, bytes);
    }
    void receive(std::vector<Datagram>& out) override;
    std::vector<Datagram> inbox;

   private:
    LoopbackNetwork* net_;
    int address_;
  };
  struct InFlight {
    double due_s;
    Datagram d;
  };
  bool send(int from, int to, const std::vector<std::uint8_t>& bytes);
  void offer(const Datagram& d, int to);
  std::size_t index(int a, int b) const {
    return static_cast<std::size_t>(a) * endpoints_.size() + static_cast<std::size_t>(b);
  }

  std::vector<Endpoint> endpoints_;
  Rng rng_;
  double latency_s_;
  std::size_t packet_bytes_;
  double loss_ = 0.0;
  double now_s_ = 0.0;
  std::vector<bool> alive_;
  std::vector<bool> up_;
  std::vector<InFlight> queue_;  ///< in send order; the latency is fixed, so also in due order
  LoopbackStats stats_;
};

}  // namespace swarmmap::team

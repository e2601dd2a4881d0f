#include "team/loopback_network.hpp"

namespace swarmmap::team {

LoopbackNetwork::LoopbackNetwork(int nodes, Rng rng, double latency_s, std::size_t packet_bytes)
    : rng_(rng),
      latency_s_(latency_s),
      packet_bytes_(packet_bytes),
      alive_(static_cast<std::size_t>(nodes), true),
      up_(static_cast<std::size_t>(nodes) * static_cast<std::size_t>(nodes), true) {
  endpoints_.reserve(static_cast<std::size_t>(nodes));
  for (int i = 0; i < nodes; ++i) endpoints_.emplace_back(this, i);
}

void LoopbackNetwork::Endpoint::receive(std::vector<Datagram>& out) {
  for (Datagram& d : inbox) out.push_back(std::move(d));
  inbox.clear();
}

void LoopbackNetwork::set_link(int a, int b, bool up) {
  up_[index(a, b)] = up;
  up_[index(b, a)] = up;
}

void LoopbackNetwork::partition(const std::vector<int>& group_a, const std::vector<int>& group_b) {
  for (int a : group_a)
    for (int b : group_b) set_link(a, b, false);
}

void LoopbackNetwork::heal() {
  up_.assign(up_.size(), true);
}

bool LoopbackNetwork::send(int from, int to, const std::vector<std::uint8_t>& bytes) {
  if (bytes.size() > packet_bytes_) {
    ++stats_.refused;
    return false;
  }
  ++stats_.sent;
  if (!alive(from)) {
    ++stats_.dead;  // a dead robot's radio is silent
    return true;
  }
  queue_.push_back({now_s_ + latency_s_, {from, to, bytes}});
  return true;
}

void LoopbackNetwork::offer(const Datagram& d, int to) {
  if (to < 0 || to >= size() || to == d.from) return;
  if (!alive(to)) {
    ++stats_.dead;
    return;
  }
  if (!link_up(d.from, to)) {
    ++stats_.cut;
    return;
  }
  if (loss_ > 0 && rng_.bernoulli(loss_)) {
    ++stats_.lost;
    return;
  }
  ++stats_.delivered;
  endpoints_[static_cast<std::size_t>(to)].inbox.push_back(d);
}

void LoopbackNetwork::advance(double now_s) {
  now_s_ = now_s;
  std::size_t n = 0;
  while (n < queue_.size() && queue_[n].due_s <= now_s + 1e-12) ++n;
  for (std::size_t k = 0; k < n; ++k) {
    const Datagram& d = queue_[k].d;
    if (d.to >= 0) {
      offer(d, d.to);
    } else {
      for (int i = 0; i < size(); ++i) offer(d, i);
    }
  }
  queue_.erase(queue_.begin(), queue_.begin() + static_cast<std::ptrdiff_t>(n));
}

}  // namespace swarmmap::team

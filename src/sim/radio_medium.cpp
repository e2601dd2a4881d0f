#include "sim/radio_medium.hpp"

#include <algorithm>

namespace swarmmap::sim {

RadioMedium::RadioMedium(RadioConfig config, Rng rng) : cfg_(config), rng_(rng) {}

void RadioMedium::send(const Message& m, Vec2 from_position, double now_s) {
  ++stats_.sent;
  queue_.push_back({now_s + cfg_.latency_s, seq_++, from_position, m});
}

void RadioMedium::deliver(double now_s, const std::vector<Vec2>& positions,
                          std::vector<std::vector<Message>>& inboxes) {
  if (queue_.empty()) return;
  inboxes.resize(positions.size());
  // Stable: due time first, send order second (the queue is in send order already).
  std::stable_sort(queue_.begin(), queue_.end(),
                   [](const InFlight& a, const InFlight& b) { return a.due_s < b.due_s; });
  std::size_t n = 0;
  while (n < queue_.size() && queue_[n].due_s <= now_s + 1e-12) ++n;
  for (std::size_t k = 0; k < n; ++k) {
    const InFlight& f = queue_[k];
    auto offer = [&](int node) {
      if (node < 0 || node >= static_cast<int>(positions.size())) return;
      if (distance(f.from_position, positions[node]) > cfg_.range_m) {
        ++stats_.out_of_range;
        return;
      }
      if (cfg_.loss_probability > 0 && rng_.bernoulli(cfg_.loss_probability)) {
        ++stats_.lost;
        return;
      }
      ++stats_.delivered;
      inboxes[node].push_back(f.message);
    };
    if (f.message.to >= 0) {
      offer(f.message.to);
    } else {
      for (int i = 0; i < static_cast<int>(positions.size()); ++i)
        if (i != f.message.from) offer(i);
    }
  }
  queue_.erase(queue_.begin(), queue_.begin() + static_cast<std::ptrdiff_t>(n));
}

}  // namespace swarmmap::sim

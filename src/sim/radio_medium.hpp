// The simulated radio: messages between nodes (robots and fixed nodes such as a fusion centre)
// with a range, a loss probability and a latency, as scenario settings. The defaults reach
// everywhere at once, as Webots's serial Emitter/Receiver channel did in the thesis. It uses the
// true node positions (the medium is physics, so it belongs to the simulator).
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include "core/message.hpp"
#include "core/rng.hpp"
#include "core/vec2.hpp"

namespace swarmmap::sim {

struct RadioConfig {
  double range_m = std::numeric_limits<double>::infinity();  ///< sender-receiver distance limit
  double loss_probability = 0.0;                             ///< per receiver, independent
  double latency_s = 0.0;                                    ///< delivery delay
};

struct RadioStats {
  std::int64_t sent = 0, delivered = 0, lost = 0, out_of_range = 0;
};

class RadioMedium {
 public:
  RadioMedium(RadioConfig config, Rng rng);

  /// Queues a message sent at now_s by node m.from standing at `from_position`.
  void send(const Message& m, Vec2 from_position, double now_s);
  /// Delivers the messages due at now_s: inboxes[i] gets what node i receives, nodes placed at
  /// positions[i]. A broadcast goes to every node but the sender. Order: by due time, then by
  /// send order, so delivery is deterministic.
  void deliver(double now_s, const std::vector<Vec2>& positions,
               std::vector<std::vector<Message>>& inboxes);
  const RadioStats& stats() const { return stats_; }
  std::size_t in_flight() const { return queue_.size(); }

 private:
  struct InFlight {
    double due_s;
    std::uint64_t seq;
    Vec2 from_position;
    Message message;
  };
  RadioConfig cfg_;
  Rng rng_;
  std::vector<InFlight> queue_;
  std::uint64_t seq_ = 0;
  RadioStats stats_;
};

}  // namespace swarmmap::sim

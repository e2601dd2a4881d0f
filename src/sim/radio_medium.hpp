// The simulated radio: messages between nodes (robots and fixed nodes such as a fusion centre)
// with a range, a loss probability and a latency, as scenario settings. The defaults reach
// everywhere at once, as Webots's serial Emitter/Receiver channel did in the thesis. It uses the
// true node positions (the medium is physics, so it belongs to the simulator).
//
// Beyond the thesis (each off by default, so the thesis's runs are unchanged):
// - walls on the line of sight (set_walls): a link may cross at most max_walls obstacles, and/or
// - log-distance path loss with a per-wall penalty (the multi-wall model, COST 231 final report
//   ch. 4.6; Rappaport, Wireless Communications, eq. 4.68): received power
//   P_rx = P_tx - PL(d0) - 10 n log10(d / d0) - walls * L_wall, d0 = 1 m, and a link works when
//   P_rx >= the receiver's sensitivity;
// - jitter: each message waits a further uniform [0, jitter_s) (its own RNG stream, "jitter",
//   so that turning it on does not shift the loss draws);
// - a bandwidth limit per sender: a message of b payload bytes holds the sender's channel for
//   b / bandwidth seconds after the messages queued before it; when the backlog exceeds
//   max_backlog_s the message is dropped at the sender (queue_dropped).
// Outcomes are checked per receiver at delivery, in this order: out of range, blocked (walls or
// too weak), lost, delivered; every one is counted.
#pragma once

#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include "core/config_table.hpp"
#include "core/message.hpp"
#include "core/rng.hpp"
#include "core/vec2.hpp"

namespace swarmmap::sim {

class StaticGeometry;

/// Log-distance path loss with a penalty per wall crossed (off unless enabled).
struct PathLossConfig {
  bool enabled = false;
  double tx_power_dbm = 0.0;        ///< transmit power (dBm); ESP32 allows up to ~20
  double reference_loss_db = 40.0;  ///< loss at d0 = 1 m (dB); free space at 2.4 GHz: 40.0
  double exponent = 3.0;            ///< path-loss exponent n; 2 free space, ~3 indoors
  double wall_loss_db = 5.0;        ///< per wall on the line of sight (dB)
  double sensitivity_dbm = -90.0;   ///< weakest received power that decodes (dBm)
};

struct RadioConfig {
  double range_m = std::numeric_limits<double>::infinity();  ///< sender-receiver distance limit
  double loss_probability = 0.0;                             ///< per receiver, independent
  double latency_s = 0.0;                                    ///< delivery delay
  double jitter_s = 0.0;                                     ///< extra delay, uniform [0, jitter)
  double bandwidth_bytes_per_s = std::numeric_limits<double>::infinity();  ///< per sender
  double max_backlog_s = std::numeric_limits<double>::infinity();  ///< sender queue limit (s)
  int max_walls = -1;  ///< obstacles a link may cross; -1 = any number
  /// The largest team packet (bytes; ESP-NOW: 250), for the team's transports: at least a
  /// header and one byte of map fragment. The thesis's messages are not packets and not limited.
  int packet_bytes = 250;
  PathLossConfig path_loss;
};

/// The path-loss settings as one table (the `path_loss` map of the radio's settings).
const ConfigTable<PathLossConfig>& path_loss_config_table();
/// The radio's settings as one table (keys, ranges, meanings) for scenario files and docs.
const ConfigTable<RadioConfig>& radio_config_table();

struct RadioStats {
  std::int64_t sent = 0, delivered = 0, lost = 0, out_of_range = 0;
  std::int64_t blocked = 0;        ///< receivers behind too many walls or below sensitivity
  std::int64_t queue_dropped = 0;  ///< messages dropped at the sender (backlog too long)
  std::int64_t bytes_sent = 0;     ///< payload bytes accepted for sending
  std::int64_t bytes_delivered = 0;
  std::vector<std::int64_t> bytes_sent_by_node;  ///< payload bytes per sender (grown on demand)
};

class RadioMedium {
 public:
  RadioMedium(RadioConfig config, Rng rng);

  /// The obstacles that block or attenuate links (line of sight between sender and receiver):
  /// each obstacle an outline or a disc. Without walls, nothing is in the way.
  void set_walls(const StaticGeometry& geometry);

  /// Queues a message sent at now_s by node m.from standing at `from_position`.
  void send(const Message& m, Vec2 from_position, double now_s);
  /// Delivers the messages due at now_s: inboxes[i] gets what node i receives, nodes placed at
  /// positions[i]. A broadcast goes to every node but the sender. Order: by due time, then by
  /// send order, so delivery is deterministic.
  void deliver(double now_s, const std::vector<Vec2>& positions,
               std::vector<std::vector<Message>>& inboxes);
  const RadioStats& stats() const { return stats_; }
  /// Failure injection (runner/team_failures): the range and loss probability from now on (the
  /// draws stay on the same stream), and a partition: side[i] of node i, nodes on different
  /// sides (both >= 0) out of range of each other (counted out_of_range); empty: none.
  void set_conditions(double range_m, double loss_probability) {
    cfg_.range_m = range_m;
    cfg_.loss_probability = loss_probability;
  }
  void set_partition(std::vector<int> side) { side_ = std::move(side); }
  std::size_t in_flight() const { return queue_.size(); }
  const RadioConfig& config() const { return cfg_; }

  /// Obstacles crossed by the segment a-b (a wall's two faces count once).
  int walls_crossed(Vec2 a, Vec2 b) const;
  /// Received power (dBm) over a link of distance d crossing `walls` obstacles (path-loss model).
  double received_power_dbm(double distance_m, int walls) const;

 private:
  struct InFlight {
    double due_s;
    std::uint64_t seq;
    Vec2 from_position;
    Message message;
  };
  struct WallSegment {
    Vec2 a, b;
    int obstacle;
  };
  struct WallDisc {
    Vec2 center;
    double radius;
  };
  bool link_blocked(Vec2 from, Vec2 to, double distance_m) const;

  RadioConfig cfg_;
  Rng rng_;
  Rng jitter_rng_;
  std::vector<InFlight> queue_;
  std::uint64_t seq_ = 0;
  RadioStats stats_;
  std::vector<double> busy_until_s_;  ///< per sender: when its channel is free again
  std::vector<WallSegment> segments_;
  std::vector<WallDisc> discs_;
  int obstacles_ = 0;
  std::vector<int> side_;               ///< partition side per node (empty: none)
  mutable std::vector<int> crossings_;  ///< per obstacle, scratch for walls_crossed
};

}  // namespace swarmmap::sim

#include "sim/radio_medium.hpp"

#include <algorithm>
#include <cmath>

#include "sim/static_geometry.hpp"
#include "world/polygon_ops.hpp"

namespace swarmmap::sim {

const ConfigTable<PathLossConfig>& path_loss_config_table() {
  static const ConfigTable<PathLossConfig> table = [] {
    ConfigTable<PathLossConfig> t;
    t.flag(
         "enabled", [](auto& c) -> auto& { return c.enabled; },
         "log-distance path loss with a penalty per wall crossed")
        .number(
            "tx_power_dbm", [](auto& c) -> auto& { return c.tx_power_dbm; }, -100.0, 40.0,
            "transmit power (dBm)")
        .number(
            "reference_loss_db", [](auto& c) -> auto& { return c.reference_loss_db; }, 0.0, 200.0,
            "path loss at d0 = 1 m (dB)")
        .number(
            "exponent", [](auto& c) -> auto& { return c.exponent; }, 1.0, 8.0,
            "path-loss exponent n (2: free space)")
        .number(
            "wall_loss_db", [](auto& c) -> auto& { return c.wall_loss_db; }, 0.0, 200.0,
            "attenuation per obstacle on the line of sight (dB)")
        .number(
            "sensitivity_dbm", [](auto& c) -> auto& { return c.sensitivity_dbm; }, -200.0, 40.0,
            "weakest received power that decodes (dBm)");
    return t;
  }();
  return table;
}

const ConfigTable<RadioConfig>& radio_config_table() {
  static const ConfigTable<RadioConfig> table = [] {
    const double inf = std::numeric_limits<double>::infinity();
    ConfigTable<RadioConfig> t;
    t.number(
         "range_m", [](auto& c) -> auto& { return c.range_m; }, 0.0, inf,
         "sender-receiver distance limit (m)")
        .number(
            "loss_probability", [](auto& c) -> auto& { return c.loss_probability; }, 0.0, 1.0,
            "probability that a receiver misses a message, independently per receiver")
        .number(
            "latency_s", [](auto& c) -> auto& { return c.latency_s; }, 0.0, 3600.0,
            "delivery delay (s)")
        .number(
            "jitter_s", [](auto& c) -> auto& { return c.jitter_s; }, 0.0, 3600.0,
            "extra delay per message, uniform in [0, jitter_s) (s)")
        .number(
            "bandwidth_bytes_per_s", [](auto& c) -> auto& { return c.bandwidth_bytes_per_s; }, 1.0,
            inf, "payload bytes per second a sender can transmit")
        .number(
            "max_backlog_s", [](auto& c) -> auto& { return c.max_backlog_s; }, 0.0, inf,
            "a message that would wait longer than this for the sender's channel is dropped (s)")
        .integer(
            "max_walls", [](auto& c) -> auto& { return c.max_walls; }, -1, 1000,
            "obstacles a link may cross on the line of sight; -1: any number")
        .integer(
            "packet_bytes", [](auto& c) -> auto& { return c.packet_bytes; }, 31, 65549,
            "largest team packet (bytes): 14 of header and 16 of fragment fields, then data; "
            "ESP-NOW carries 250")
        .custom(
            "path_loss", "map", "log-distance path loss (path_loss_config_table keys)",
            [](ConfigNode& n, RadioConfig& c) {
              if (auto p = n.find("path_loss"))
                c.path_loss = path_loss_config_table().read_map(*p, c.path_loss);
            },
            [](const RadioConfig& c, YAML::Node& n) {
              n["path_loss"] = path_loss_config_table().to_yaml(c.path_loss);
            });
    return t;
  }();
  return table;
}

// The loss draws use rng itself (as they always did); jitter its own child stream.
RadioMedium::RadioMedium(RadioConfig config, Rng rng)
    : cfg_(config), rng_(rng), jitter_rng_(rng.derive("jitter")) {}

void RadioMedium::set_walls(const StaticGeometry& g) {
  segments_.clear();
  discs_.clear();
  for (const Segment& s : g.segments()) segments_.push_back({s.a, s.b, s.obstacle});
  for (const Circle& c : g.circles()) discs_.push_back({c.center, c.radius});
  obstacles_ = static_cast<int>(g.obstacles().size());
  crossings_.assign(static_cast<std::size_t>(obstacles_), 0);
}

int RadioMedium::walls_crossed(Vec2 a, Vec2 b) const {
  const Vec2 r = b - a;
  std::fill(crossings_.begin(), crossings_.end(), 0);
  for (const WallSegment& w : segments_) {
    const Vec2 s = w.b - w.a;
    const double den = r.cross(s);
    if (std::abs(den) < 1e-15) continue;  // parallel: grazing, not crossing
    const Vec2 q = w.a - a;
    const double t = q.cross(s) / den, u = q.cross(r) / den;
    // Half-open on the wall segment, so a line through a corner crosses one of its two edges.
    if (t >= 0.0 && t <= 1.0 && u >= 0.0 && u < 1.0 && w.obstacle >= 0 && w.obstacle < obstacles_)
      ++crossings_[static_cast<std::size_t>(w.obstacle)];
  }
  int walls = 0;
  // A line of sight enters and leaves each obstacle it passes through: two crossings are one
  // wall; an odd count means an end lies inside, which still counts as that wall.
  for (int c : crossings_) walls += (c + 1) / 2;
  for (const WallDisc& d : discs_)
    if (world::distance_to_segment(d.center, a, b) < d.radius) ++walls;
  return walls;
}

double RadioMedium::received_power_dbm(double d, int walls) const {
  const PathLossConfig& p = cfg_.path_loss;
  // Below the 1 m reference distance the model's loss is held at its 1 m value.
  const double spread = 10.0 * p.exponent * std::log10(std::max(d, 1.0));
  return p.tx_power_dbm - p.reference_loss_db - spread - walls * p.wall_loss_db;
}

bool RadioMedium::link_blocked(Vec2 from, Vec2 to, double d) const {
  const bool count_walls = cfg_.max_walls >= 0 || cfg_.path_loss.enabled;
  const int walls = count_walls ? walls_crossed(from, to) : 0;
  if (cfg_.max_walls >= 0 && walls > cfg_.max_walls) return true;
  return cfg_.path_loss.enabled && received_power_dbm(d, walls) < cfg_.path_loss.sensitivity_dbm;
}

void RadioMedium::send(const Message& m, Vec2 from_position, double now_s) {
  ++stats_.sent;
  const auto bytes = static_cast<std::int64_t>(m.payload.size());
  double depart = now_s;
  if (std::isfinite(cfg_.bandwidth_bytes_per_s) && m.from >= 0) {
    const auto node = static_cast<std::size_t>(m.from);
    if (busy_until_s_.size() <= node) busy_until_s_.resize(node + 1, 0.0);
    const double start = std::max(now_s, busy_until_s_[node]);
    if (start - now_s > cfg_.max_backlog_s) {
      ++stats_.queue_dropped;
      return;
    }
    depart = start + static_cast<double>(bytes) / cfg_.bandwidth_bytes_per_s;
    busy_until_s_[node] = depart;
  }
  stats_.bytes_sent += bytes;
  if (m.from >= 0) {
    const auto node = static_cast<std::size_t>(m.from);
    if (stats_.bytes_sent_by_node.size() <= node) stats_.bytes_sent_by_node.resize(node + 1, 0);
    stats_.bytes_sent_by_node[node] += bytes;
  }
  double due = depart + cfg_.latency_s;
  if (cfg_.jitter_s > 0) due += jitter_rng_.uniform(0.0, cfg_.jitter_s);
  queue_.push_back({due, seq_++, from_position, m});
}

void RadioMedium::deliver(double now_s, const std::vector<Vec2>& positions,
                          std::vector<std::vector<Message>>& inboxes) {
  if (queue_.empty()) return;
  inboxes.resize(positions.size());
  // Stable: due time first, send order second (the queue is in send order already).
  std::stable_sort(queue_.begin(), queue_.end(),
                   [](const InFlight& a, const InFlight& b) { return a.due_s < b.due_s; });
  const auto split = [&](int a, int b) {
    const int na = static_cast<int>(side_.size());
    return a >= 0 && b >= 0 && a < na && b < na && side_[a] >= 0 && side_[b] >= 0 &&
           side_[a] != side_[b];
  };
  std::size_t n = 0;
  while (n < queue_.size() && queue_[n].due_s <= now_s + 1e-12) ++n;
  for (std::size_t k = 0; k < n; ++k) {
    const InFlight& f = queue_[k];
    auto offer = [&](int node) {
      if (node < 0 || node >= static_cast<int>(positions.size())) return;
      const double d = distance(f.from_position, positions[node]);
      if (d > cfg_.range_m || split(f.message.from, node)) {
        ++stats_.out_of_range;
        return;
      }
      if (link_blocked(f.from_position, positions[node], d)) {
        ++stats_.blocked;
        return;
      }
      if (cfg_.loss_probability > 0 && rng_.bernoulli(cfg_.loss_probability)) {
        ++stats_.lost;
        return;
      }
      ++stats_.delivered;
      stats_.bytes_delivered += static_cast<std::int64_t>(f.message.payload.size());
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

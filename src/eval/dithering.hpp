// Dithering of the thesis explorer (issue 14 item 14): the thesis's rules can alternate +45 and
// -45 deg at one node for minutes in a small place. The rules are kept; the evaluator detects and
// reports it from the nodes' TRUE positions (it owns ground truth; the brain never sees this).
//
// Definition (docs/metrics.md, "Dithering"): an episode is a run of at least `min_nodes`
// consecutive nodes of one robot whose true positions all lie within `radius_m` of the first of
// them. It lasts from its first node to its last node in that disc; it ends at the first node
// outside the disc. The figures are fixed, not fitted to a world:
//   radius_m 0.05: half the thesis's 0.1 m workspace cell, so the nodes fall in one cell of the
//     thesis's own map: "at one place" in the thesis's terms;
//   min_nodes 6: five decisions in a row that leave the robot in place, one more than the four
//     45 deg turns that would have turned it round: it neither moves on nor turns back.
#pragma once

#include <cstdint>
#include <optional>

#include "core/vec2.hpp"

namespace swarmmap::eval {

struct DitheringConfig {
  int min_nodes = 6;       ///< consecutive nodes in one place that make an episode (>= 2)
  double radius_m = 0.05;  ///< "one place": within this distance of the episode's first node
};

/// What one node changed.
struct DitheringChange {
  enum class Kind { Started, Ended };
  Kind kind = Kind::Started;
  Vec2 where;              ///< the episode's first node (true position, m)
  double start_s = 0.0;    ///< time of its first node (s)
  double last_s = 0.0;     ///< time of its last node inside the disc (s)
  std::int64_t nodes = 0;  ///< nodes in the episode so far
};

/// Per robot: feed every node in time order.
class DitheringDetector {
 public:
  explicit DitheringDetector(DitheringConfig config = {});
  /// A node at time_s (s) at true position p (m). Returns the episode's start (on its
  /// min_nodes-th node) or end (on the first node outside it; a new run of nodes starts there).
  std::optional<DitheringChange> node(double time_s, Vec2 p);
  /// Seconds spent dithering: the closed episodes plus the open one up to its last node.
  double dithering_s() const;
  std::int64_t episodes() const { return episodes_ + (open() ? 1 : 0); }
  /// True while the current run of nodes is an episode.
  bool open() const { return run_nodes_ >= config_.min_nodes; }

 private:
  DitheringConfig config_;
  Vec2 anchor_;
  double anchor_s_ = 0.0, last_s_ = 0.0;
  std::int64_t run_nodes_ = 0;  ///< nodes in the current run (0: none yet)
  double closed_s_ = 0.0;
  std::int64_t episodes_ = 0;  ///< closed episodes
};

}  // namespace swarmmap::eval

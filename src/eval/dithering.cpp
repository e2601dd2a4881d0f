#include "eval/dithering.hpp"

#include "core/error.hpp"

namespace swarmmap::eval {

DitheringDetector::DitheringDetector(DitheringConfig config) : config_(config) {
  if (config_.min_nodes < 2) throw Error("dithering: min_nodes must be >= 2");
  if (!(config_.radius_m > 0)) throw Error("dithering: radius_m must be > 0");
}

std::optional<DitheringChange> DitheringDetector::node(double time_s, Vec2 p) {
  if (run_nodes_ > 0 && distance(p, anchor_) <= config_.radius_m) {
    ++run_nodes_;
    last_s_ = time_s;
    if (run_nodes_ == config_.min_nodes)
      return DitheringChange{DitheringChange::Kind::Started, anchor_, anchor_s_, last_s_,
                             run_nodes_};
    return std::nullopt;
  }
  std::optional<DitheringChange> ended;
  if (open()) {
    closed_s_ += last_s_ - anchor_s_;
    ++episodes_;
    ended = DitheringChange{DitheringChange::Kind::Ended, anchor_, anchor_s_, last_s_, run_nodes_};
  }
  // This node begins the next run.
  anchor_ = p;
  anchor_s_ = last_s_ = time_s;
  run_nodes_ = 1;
  return ended;
}

double DitheringDetector::dithering_s() const {
  return closed_s_ + (open() ? last_s_ - anchor_s_ : 0.0);
}

}  // namespace swarmmap::eval

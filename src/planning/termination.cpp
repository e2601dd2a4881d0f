#include "planning/termination.hpp"

#include <algorithm>

namespace swarmmap::planning {

Termination Termination::after(std::chrono::microseconds budget) {
  Termination t;
  t.budget_ = budget;
  return t;
}

Termination Termination::iterations(std::uint64_t max_iterations) {
  Termination t;
  t.max_iterations_ = max_iterations;
  return t;
}

Termination Termination::cancelled_by(const std::atomic<bool>* flag) {
  Termination t;
  t.flags_.push_back(flag);
  return t;
}

Termination Termination::operator||(const Termination& other) const {
  Termination t = *this;
  t.max_iterations_ = std::min(max_iterations_, other.max_iterations_);
  t.budget_ = std::min(budget_, other.budget_);
  t.flags_.insert(t.flags_.end(), other.flags_.begin(), other.flags_.end());
  return t;
}

void Termination::start() {
  if (budget_ == std::chrono::microseconds::max()) {
    deadline_ = std::chrono::steady_clock::time_point::max();
  } else {
    deadline_ = std::chrono::steady_clock::now() + budget_;
  }
}

bool Termination::slow_check() const {
  for (const auto* f : flags_)
    if (f->load(std::memory_order_relaxed)) return true;
  if (deadline_ != std::chrono::steady_clock::time_point::max() &&
      std::chrono::steady_clock::now() >= deadline_)
    return true;
  return false;
}

}  // namespace swarmmap::planning

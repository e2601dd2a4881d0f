// When a planner must stop, composable like OMPL's PlannerTerminationCondition: a wall-clock
// budget OR an iteration budget OR a cancel flag set by another thread. The time budget is the
// only wall-clock input of a planner and it can only turn a result into Timeout, so planners
// stay deterministic whenever they finish.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <limits>
#include <vector>

namespace swarmmap::planning {

class Termination {
 public:
  /// Never stops a planner by itself (planners still end when their search ends).
  Termination() = default;
  /// Stops once `budget` of wall-clock time has passed since start().
  static Termination after(std::chrono::microseconds budget);
  /// Stops after `max_iterations` expansions (or ant / particle iterations).
  static Termination iterations(std::uint64_t max_iterations);
  /// Stops as soon as *flag is true; the flag must outlive the planner call.
  static Termination cancelled_by(const std::atomic<bool>* flag);

  /// Either condition: the earliest deadline, the smallest iteration budget, every flag.
  Termination operator||(const Termination& other) const;

  /// Planners call this when solve() begins (fixes the time origin).
  void start();
  /// True when the planner must stop after `iterations` iterations. Cheap enough for an inner
  /// loop: the clock and flags are read only every 1024 calls' worth of iterations.
  bool should_stop(std::uint64_t iterations) const {
    if (iterations >= max_iterations_) return true;
    if ((iterations & 1023u) != 0) return false;
    return slow_check();
  }
  /// As should_stop, reading the clock and flags every call (for coarse loops: one call per
  /// ACO or PSO iteration).
  bool should_stop_now(std::uint64_t iterations) const {
    return iterations >= max_iterations_ || slow_check();
  }

 private:
  bool slow_check() const;

  std::uint64_t max_iterations_ = std::numeric_limits<std::uint64_t>::max();
  std::chrono::microseconds budget_ = std::chrono::microseconds::max();
  std::chrono::steady_clock::time_point deadline_ = std::chrono::steady_clock::time_point::max();
  std::vector<const std::atomic<bool>*> flags_;
};

}  // namespace swarmmap::planning

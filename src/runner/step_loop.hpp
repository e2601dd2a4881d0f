// The one step loop every simulated run goes through (a scenario run, the controller study):
// at each fixed step the driver reads the simulator and sets every robot's wheel command, the
// simulator advances one step, and the driver sees the result (collisions, poses). What a
// driver does in between (brains, radio, recording, a follower fed the truth) is its own.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>

#include "sim/simulator.hpp"

namespace swarmmap::runner {

class StepDriver {
 public:
  virtual ~StepDriver() = default;
  /// Before step k at simulated time t_s: set the commands; false ends the run here (the
  /// simulator does not advance).
  virtual bool drive(std::int64_t k, double t_s) = 0;
  /// After the simulator advanced through step k.
  virtual void stepped(std::int64_t k) = 0;
};

/// Paces a run against the wall clock: wait(t) sleeps until simulated time t_s is due at
/// `speed` times real time (steady clock, from the first call). It only ever sleeps: the
/// simulated step never changes, so a paced run computes exactly what an unpaced one does.
/// speed <= 0 (as fast as possible) never sleeps, nor once *unpace is set (e.g. by Ctrl-C).
/// The run may be up to kSlack of wall time ahead of its pace (it sleeps once that far ahead).
class Pacer {
 public:
  static constexpr std::chrono::milliseconds kSlack{20};

  explicit Pacer(double speed = 0.0, const std::atomic<bool>* unpace = nullptr)
      : speed_(speed), unpace_(unpace) {}
  void wait(double t_s);

 private:
  double speed_;
  const std::atomic<bool>* unpace_;
  bool started_ = false;
  std::chrono::steady_clock::time_point start_;
  double t0_s_ = 0.0;
};

/// Runs up to max_steps steps; returns how many the simulator advanced.
std::int64_t run_steps(sim::Simulator& sim, std::int64_t max_steps, StepDriver& driver);

}  // namespace swarmmap::runner

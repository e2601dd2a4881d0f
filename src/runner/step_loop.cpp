#include "runner/step_loop.hpp"

#include <thread>

namespace swarmmap::runner {

void Pacer::wait(double t_s) {
  if (speed_ <= 0 || (unpace_ && unpace_->load(std::memory_order_relaxed))) return;
  const auto now = std::chrono::steady_clock::now();
  if (!started_) {
    started_ = true;
    start_ = now;
    t0_s_ = t_s;
    return;
  }
  const auto due = start_ + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                std::chrono::duration<double>((t_s - t0_s_) / speed_));
  // Sleep only when well ahead, then until due: a few dozen sleeps a second instead of one a
  // step (each wake-up costs the run a system call and cold caches).
  if (due - now > kSlack) std::this_thread::sleep_until(due);
}

std::int64_t run_steps(sim::Simulator& sim, std::int64_t max_steps, StepDriver& driver) {
  std::int64_t done = 0;
  for (std::int64_t k = 0; k < max_steps; ++k) {
    if (!driver.drive(k, sim.time_s())) break;
    ++done;
    sim.step();
    driver.stepped(k);
  }
  return done;
}

}  // namespace swarmmap::runner

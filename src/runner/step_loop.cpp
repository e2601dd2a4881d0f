#include "runner/step_loop.hpp"

namespace swarmmap::runner {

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

// What Webots does with a controller's step(duration) when the duration is not a multiple of
// the world's WorldInfo.basicTimeStep (the thesis: step(3) in a world whose empty WorldInfo {}
// leaves basicTimeStep at Webots' default, 32 ms).
//
// Webots' documentation: the Reference Manual, Robot, wb_robot_step: "the duration parameter
// must be a multiple of the WorldInfo.basicTimeStep" and "When it returns, the requested
// duration of simulation time is elapsed"; the User Guide FAQ ("The time step used by
// controller {...} is not a multiple of WorldInfo.basicTimeStep!"): "The execution of a
// simulation step is an atomic operation: it cannot be interrupted. Hence a sensor measurement
// or a motor actuation must take place between two simulation steps" (with that warning when
// the duration is not a multiple). So a controller step can only begin and end on the basic
// step's grid, and it ends once at least `duration` has elapsed: each step(3) spans one whole
// 32 ms basic step. The model: the control period is the duration rounded up to a whole number
// (at least one) of basic steps. The rounding up is our reading of those two sentences; the
// documentation does not spell out the non-multiple case beyond the warning.
#pragma once

#include <algorithm>
#include <cmath>

namespace swarmmap::sim {

/// Webots' default WorldInfo.basicTimeStep (ms), the value of an empty WorldInfo {}.
inline constexpr double kWebotsDefaultBasicTimeStepMs = 32.0;

/// The simulated time between two controller steps (ms) for a controller calling
/// step(controller_step_ms) in a world of basic_time_step_ms: a whole number of basic steps, at
/// least one, at least controller_step_ms. Both arguments must be > 0.
inline double webots_control_period_ms(double controller_step_ms, double basic_time_step_ms) {
  // 1e-9: a duration that is a multiple up to rounding stays that multiple.
  const double steps = std::ceil(controller_step_ms / basic_time_step_ms - 1e-9);
  return std::max(1.0, steps) * basic_time_step_ms;
}

}  // namespace swarmmap::sim

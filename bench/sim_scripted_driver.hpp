// A scripted reactive driver for the simulator benchmarks (not a brain): drive straight at
// cruise speed, turn in place while the front sensor ds_0 reads less than `turn_below` (sensor
// units), the turn direction alternating per robot. Deterministic from the frames alone.
#pragma once

#include "sim/simulator.hpp"

namespace swarmmap::bench {

inline void scripted_drive(sim::Simulator& s, double cruise_rad_s, double turn_below) {
  for (int r = 0; r < s.robot_count(); ++r) {
    const auto& f = s.frame(r);
    const bool blocked = !f.distance_values.empty() && f.distance_values[0] < turn_below;
    const double sign = (r % 2) ? 1.0 : -1.0;
    if (blocked)
      s.set_command(r, {-sign * cruise_rad_s / 2, sign * cruise_rad_s / 2});
    else
      s.set_command(r, {cruise_rad_s, cruise_rad_s});
  }
}

}  // namespace swarmmap::bench

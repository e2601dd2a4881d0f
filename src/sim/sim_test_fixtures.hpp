// Small fixtures the simulator's tests share: a shipped robot profile by name, and an empty
// square arena centred on the origin.
#pragma once

#include <string>

#include "sim/robot_profile.hpp"
#include "world/world.hpp"

namespace swarmmap::sim {

/// profiles/NAME.yaml of the repository (SWARMMAP_ROOT is set for the test executables).
inline RobotDescription profile(const std::string& name) {
  return load_robot_profile(std::string(SWARMMAP_ROOT) + "/profiles/" + name + ".yaml").description;
}

/// An arena of 2 half x 2 half metres centred on (0, 0), walls 0.1 m thick and high.
inline world::World square_arena(double half) {
  world::World w;
  w.arena = world::Arena{{0, 0}, 2 * half, 2 * half, 0.1, 0.1};
  return w;
}

}  // namespace swarmmap::sim

// Random occupancy grids as the thesis tested its planner on (FACTS.md 1.6: 20 x 20 matrices
// with 0 %, 10 %, 20 % obstacles): every cell is an obstacle independently with probability
// `density`, drawn from the core::Rng stream (seed, "planning/random_map"), so a seed names a
// map on every platform.
#pragma once

#include <cstdint>

#include "core/grid.hpp"

namespace swarmmap::planning {

/// width x height cells, 1 = obstacle. Error unless width, height >= 1 and 0 <= density <= 1.
Grid<std::uint8_t> random_map(int width, int height, double density, std::uint64_t seed);

}  // namespace swarmmap::planning

// Exact Euclidean distance transform of a binary grid: for every cell, the distance (in cells,
// centre to centre) to the nearest occupied cell. Felzenszwalb & Huttenlocher, "Distance
// Transforms of Sampled Functions", Theory of Computing 8 (2012): two passes of the 1D lower
// envelope of parabolas, O(cells).
#pragma once

#include <cstdint>

#include "core/grid.hpp"

namespace swarmmap::planning {

/// Squared distance (cells^2) from each cell to the nearest nonzero cell of `occupancy`;
/// +infinity everywhere when there is none.
Grid<double> squared_distance_to_occupied(const Grid<std::uint8_t>& occupancy);

}  // namespace swarmmap::planning

// Exact Euclidean distance transform of a binary grid: for every cell, the distance (in cells,
// centre to centre) to the nearest occupied cell. Felzenszwalb & Huttenlocher, "Distance
// Transforms of Sampled Functions", Theory of Computing 8 (2012): two passes of the 1D lower
// envelope of parabolas, O(cells).
#pragma once

#include <cstdint>
#include <vector>

#include "core/grid.hpp"

namespace swarmmap::planning {

/// Squared distance (cells^2) from each cell to the nearest nonzero cell of `occupancy`;
/// +infinity everywhere when there is none.
Grid<double> squared_distance_to_occupied(const Grid<std::uint8_t>& occupancy);

/// Working rows of the transform, kept by callers that run it often.
struct DistanceTransformScratch {
  std::vector<double> f, d, z;
  std::vector<int> v;
};
/// The same into `out` (reshaped to the occupancy's size), reusing `scratch`: no allocation once
/// the buffers have held a grid this large.
void squared_distance_to_occupied(const Grid<std::uint8_t>& occupancy, Grid<double>& out,
                                  DistanceTransformScratch& scratch);

}  // namespace swarmmap::planning

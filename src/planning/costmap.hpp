// A costmap from any occupancy grid, as Nav2's inflation layer (costmap_2d) builds it:
// obstacles are lethal (254), cells whose centre lies within the robot's inscribed radius of an
// obstacle centre are "inscribed" (253, the robot would collide), and beyond that the cost decays
//   cost(d) = 252 * exp(-k * (d - r_inscribed))      for r_inscribed < d <= r_inflation
// (d, r in metres, k = cost_scaling_factor in 1/m), 0 farther out. Planners treat cost >= 253
// as blocked and may weigh the rest (grid_map.hpp).
#pragma once

#include <cstdint>
#include <vector>

#include "core/grid.hpp"
#include "planning/distance_transform.hpp"

namespace swarmmap::planning {

inline constexpr std::uint8_t kLethalCost = 254;
inline constexpr std::uint8_t kInscribedCost = 253;
inline constexpr std::uint8_t kMaxNonLethalCost = 252;

struct InflationParams {
  double cell_size_m = 0.1;           ///< edge of one cell (m)
  double inscribed_radius_m = 0.05;   ///< robot radius (m); 3pi+: 0.0485
  double inflation_radius_m = 0.3;    ///< no cost beyond this distance (m), >= inscribed radius
  double cost_scaling_factor = 10.0;  ///< k (1/m), Nav2's default is 3.0 for 0.05 m cells
};

/// The inflated costmap of `occupancy` (nonzero = obstacle). Error on invalid parameters.
Grid<std::uint8_t> inflate(const Grid<std::uint8_t>& occupancy, const InflationParams& params);

/// Working buffers of inflate_into, kept by callers that inflate often.
struct InflationScratch {
  Grid<double> squared_distance;  ///< the exact transform (reach too large for the bounded one)
  DistanceTransformScratch transform;
  // The bounded transform (costmap.cpp): per cell the column distance (cells) to the nearest
  // obstacle, capped; one padded row of its squares; per row, obstacles within reach.
  std::vector<std::int32_t> column, padded;
  std::vector<std::uint8_t> row_near;
  std::vector<std::uint8_t> table;  ///< inflation_cost of each squared distance 0 .. far^2
  InflationParams table_params;     ///< what `table` was built for (empty table: none yet)
};
/// The same into `cost` (reshaped to the occupancy's size), reusing `scratch`: no allocation
/// once the buffers have held a grid this large. Cell for cell equal to inflation_cost of the
/// exact distance transform (squared_distance_to_occupied) wherever it is within reach, 0
/// elsewhere; computed by a transform bounded to the reach (costmap.cpp), which is exact there.
void inflate_into(const Grid<std::uint8_t>& occupancy, const InflationParams& params,
                  Grid<std::uint8_t>& cost, InflationScratch& scratch);
/// Error unless the parameters are valid (as inflate checks them).
void check_inflation_params(const InflationParams& params);
/// The cost of a cell at squared distance d2 (cells^2) from the nearest obstacle centre.
std::uint8_t inflation_cost(double squared_distance_cells, const InflationParams& params);

/// Occupancy with every cell of cost >= kInscribedCost marked 1 (the grid a point robot of that
/// radius may plan on).
Grid<std::uint8_t> inflated_occupancy(const Grid<std::uint8_t>& costmap);

}  // namespace swarmmap::planning

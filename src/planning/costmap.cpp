#include "planning/costmap.hpp"

#include <cmath>

#include "core/error.hpp"
#include "planning/distance_transform.hpp"

namespace swarmmap::planning {

void check_inflation_params(const InflationParams& p) {
  if (!(p.cell_size_m > 0)) throw Error("costmap: cell_size_m must be positive");
  if (!(p.inscribed_radius_m >= 0)) throw Error("costmap: inscribed_radius_m must be >= 0");
  if (!(p.inflation_radius_m >= p.inscribed_radius_m))
    throw Error("costmap: inflation_radius_m must be >= inscribed_radius_m");
  if (!(p.cost_scaling_factor >= 0)) throw Error("costmap: cost_scaling_factor must be >= 0");
}

std::uint8_t inflation_cost(double d2, const InflationParams& p) {
  if (d2 == 0) return kLethalCost;
  const double d = std::sqrt(d2) * p.cell_size_m;
  if (d <= p.inscribed_radius_m) return kInscribedCost;
  if (d <= p.inflation_radius_m) {
    const double c =
        kMaxNonLethalCost * std::exp(-p.cost_scaling_factor * (d - p.inscribed_radius_m));
    return static_cast<std::uint8_t>(std::lround(c));
  }
  return 0;
}

Grid<std::uint8_t> inflate(const Grid<std::uint8_t>& occupancy, const InflationParams& p) {
  Grid<std::uint8_t> cost;
  InflationScratch scratch;
  inflate_into(occupancy, p, cost, scratch);
  return cost;
}

void inflate_into(const Grid<std::uint8_t>& occupancy, const InflationParams& p,
                  Grid<std::uint8_t>& cost, InflationScratch& scratch) {
  check_inflation_params(p);
  squared_distance_to_occupied(occupancy, scratch.squared_distance, scratch.transform);
  const Grid<double>& d2 = scratch.squared_distance;
  cost.assign(occupancy.width(), occupancy.height(), 0);
  // Beyond (ceil(r_inflation / cell) + 1) cells the cost is 0 for certain: no square root there.
  const double far = std::ceil(p.inflation_radius_m / p.cell_size_m) + 1;
  const double far2 = far * far;
  for (std::size_t i = 0; i < cost.size(); ++i)
    if (d2[i] <= far2) cost[i] = inflation_cost(d2[i], p);
}

Grid<std::uint8_t> inflated_occupancy(const Grid<std::uint8_t>& costmap) {
  Grid<std::uint8_t> occ(costmap.width(), costmap.height(), 0);
  for (std::size_t i = 0; i < occ.size(); ++i) occ[i] = costmap[i] >= kInscribedCost ? 1 : 0;
  return occ;
}

}  // namespace swarmmap::planning

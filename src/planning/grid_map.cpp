#include "planning/grid_map.hpp"

#include "core/error.hpp"
#include "planning/costmap.hpp"

namespace swarmmap::planning {

GridMap::GridMap(const Grid<std::uint8_t>& occupancy, double cell_size_m) {
  assign(occupancy, cell_size_m);
}

GridMap::GridMap(const Grid<std::uint8_t>& occupancy, const Grid<std::uint8_t>& costmap,
                 double cost_weight, double cell_size_m) {
  assign(occupancy, costmap, cost_weight, cell_size_m);
}

void GridMap::assign(const Grid<std::uint8_t>& occupancy, double cell_size_m) {
  if (!(cell_size_m > 0)) throw Error("planning: cell size must be positive");
  width_ = occupancy.width();
  height_ = occupancy.height();
  stride_ = width_ + 2;
  cell_size_m_ = cell_size_m;
  free_.assign(static_cast<std::size_t>(width_ + 2) * (height_ + 2), 0);
  factor_.clear();
  max_factor_ = 1.0f;
  for (int y = 0; y < height_; ++y) {
    const std::uint8_t* row = &occupancy(0, y);
    std::uint8_t* out = &free_[index({0, y})];
    for (int x = 0; x < width_; ++x) out[x] = row[x] == 0 ? 1 : 0;
  }
}

void GridMap::assign(const Grid<std::uint8_t>& occupancy, const Grid<std::uint8_t>& costmap,
                     double cost_weight, double cell_size_m) {
  if (costmap.width() != occupancy.width() || costmap.height() != occupancy.height())
    throw Error("planning: the costmap and the occupancy grid differ in size");
  if (!(cost_weight >= 0)) throw Error("planning: cost weight must be >= 0");
  assign(occupancy, cell_size_m);
  factor_.assign(free_.size(), 1.0f);
  // The factor of each of the 256 costs, computed once (the same expression per cell as before).
  float by_cost[256];
  for (int c = 0; c < 256; ++c) by_cost[c] = static_cast<float>(1.0 + cost_weight * c / 252.0);
  for (int y = 0; y < height_; ++y)
    for (int x = 0; x < width_; ++x) {
      const std::uint8_t c = costmap(x, y);
      const auto i = index({x, y});
      if (c >= kInscribedCost) free_[i] = 0;
      factor_[i] = by_cost[c];
      if (factor_[i] > max_factor_) max_factor_ = factor_[i];
    }
}

}  // namespace swarmmap::planning

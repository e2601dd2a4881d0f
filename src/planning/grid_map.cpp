#include "planning/grid_map.hpp"

#include "core/error.hpp"
#include "planning/costmap.hpp"

namespace swarmmap::planning {

GridMap::GridMap(const Grid<std::uint8_t>& occupancy, double cell_size_m)
    : width_(occupancy.width()),
      height_(occupancy.height()),
      stride_(occupancy.width() + 2),
      cell_size_m_(cell_size_m),
      free_(static_cast<std::size_t>(occupancy.width() + 2) * (occupancy.height() + 2), 0) {
  if (!(cell_size_m > 0)) throw Error("planning: cell size must be positive");
  for (int y = 0; y < height_; ++y)
    for (int x = 0; x < width_; ++x) free_[index({x, y})] = occupancy(x, y) == 0 ? 1 : 0;
}

GridMap::GridMap(const Grid<std::uint8_t>& occupancy, const Grid<std::uint8_t>& costmap,
                 double cost_weight, double cell_size_m)
    : GridMap(occupancy, cell_size_m) {
  if (costmap.width() != width_ || costmap.height() != height_)
    throw Error("planning: the costmap and the occupancy grid differ in size");
  if (!(cost_weight >= 0)) throw Error("planning: cost weight must be >= 0");
  factor_.assign(free_.size(), 1.0f);
  for (int y = 0; y < height_; ++y)
    for (int x = 0; x < width_; ++x) {
      const std::uint8_t c = costmap(x, y);
      const auto i = index({x, y});
      if (c >= kInscribedCost) free_[i] = 0;
      factor_[i] = static_cast<float>(1.0 + cost_weight * c / 252.0);
      if (factor_[i] > max_factor_) max_factor_ = factor_[i];
    }
}

}  // namespace swarmmap::planning

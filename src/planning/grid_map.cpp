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
  for (int y = 0; y < height_ && width_ > 0; ++y) {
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
  if (!(cell_size_m > 0)) throw Error("planning: cell size must be positive");
  width_ = occupancy.width();
  height_ = occupancy.height();
  stride_ = width_ + 2;
  cell_size_m_ = cell_size_m;
  free_.assign(static_cast<std::size_t>(width_ + 2) * (height_ + 2), 0);
  factor_.assign(free_.size(), 1.0f);
  max_factor_ = 1.0f;
  // The factor of each of the 256 costs, computed once (the same expression per cell as before).
  float by_cost[256];
  for (int c = 0; c < 256; ++c) by_cost[c] = static_cast<float>(1.0 + cost_weight * c / 252.0);
  for (int y = 0; y < height_ && width_ > 0; ++y) {
    const std::uint8_t* occ = &occupancy(0, y);
    const std::uint8_t* cost = &costmap(0, y);
    const std::size_t row = index({0, y});
    std::uint8_t* fr = &free_[row];
    float* fa = &factor_[row];
    for (int x = 0; x < width_; ++x) {
      const std::uint8_t c = cost[x];
      fr[x] = occ[x] == 0 && c < kInscribedCost ? 1 : 0;
      fa[x] = by_cost[c];
      if (fa[x] > max_factor_) max_factor_ = fa[x];
    }
  }
}

}  // namespace swarmmap::planning

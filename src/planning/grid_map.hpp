// The planners' view of a grid: passability in a flat array padded with one blocked cell on
// every side, so neighbour and jump loops need no bounds checks, plus an optional traversal
// cost multiplier per cell taken from a costmap. Built once per map (or rebuilt in place, assign);
// queries reuse it.
#pragma once

#include <cstdint>
#include <vector>

#include "core/grid.hpp"
#include "planning/plan_types.hpp"

namespace swarmmap::planning {

class GridMap {
 public:
  GridMap() = default;
  /// occupancy: nonzero = blocked. cell_size_m: edge of one cell (m), for length_m.
  explicit GridMap(const Grid<std::uint8_t>& occupancy, double cell_size_m = 1.0);
  /// As above, plus a costmap of the same size (costmap.hpp): cells >= kInscribedCost are
  /// blocked, and entering a cell of cost c costs (1 + cost_weight * c / 252) times the step.
  GridMap(const Grid<std::uint8_t>& occupancy, const Grid<std::uint8_t>& costmap,
          double cost_weight, double cell_size_m = 1.0);

  /// Rebuilds in place from new grids (as the constructors), keeping the storage: a map rebuilt
  /// for every replan allocates only when it grows. Planners bound to it must be told
  /// (Planner::map_changed).
  void assign(const Grid<std::uint8_t>& occupancy, double cell_size_m = 1.0);
  void assign(const Grid<std::uint8_t>& occupancy, const Grid<std::uint8_t>& costmap,
              double cost_weight, double cell_size_m = 1.0);

  int width() const { return width_; }
  int height() const { return height_; }
  double cell_size_m() const { return cell_size_m_; }
  bool in_bounds(Cell c) const { return c.x >= 0 && c.y >= 0 && c.x < width_ && c.y < height_; }
  bool passable(Cell c) const { return in_bounds(c) && free_[index(c)] != 0; }

  /// Padded layout: index(c) = (c.y + 1) * stride + c.x + 1.
  int stride() const { return stride_; }
  std::uint32_t index(Cell c) const {
    return static_cast<std::uint32_t>((c.y + 1) * stride_ + c.x + 1);
  }
  Cell cell(std::uint32_t i) const {
    const int row = static_cast<int>(i) / stride_;
    return {static_cast<int>(i) - row * stride_ - 1, row - 1};
  }
  std::size_t padded_size() const { return free_.size(); }
  /// 1 = free, 0 = blocked (the border is blocked), by padded index.
  const std::uint8_t* free_cells() const { return free_.data(); }
  /// Step-cost multipliers (>= 1) by padded index; empty when the map has no costs.
  const std::vector<float>& cost_factors() const { return factor_; }
  bool weighted() const { return !factor_.empty(); }
  /// The largest cost factor (1 when the map has no costs).
  float max_cost_factor() const { return max_factor_; }

 private:
  int width_ = 0;
  int height_ = 0;
  int stride_ = 0;
  double cell_size_m_ = 1.0;
  std::vector<std::uint8_t> free_;
  std::vector<float> factor_;
  float max_factor_ = 1.0f;
};

}  // namespace swarmmap::planning

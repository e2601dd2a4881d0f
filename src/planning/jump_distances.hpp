// JPS+ jump distances (Harabor & Grastien, "Improving Jump Point Search", ICAPS 2014, offline
// pruning; the table layout follows the JPS+ idea they describe): for every free cell and each of
// the 8 directions, how far the goal-free jump from that cell goes, computed once per map in
// O(8 N). A value k > 0 means the jump stops at a jump point k steps away; k <= 0 means it runs
// into an obstacle after -k free steps. The rules are those of jump_point_search.hpp (no corner
// cutting): a straight jump stops at a cell with a forced neighbour, a diagonal jump at a cell
// from which either straight sub-jump stops. A query then adds only its goal: the goal ends a
// straight jump when it lies on the ray within reach, and a diagonal jump at the cell where the
// diagonal crosses the goal's row or column when a straight jump from there reaches the goal.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "planning/grid_map.hpp"

namespace swarmmap::planning {

class JumpDistances {
 public:
  /// Directions, as (dx, dy) steps: E, W, N, S, NE, NW, SE, SW (N = +y).
  static constexpr std::array<std::array<int, 2>, 8> kSteps{
      {{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {1, 1}, {-1, 1}, {1, -1}, {-1, -1}}};
  /// Largest padded width or height the 16-bit table can hold.
  static constexpr int kMaxSide = 32767;

  JumpDistances() = default;
  /// Requires map.stride() and map.height() + 2 <= kMaxSide.
  explicit JumpDistances(const GridMap& map);

  /// All 8 distances of padded cell i, indexed like kSteps (one 16-byte record per cell).
  const std::array<std::int16_t, 8>& at(std::uint32_t i) const { return table_[i]; }
  bool empty() const { return table_.empty(); }

  /// Index into kSteps of the step (dx, dy), each in {-1, 0, 1}, not both 0.
  static int direction(int dx, int dy) {
    static constexpr int kIndex[3][3] = {{7, 3, 6}, {1, -1, 0}, {5, 2, 4}};  // [dy + 1][dx + 1]
    return kIndex[dy + 1][dx + 1];
  }

 private:
  std::vector<std::array<std::int16_t, 8>> table_;
};

}  // namespace swarmmap::planning

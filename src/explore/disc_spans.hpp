// The rows of a disc of cells: for a radius rc (cells), the half-width of each row dy in
// [-r, r] (r = floor(rc)), hw(dy) = floor(sqrt(max(0, rc^2 - dy^2))), so that the disc is the
// cells (cx + dx, cy + dy) with |dx| <= hw(dy). Counting cells of a kind in a disc with per-row
// prefix sums then costs one lookup per row instead of a square root per row: the frontier
// explorer's information gain (unknown cells within the sensor range of a goal) is counted for
// every frontier cell at every choice. The half-widths are the same expression as computed per
// row, so counts are unchanged to the cell.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/grid.hpp"

namespace swarmmap::explore {

class DiscSpans {
 public:
  /// Half-widths for radius rc (cells, >= 0), index dy + floor(rc); kept for the last few radii
  /// asked for (allocates only for a radius not among them).
  const std::vector<int>& half_widths(double rc) const {
    for (const Entry& e : cache_)
      if (e.valid && e.rc == rc) return e.hw;
    Entry& e = cache_[next_];
    next_ = (next_ + 1) % cache_.size();
    const int r = static_cast<int>(std::floor(rc));
    e.hw.resize(static_cast<std::size_t>(2 * r + 1));
    for (int dy = -r; dy <= r; ++dy)
      e.hw[dy + r] = static_cast<int>(std::floor(std::sqrt(std::max(0.0, rc * rc - dy * dy))));
    e.rc = rc;
    e.valid = true;
    return e.hw;
  }

  /// Cells counted by `prefix` (per row y, prefix(x, y) = count in [0, x) of the row; width + 1
  /// columns) in the disc of radius rc around (cx, cy), clipped to [0, width) x [0, height).
  int count(const Grid<std::int32_t>& prefix, int cx, int cy, double rc) const {
    const std::vector<int>& hw = half_widths(rc);
    const int r = static_cast<int>(hw.size() / 2);
    const int W = prefix.width() - 1, H = prefix.height();
    int n = 0;
    for (int dy = std::max(-r, -cy); dy <= std::min(r, H - 1 - cy); ++dy) {
      const int y = cy + dy, h = hw[dy + r];
      const int a = std::max(0, cx - h), b = std::min(W, cx + h + 1);
      if (a < b) n += prefix(b, y) - prefix(a, y);
    }
    return n;
  }

 private:
  struct Entry {
    bool valid = false;
    double rc = 0.0;
    std::vector<int> hw;
  };
  mutable std::array<Entry, 4> cache_{};
  mutable std::size_t next_ = 0;
};

}  // namespace swarmmap::explore

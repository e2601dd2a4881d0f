// One axis of a uniform grid: which cell a coordinate (m) falls in, and where each cell edge
// lies, computed exactly as the ray caster always did (floor of the rounded quotient
// (x - origin) / cell, clamped to the grid; edge i at origin + i * cell), but without a division
// in the common case. A ray cast starts with two such indices and two edges on its critical
// path; the divisions were a large part of a short ray's cost (docs/study-thesis.md, Speed).
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

namespace swarmmap::sim {

class GridAxis {
 public:
  GridAxis() = default;
  /// n cells of cell_m starting at origin_m (n >= 1, cell_m > 0).
  GridAxis(double origin_m, double cell_m, int n)
      : origin_(origin_m), cell_(cell_m), inv_cell_(1.0 / cell_m), n_(n) {
    edges_.reserve(static_cast<std::size_t>(n) + 1);
    for (int i = 0; i <= n; ++i) edges_.push_back(origin_ + i * cell_);
  }

  /// The cell of x: static_cast<int>(clamp((x - origin) / cell, 0, n - 1)), bit for bit.
  int index_exact(double x) const {
    return static_cast<int>(std::clamp((x - origin_) / cell_, 0.0, n_ - 1.0));
  }

  /// The same value as index_exact. q = (x - origin) * (1 / cell) is within a few units in the
  /// last place of the true quotient, and so is the rounded quotient index_exact floors (both
  /// are below 2^13 here, so the error is below 1e-11). When q lies at least kGuard from every
  /// integer and inside (0, n - 1), both floor to the same cell and the clamp changes nothing;
  /// otherwise (a coordinate within 1e-9 cell of an edge, or outside the grid) the division
  /// decides. NaN fails the range test and takes the exact path too.
  int index(double x) const {
    const double q = (x - origin_) * inv_cell_;
    if (q > kGuard && q < n_ - 1.0 - kGuard) {
      const double f = std::floor(q);
      if (q - f > kGuard && f + 1.0 - q > kGuard) return static_cast<int>(f);
    }
    return index_exact(x);
  }

  /// origin + i * cell for 0 <= i <= n: the same double as computing it.
  double edge(int i) const { return edges_[static_cast<std::size_t>(i)]; }

  double origin() const { return origin_; }
  double cell() const { return cell_; }
  int size() const { return n_; }

 private:
  static constexpr double kGuard = 1e-9;  ///< of a cell; far above the rounding error
  double origin_ = 0.0, cell_ = 1.0, inv_cell_ = 1.0;
  int n_ = 1;
  std::vector<double> edges_;
};

}  // namespace swarmmap::sim

// The grids scans are matched against. A LikelihoodGrid holds, per cell, the likelihood that a
// laser return lands there: every return inserted stamps a Gaussian of standard deviation
// sigma around its cell, cells keeping the maximum (Olson 2009, "Real-time correlative scan
// matching", section III: the rasterised lookup table). Values only grow, so a grid can be
// updated scan by scan. PrecomputedGrids are the max-pooled pyramid of a finished grid that
// bounds a branch-and-bound search (Olson 2009, section IV; Hess et al. 2016, section V.B).
#pragma once

#include <cstdint>
#include <vector>

#include "core/grid.hpp"
#include "core/vec2.hpp"

namespace swarmmap::slam {

/// Likelihoods as bytes: 0 = no return expected ... 255 = a return right here.
using Likelihood = std::uint8_t;
inline constexpr double kLikelihoodScale = 255.0;

class LikelihoodGrid {
 public:
  /// resolution_m: cell edge (m); sigma_m: std of a return's position (m), see docs/slam.md.
  LikelihoodGrid(double resolution_m, double sigma_m);

  /// Stamps a return at point p (m, in the grid's frame); grows the grid to hold it.
  void add_return(Vec2 p);
  /// Grows the grid (if needed) so it covers [lo, hi] (m) plus the margin the searches need.
  void reserve(Vec2 lo, Vec2 hi);

  double resolution_m() const { return resolution_m_; }
  double sigma_m() const { return sigma_m_; }
  /// World position (m) of the lower-left corner of cell (0, 0).
  Vec2 origin() const { return origin_; }
  int width() const { return cells_.width(); }
  int height() const { return cells_.height(); }
  const Grid<Likelihood>& cells() const { return cells_; }
  bool empty() const { return cells_.empty(); }
  /// Number of returns inserted.
  long returns() const { return returns_; }

  /// Likelihood in [0, 1] at p (m), bilinear between cell centres; 0 outside. The gradient
  /// (1/m) is written when asked for.
  double interpolate(Vec2 p, Vec2* gradient = nullptr) const;
  /// Bytes held (for memory accounting).
  std::size_t bytes() const { return cells_.size() * sizeof(Likelihood); }

  /// Margin (cells) kept free around the stamped area, so a search window's lookups near the
  /// edge read zeros rather than falling off a grid that another scan would have grown.
  static constexpr int kMargin = 8;

 private:
  void grow(int min_x, int min_y, int max_x, int max_y);

  double resolution_m_;
  double sigma_m_;
  int kernel_radius_;
  static constexpr int kKernelSteps = 16;
  std::vector<Likelihood> kernel_;  ///< the Gaussian by squared distance (cells^2 * kKernelSteps)
  Vec2 origin_;
  Grid<Likelihood> cells_;
  long returns_ = 0;
};

/// The max-pooled pyramid of a grid: level l holds, at cell (x, y), the maximum of the fine
/// cells [x, x + 2^l) x [y, y + 2^l); a window starting left of or below the grid is covered,
/// so a bound read at any level never underestimates the fine scores beneath it.
class PrecomputedGrids {
 public:
  PrecomputedGrids() = default;
  PrecomputedGrids(const LikelihoodGrid& grid, int levels);

  int levels() const { return static_cast<int>(levels_.size()); }
  /// Value at level l, fine-cell coordinates (x, y) (may be negative down to -(2^(L-1) - 1));
  /// 0 outside.
  Likelihood at(int level, int x, int y) const {
    const int px = x + pad_, py = y + pad_;
    if (static_cast<unsigned>(px) >= static_cast<unsigned>(w_) ||
        static_cast<unsigned>(py) >= static_cast<unsigned>(h_))
      return 0;
    return levels_[static_cast<std::size_t>(level)][static_cast<std::size_t>(py) * w_ + px];
  }
  const LikelihoodGrid* fine() const { return fine_; }
  /// Raw access for the search's inner loop: level l's cells, row-major, stride() per row,
  /// rows() rows, fine cell (x, y) at (x + pad(), y + pad()).
  const Likelihood* level_data(int level) const {
    return levels_[static_cast<std::size_t>(level)].data();
  }
  int stride() const { return w_; }
  int rows() const { return h_; }
  int pad() const { return pad_; }
  std::size_t bytes() const;

 private:
  const LikelihoodGrid* fine_ = nullptr;
  int pad_ = 0, w_ = 0, h_ = 0;
  std::vector<std::vector<Likelihood>> levels_;
};

}  // namespace swarmmap::slam

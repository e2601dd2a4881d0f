// The Unknown cells of a disc that a range sensor at its centre could see: cells of the disc
// (the same cells as DiscSpans's) on a digital ray from the centre that crosses no Occupied cell.
// The frontier explorer's information gain counts these rather than every Unknown cell of the
// disc, so unknown space behind a known wall (outside the arena's outer walls, in the next room)
// does not make a frontier look rich: no viewpoint on this side ever maps it.
//
// Each disc cell's ray is a chain of parents: the parent of offset (dx, dy), Chebyshev length
// L, is the cell one step back along the straight line to the centre (major axis - 1, minor axis
// rounded to (L - 1) / L of itself), so every cell is visited once, in order of L, and a cell is
// in sight when its parent is in sight and lets light through (not Occupied). A diagonal step
// between two Occupied cells (a wall drawn corner to corner) is blocked too. Cost: one look per
// disc cell (pi rc^2), no square roots, no allocation once the table of a radius (and of a grid
// width) is built.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "core/grid.hpp"
#include "explore/disc_spans.hpp"
#include "mapping/map_geometry.hpp"

namespace swarmmap::explore {

class VisibleDisc {
 public:
  /// Unknown cells in the disc of radius rc (cells) around (cx, cy) in sight of its centre
  /// (clipped to the grid; 0 when the centre is off the grid). The centre itself counts when
  /// Unknown. Never more than the disc's Unknown count.
  int count_unknown(const Grid<mapping::CellState>& cells, int cx, int cy, double rc) const {
    using mapping::CellState;
    const int W = cells.width(), H = cells.height();
    if (!cells.in_bounds(cx, cy)) return 0;
    build(rc);
    const CellState c0 = cells(cx, cy);
    open_[0] = c0 != CellState::Occupied;
    int n = c0 == CellState::Unknown;
    if (cx - r_ >= 0 && cy - r_ >= 0 && cx + r_ < W && cy + r_ < H) {
      // The whole disc on the grid (the usual case): no bounds checks, offsets into the cells.
      link(W);
      const CellState* base = cells.data() + static_cast<std::ptrdiff_t>(cy) * W + cx;
      for (std::size_t i = 1; i < rays_.size(); ++i) {
        const Link& l = links_[i];
        std::uint8_t open = open_[static_cast<std::size_t>(rays_[i].parent)];
        if (open && rays_[i].diagonal && base[l.side_a] == CellState::Occupied &&
            base[l.side_b] == CellState::Occupied)
          open = 0;
        const CellState s = base[l.cell];
        n += open && s == CellState::Unknown;
        open_[i] = open && s != CellState::Occupied;
      }
      return n;
    }
    for (std::size_t i = 1; i < rays_.size(); ++i) {
      const Ray& r = rays_[i];
      open_[i] = 0;
      if (!open_[static_cast<std::size_t>(r.parent)]) continue;
      const int x = cx + r.dx, y = cy + r.dy;
      if (x < 0 || y < 0 || x >= W || y >= H) continue;
      if (r.diagonal) {
        // The two cells beside a diagonal step (in the grid: parent and child are).
        const int px = cx + r.pdx, py = cy + r.pdy;
        if (cells(x, py) == CellState::Occupied && cells(px, y) == CellState::Occupied) continue;
      }
      const CellState s = cells(x, y);
      n += s == CellState::Unknown;
      open_[i] = s != CellState::Occupied;
    }
    return n;
  }

 private:
  struct Ray {
    std::int16_t dx, dy, pdx, pdy;  ///< offset of the cell and of its parent (cells)
    std::int32_t parent;            ///< index of the parent in rays_ (0: the centre)
    bool diagonal;                  ///< the step from the parent changes x and y
  };

  struct Link {
    std::int32_t cell, side_a, side_b;  ///< offsets of the cell and of a diagonal step's sides
  };

  /// links_ for grids of width W.
  void link(int W) const {
    if (linked_width_ == W && links_.size() == rays_.size()) return;
    links_.resize(rays_.size());
    for (std::size_t i = 0; i < rays_.size(); ++i) {
      const Ray& r = rays_[i];
      links_[i] = {r.dy * W + r.dx, r.pdy * W + r.dx, r.dy * W + r.pdx};
    }
    linked_width_ = W;
  }

  void build(double rc) const {
    if (built_ && rc == rc_) return;
    const std::vector<int>& hw = spans_.half_widths(rc);
    const int r = static_cast<int>(hw.size() / 2);
    const int side = 2 * r + 1;
    std::vector<std::int32_t> index(static_cast<std::size_t>(side) * side, -1);
    rays_.clear();
    // In order of Chebyshev length, then row, then column (a parent is one length shorter).
    for (int len = 0; len <= r; ++len)
      for (int dy = -len; dy <= len; ++dy)
        for (int dx = -len; dx <= len; ++dx) {
          if (std::max(std::abs(dx), std::abs(dy)) != len || std::abs(dx) > hw[dy + r]) continue;
          Ray ray{static_cast<std::int16_t>(dx), static_cast<std::int16_t>(dy), 0, 0, 0, false};
          if (len > 0) {
            const double back = static_cast<double>(len - 1) / len;
            int pdx, pdy;
            if (std::abs(dx) >= std::abs(dy)) {
              pdx = dx - (dx > 0 ? 1 : -1);
              pdy = static_cast<int>(std::lround(dy * back));
            } else {
              pdy = dy - (dy > 0 ? 1 : -1);
              pdx = static_cast<int>(std::lround(dx * back));
            }
            // The parent is nearer the centre on both axes, so it is in the disc and indexed.
            ray.pdx = static_cast<std::int16_t>(pdx);
            ray.pdy = static_cast<std::int16_t>(pdy);
            ray.parent = index[static_cast<std::size_t>(pdy + r) * side + (pdx + r)];
            ray.diagonal = pdx != dx && pdy != dy;
          }
          index[static_cast<std::size_t>(dy + r) * side + (dx + r)] =
              static_cast<std::int32_t>(rays_.size());
          rays_.push_back(ray);
        }
    open_.assign(rays_.size(), 0);
    r_ = r;
    linked_width_ = -1;
    rc_ = rc;
    built_ = true;
  }

  DiscSpans spans_;
  mutable std::vector<Ray> rays_;
  mutable std::vector<std::uint8_t> open_;  ///< per ray cell: in sight and not Occupied
  mutable std::vector<Link> links_;
  mutable int linked_width_ = -1;
  mutable int r_ = 0;  ///< the disc's half-side (cells)
  mutable double rc_ = 0.0;
  mutable bool built_ = false;
};

}  // namespace swarmmap::explore

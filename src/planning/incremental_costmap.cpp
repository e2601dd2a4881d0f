#include "planning/incremental_costmap.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace swarmmap::planning {

namespace {
int floor_div(int a, int b) {
  return a >= 0 ? a / b : -((-a + b - 1) / b);
}
}  // namespace

IncrementalCostmap::IncrementalCostmap(const InflationParams& params) : params_(params) {
  check_inflation_params(params_);
  // Costs are nonzero only within the inflation radius (m) of an obstacle; one cell more keeps
  // rounding of the radius in cells on the safe side.
  reach_ = static_cast<int>(std::ceil(params_.inflation_radius_m / params_.cell_size_m)) + 1;
}

void IncrementalCostmap::grow_to_hold(int x0, int y0, int x1, int y1) {
  const int w = occ_.width(), h = occ_.height();
  if (w > 0 && x0 >= fx0_ && y0 >= fy0_ && x1 <= fx0_ + w && y1 <= fy0_ + h) return;
  int nx0 = x0 - kGrowMargin, ny0 = y0 - kGrowMargin, nx1 = x1 + kGrowMargin,
      ny1 = y1 + kGrowMargin;
  if (w > 0) {
    nx0 = std::min(nx0, fx0_), ny0 = std::min(ny0, fy0_);
    nx1 = std::max(nx1, fx0_ + w), ny1 = std::max(ny1, fy0_ + h);
  }
  nx0 = floor_div(nx0, kChunk) * kChunk, ny0 = floor_div(ny0, kChunk) * kChunk;
  nx1 = (floor_div(nx1 - 1, kChunk) + 1) * kChunk, ny1 = (floor_div(ny1 - 1, kChunk) + 1) * kChunk;
  Grid<std::uint8_t> occ(nx1 - nx0, ny1 - ny0, 0), cost(nx1 - nx0, ny1 - ny0, 0);
  const int dx = fx0_ - nx0, dy = fy0_ - ny0;
  for (int y = 0; y < h; ++y) {
    std::memcpy(&occ(dx, y + dy), &occ_(0, y), static_cast<std::size_t>(w));
    std::memcpy(&cost(dx, y + dy), &cost_(0, y), static_cast<std::size_t>(w));
  }
  occ_ = std::move(occ);
  cost_ = std::move(cost);
  fx0_ = nx0, fy0_ = ny0;
  dirty_.assign(occ_.width() / kChunk, occ_.height() / kChunk, 0);
  any_dirty_ = false;
  if (ox0_ < ox1_) ox0_ += dx, ox1_ += dx, oy0_ += dy, oy1_ += dy;
  wx0_ += dx, wy0_ += dy;
  ++stats_.frame_growths;
  if (w == 0) return;
  // Obstacles near the old frame's edge reach into the new cells beyond it: the band of the old
  // frame grown by the reach, outside the old frame, is recomputed.
  const int r = reach_;
  mark_dirty_box(dx - r, dy - r, dx + w + r, dy);          // south
  mark_dirty_box(dx - r, dy + h, dx + w + r, dy + h + r);  // north
  mark_dirty_box(dx - r, dy, dx, dy + h);                  // west
  mark_dirty_box(dx + w, dy, dx + w + r, dy + h);          // east
}

void IncrementalCostmap::mark_dirty_box(int x0, int y0, int x1, int y1) {
  x0 = std::max(x0, 0), y0 = std::max(y0, 0);
  x1 = std::min(x1, occ_.width()), y1 = std::min(y1, occ_.height());
  if (x0 >= x1 || y0 >= y1) return;
  for (int cy = y0 / kChunk; cy <= (y1 - 1) / kChunk; ++cy)
    for (int cx = x0 / kChunk; cx <= (x1 - 1) / kChunk; ++cx) dirty_(cx, cy) = 1;
  any_dirty_ = true;
}

void IncrementalCostmap::mark_changed(int fx, int fy) {
  ++stats_.changed_cells;
  mark_dirty_box(fx - reach_, fy - reach_, fx + reach_ + 1, fy + reach_ + 1);
}

void IncrementalCostmap::update(int x0, int y0, const Grid<std::uint8_t>& occupancy) {
  ++stats_.updates;
  const int w = occupancy.width(), h = occupancy.height();
  grow_to_hold(x0, y0, x0 + w, y0 + h);
  wx0_ = x0 - fx0_, wy0_ = y0 - fy0_, ww_ = w, wh_ = h;
  // Obstacles outside the window are gone (the window is all the costmap sees).
  if (ox0_ < ox1_ && (ox0_ < wx0_ || oy0_ < wy0_ || ox1_ > wx0_ + w || oy1_ > wy0_ + h)) {
    for (int y = oy0_; y < oy1_; ++y)
      for (int x = ox0_; x < ox1_; ++x) {
        if (x >= wx0_ && x < wx0_ + w && y >= wy0_ && y < wy0_ + h) continue;
        std::uint8_t& o = occ_(x, y);
        if (!o) continue;
        o = 0;
        mark_changed(x, y);
      }
  }
  int nx0 = occ_.width(), ny0 = occ_.height(), nx1 = 0, ny1 = 0;
  for (int y = 0; y < h; ++y) {
    const std::uint8_t* src = &occupancy(0, y);
    std::uint8_t* dst = &occ_(wx0_, wy0_ + y);
    for (int x = 0; x < w; ++x) {
      const std::uint8_t v = src[x] != 0;
      if (v) {
        nx0 = std::min(nx0, wx0_ + x), nx1 = std::max(nx1, wx0_ + x + 1);
        ny0 = std::min(ny0, wy0_ + y), ny1 = std::max(ny1, wy0_ + y + 1);
      }
      if (v == dst[x]) continue;
      dst[x] = v;
      mark_changed(wx0_ + x, wy0_ + y);
    }
  }
  if (nx0 < nx1)
    ox0_ = nx0, oy0_ = ny0, ox1_ = nx1, oy1_ = ny1;
  else
    ox0_ = oy0_ = ox1_ = oy1_ = 0;
  recompute_dirty();
}

void IncrementalCostmap::recompute_dirty() {
  if (!any_dirty_) return;
  const int cw = dirty_.width(), ch = dirty_.height();
  // Greedy rectangles of dirty chunks: a run along a chunk row, extended north while every
  // chunk under it is dirty.
  for (int cy = 0; cy < ch; ++cy)
    for (int cx = 0; cx < cw;) {
      if (!dirty_(cx, cy)) {
        ++cx;
        continue;
      }
      int cx1 = cx;
      while (cx1 < cw && dirty_(cx1, cy)) ++cx1;
      int cy1 = cy + 1;
      while (cy1 < ch) {
        bool all = true;
        for (int k = cx; k < cx1 && all; ++k) all = dirty_(k, cy1) != 0;
        if (!all) break;
        ++cy1;
      }
      for (int j = cy; j < cy1; ++j)
        for (int k = cx; k < cx1; ++k) dirty_(k, j) = 0;
      recompute(cx * kChunk, cy * kChunk, cx1 * kChunk, cy1 * kChunk);
      cx = cx1;
    }
  any_dirty_ = false;
}

void IncrementalCostmap::recompute(int x0, int y0, int x1, int y1) {
  stats_.recomputed_cells += static_cast<std::int64_t>(x1 - x0) * (y1 - y0);
  const int r = reach_;
  const int bx0 = std::max(0, x0 - r), by0 = std::max(0, y0 - r);
  const int bx1 = std::min(occ_.width(), x1 + r), by1 = std::min(occ_.height(), y1 + r);
  const bool obstacles = ox0_ < ox1_ && ox0_ < bx1 && bx0 < ox1_ && oy0_ < by1 && by0 < oy1_;
  if (!obstacles) {
    for (int y = y0; y < y1; ++y) std::memset(&cost_(x0, y), 0, static_cast<std::size_t>(x1 - x0));
    return;
  }
  const int bw = bx1 - bx0, bh = by1 - by0;
  stats_.transformed_cells += static_cast<std::int64_t>(bw) * bh;
  block_occ_.assign(bw, bh, 0);
  for (int y = 0; y < bh; ++y)
    std::memcpy(&block_occ_(0, y), &occ_(bx0, by0 + y), static_cast<std::size_t>(bw));
  inflate_into(block_occ_, params_, block_cost_, scratch_);
  for (int y = y0; y < y1; ++y)
    std::memcpy(&cost_(x0, y), &block_cost_(x0 - bx0, y - by0), static_cast<std::size_t>(x1 - x0));
}

void IncrementalCostmap::window_costs(Grid<std::uint8_t>& out) const {
  if (out.width() != ww_ || out.height() != wh_) out.assign(ww_, wh_, 0);
  for (int y = 0; y < wh_; ++y)
    std::memcpy(&out(0, y), &cost_(wx0_, wy0_ + y), static_cast<std::size_t>(ww_));
}

}  // namespace swarmmap::planning

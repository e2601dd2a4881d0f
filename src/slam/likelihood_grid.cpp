#include "slam/likelihood_grid.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace swarmmap::slam {

LikelihoodGrid::LikelihoodGrid(double resolution_m, double sigma_m)
    : resolution_m_(resolution_m), sigma_m_(sigma_m) {
  if (!(resolution_m > 0) || !(sigma_m > 0))
    throw std::invalid_argument("LikelihoodGrid: resolution and sigma must be > 0");
  // Three standard deviations hold 99.7 % of the Gaussian; beyond that the byte rounds to 0.
  kernel_radius_ = std::max(1, static_cast<int>(std::ceil(3 * sigma_m / resolution_m)));
  // exp(-d^2 / 2 sigma^2) tabulated by squared distance in cells^2, 1/kKernelSteps apart: the
  // stamp uses the exact distance from the return to each cell centre, so the ridge of the
  // field runs through the returns, not through the centres of the cells they fall in.
  const int r = kernel_radius_ + 1;
  kernel_.resize(static_cast<std::size_t>(2 * r * r * kKernelSteps + 1));
  const double cells_per_sigma2 = (sigma_m / resolution_m) * (sigma_m / resolution_m);
  for (std::size_t i = 0; i < kernel_.size(); ++i)
    kernel_[i] = static_cast<Likelihood>(std::lround(
        kLikelihoodScale * std::exp(-(double(i) / kKernelSteps) / (2 * cells_per_sigma2))));
}

void LikelihoodGrid::grow(int min_x, int min_y, int max_x, int max_y) {
  // min/max: cell indices (in the current grid's indexing) that must exist. Grow in steps of
  // at least 64 cells (3.2 m at 5 cm) so a moving robot does not copy the grid every scan.
  const int pad = kMargin + kernel_radius_;
  min_x -= pad, min_y -= pad, max_x += pad, max_y += pad;
  const int w = cells_.width(), h = cells_.height();
  if (!cells_.empty() && min_x >= 0 && min_y >= 0 && max_x < w && max_y < h) return;
  const int step = 64;
  int nx0 = cells_.empty() ? min_x - step : std::min(0, min_x - step);
  int ny0 = cells_.empty() ? min_y - step : std::min(0, min_y - step);
  int nx1 = cells_.empty() ? max_x + step : std::max(w - 1, max_x + step);
  int ny1 = cells_.empty() ? max_y + step : std::max(h - 1, max_y + step);
  if (!cells_.empty()) {
    if (min_x >= 0) nx0 = 0;
    if (min_y >= 0) ny0 = 0;
    if (max_x < w) nx1 = w - 1;
    if (max_y < h) ny1 = h - 1;
  }
  Grid<Likelihood> g(nx1 - nx0 + 1, ny1 - ny0 + 1, 0);
  for (int y = 0; y < h; ++y)
    std::copy_n(cells_.data() + static_cast<std::size_t>(y) * w, w,
                g.data() + static_cast<std::size_t>(y - ny0) * g.width() - nx0);
  origin_ = origin_ + Vec2(nx0, ny0) * resolution_m_;
  cells_ = std::move(g);
}

void LikelihoodGrid::reserve(Vec2 lo, Vec2 hi) {
  if (cells_.empty())
    origin_ = Vec2(std::floor(lo.x / resolution_m_) * resolution_m_,
                   std::floor(lo.y / resolution_m_) * resolution_m_);
  const auto cx = [&](double v) {
    return static_cast<int>(std::floor((v - origin_.x) / resolution_m_));
  };
  const auto cy = [&](double v) {
    return static_cast<int>(std::floor((v - origin_.y) / resolution_m_));
  };
  grow(cx(lo.x), cy(lo.y), cx(hi.x), cy(hi.y));
}

void LikelihoodGrid::add_return(Vec2 p) {
  reserve(p, p);
  const double u = (p.x - origin_.x) / resolution_m_, v = (p.y - origin_.y) / resolution_m_;
  const int x = static_cast<int>(std::floor(u)), y = static_cast<int>(std::floor(v));
  const int r = kernel_radius_, w = cells_.width();
  const double limit = static_cast<double>(kernel_.size() - 1);
  for (int dy = -r; dy <= r; ++dy) {
    Likelihood* row = cells_.data() + static_cast<std::size_t>(y + dy) * w;
    const double ey = y + dy + 0.5 - v;
    for (int dx = -r; dx <= r; ++dx) {
      const double ex = x + dx + 0.5 - u;
      const double k = std::min(limit, (ex * ex + ey * ey) * kKernelSteps);
      Likelihood& c = row[x + dx];
      c = std::max(c, kernel_[static_cast<std::size_t>(k + 0.5)]);
    }
  }
  ++returns_;
}

double LikelihoodGrid::interpolate(Vec2 p, Vec2* gradient) const {
  // Cell values sit at cell centres.
  const double u = (p.x - origin_.x) / resolution_m_ - 0.5;
  const double v = (p.y - origin_.y) / resolution_m_ - 0.5;
  const int x0 = static_cast<int>(std::floor(u)), y0 = static_cast<int>(std::floor(v));
  if (x0 < 0 || y0 < 0 || x0 + 1 >= cells_.width() || y0 + 1 >= cells_.height()) {
    if (gradient) *gradient = {};
    return 0;
  }
  const double fx = u - x0, fy = v - y0;
  const double a = cells_(x0, y0), b = cells_(x0 + 1, y0), c = cells_(x0, y0 + 1),
               d = cells_(x0 + 1, y0 + 1);
  const double s = 1.0 / kLikelihoodScale;
  if (gradient) {
    gradient->x = ((b - a) * (1 - fy) + (d - c) * fy) * s / resolution_m_;
    gradient->y = ((c - a) * (1 - fx) + (d - b) * fx) * s / resolution_m_;
  }
  return ((a * (1 - fx) + b * fx) * (1 - fy) + (c * (1 - fx) + d * fx) * fy) * s;
}

PrecomputedGrids::PrecomputedGrids(const LikelihoodGrid& grid, int levels) : fine_(&grid) {
  pad_ = (1 << (levels - 1)) - 1;
  w_ = grid.width() + pad_;
  h_ = grid.height() + pad_;
  levels_.resize(static_cast<std::size_t>(levels));
  auto& l0 = levels_[0];
  l0.assign(static_cast<std::size_t>(w_) * h_, 0);
  for (int y = 0; y < grid.height(); ++y)
    std::copy_n(grid.cells().data() + static_cast<std::size_t>(y) * grid.width(), grid.width(),
                l0.data() + static_cast<std::size_t>(y + pad_) * w_ + pad_);
  for (int l = 1; l < levels; ++l) {
    const int half = 1 << (l - 1);
    const auto& prev = levels_[static_cast<std::size_t>(l - 1)];
    auto& cur = levels_[static_cast<std::size_t>(l)];
    cur.assign(prev.size(), 0);
    // Windows start at X; [X, X + 2^l) = [X, X + half) u [X + half, X + 2 half).
    std::vector<Likelihood> rowmax(prev.size(), 0);
    for (int y = 0; y < h_; ++y)
      for (int x = 0; x < w_; ++x) {
        const std::size_t i = static_cast<std::size_t>(y) * w_ + x;
        rowmax[i] = x + half < w_ ? std::max(prev[i], prev[i + half]) : prev[i];
      }
    for (int y = 0; y < h_; ++y)
      for (int x = 0; x < w_; ++x) {
        const std::size_t i = static_cast<std::size_t>(y) * w_ + x;
        cur[i] = y + half < h_
                     ? std::max(rowmax[i], rowmax[i + static_cast<std::size_t>(half) * w_])
                     : rowmax[i];
      }
  }
}

std::size_t PrecomputedGrids::bytes() const {
  std::size_t b = 0;
  for (const auto& l : levels_) b += l.size();
  return b;
}

}  // namespace swarmmap::slam

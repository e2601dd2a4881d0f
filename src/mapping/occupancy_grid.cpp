#include "mapping/occupancy_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/error.hpp"
#include "mapping/grid_ray.hpp"

namespace swarmmap::mapping {

namespace {

// The stored window may not exceed these (a scan from a wrong pose must not eat the machine):
// 2^16 cells a side (1.6 km at 2.5 cm) and 2^28 cells (1 GiB at 4 bytes a cell).
constexpr std::int64_t kMaxSideCells = std::int64_t{1} << 16;
constexpr std::int64_t kMaxCells = std::int64_t{1} << 28;

int floor_div(int a, int b) {
  const int q = a / b;
  return (a % b != 0 && (a < 0) != (b < 0)) ? q - 1 : q;
}
int ceil_div(int a, int b) {
  return -floor_div(-a, b);
}

std::int16_t clamp_l(int v, std::int16_t lo, std::int16_t hi) {
  return static_cast<std::int16_t>(std::clamp(v, static_cast<int>(lo), static_cast<int>(hi)));
}

}  // namespace

std::int16_t log_odds_of(double p) {
  return static_cast<std::int16_t>(std::lround(std::log(p / (1.0 - p)) * kLogOddsScale));
}

double probability_of(std::int16_t l) {
  return 1.0 - 1.0 / (1.0 + std::exp(l / kLogOddsScale));
}

CellBox CellBox::united(const CellBox& o) const {
  if (o.empty()) return *this;
  if (empty()) return o;
  return {std::min(x0, o.x0), std::min(y0, o.y0), std::max(x1, o.x1), std::max(y1, o.y1)};
}

CellBox CellBox::intersected(const CellBox& o) const {
  CellBox r{std::max(x0, o.x0), std::max(y0, o.y0), std::min(x1, o.x1), std::min(y1, o.y1)};
  return r.empty() ? CellBox{} : r;
}

OccupancyGrid::OccupancyGrid(OccupancyGridConfig config) : config_(config) {
  const auto& c = config_;
  if (!(c.cell_m > 0) || !std::isfinite(c.cell_m))
    throw Error("occupancy grid: cell_m must be > 0, got " + std::to_string(c.cell_m));
  const bool ok = c.min_probability > 0 && c.min_probability <= c.free_threshold &&
                  c.free_threshold < 0.5 && c.occupied_threshold > 0.5 &&
                  c.occupied_threshold <= c.max_probability && c.max_probability < 1 &&
                  c.miss_probability > 0 && c.miss_probability < 0.5 && c.hit_probability > 0.5 &&
                  c.hit_probability < 1;
  if (!ok)
    throw Error(
        "occupancy grid: probabilities must satisfy 0 < min <= free_threshold < 0.5 < "
        "occupied_threshold <= max < 1, 0 < miss < 0.5 < hit < 1");
  if (c.chunk_cells < 1 || c.margin_cells < 1)
    throw Error("occupancy grid: chunk_cells and margin_cells must be >= 1");
  inv_cell_ = 1.0 / c.cell_m;
  hit_l_ = log_odds_of(c.hit_probability);
  miss_l_ = log_odds_of(c.miss_probability);
  min_l_ = log_odds_of(c.min_probability);
  max_l_ = log_odds_of(c.max_probability);
  free_l_ = log_odds_of(c.free_threshold);
  occupied_l_ = log_odds_of(c.occupied_threshold);
}

int OccupancyGrid::cell_index(double v) const {
  return static_cast<int>(std::floor(v * inv_cell_));
}

MapGeometry OccupancyGrid::geometry() const {
  return {{window_.x0 * config_.cell_m, window_.y0 * config_.cell_m},
          config_.cell_m,
          window_.x1 - window_.x0,
          window_.y1 - window_.y0};
}

CellState OccupancyGrid::state_of(std::int16_t l) const {
  if (l == 0) return CellState::Unknown;
  if (l >= occupied_l_) return CellState::Occupied;
  if (l <= free_l_) return CellState::Free;
  return CellState::Unknown;
}

CellStateGrid OccupancyGrid::snapshot(const CellBox& box) const {
  CellStateGrid s;
  if (box.empty()) {
    s.geometry.cell_m = config_.cell_m;
    return s;
  }
  s.geometry = {{box.x0 * config_.cell_m, box.y0 * config_.cell_m},
                config_.cell_m,
                box.x1 - box.x0,
                box.y1 - box.y0};
  s.cells = Grid<CellState>(s.geometry.width, s.geometry.height, CellState::Unknown);
  const CellBox in = box.intersected(window_);
  // state_of per cell, on row pointers with selects (no branches, no index arithmetic per cell).
  const int occ = occupied_l_, fr = free_l_;
  const int n = in.x1 - in.x0;
  for (int y = in.y0; y < in.y1; ++y) {
    const Cell* src =
        &cells_[static_cast<std::size_t>(y - window_.y0) * stride_ + (in.x0 - window_.x0)];
    CellState* out = &s.cells(in.x0 - box.x0, y - box.y0);
    for (int i = 0; i < n; ++i) {
      const int l = src[i].log_odds;
      out[i] = l == 0     ? CellState::Unknown
               : l >= occ ? CellState::Occupied
               : l <= fr  ? CellState::Free
                          : CellState::Unknown;
    }
  }
  return s;
}

Grid<std::int16_t> OccupancyGrid::log_odds_window(const CellBox& box) const {
  if (box.empty()) return {};
  Grid<std::int16_t> g(box.x1 - box.x0, box.y1 - box.y0, 0);
  const CellBox in = box.intersected(window_);
  for (int y = in.y0; y < in.y1; ++y) {
    const Cell* row = &cells_[static_cast<std::size_t>(y - window_.y0) * stride_];
    for (int x = in.x0; x < in.x1; ++x) g(x - box.x0, y - box.y0) = row[x - window_.x0].log_odds;
  }
  return g;
}

void OccupancyGrid::reserve(const CellBox& box) {
  if (box.empty()) return;
  // One cell to spare on every side: a ray's end rounded to fixed point may land one cell from
  // where floor() of the same coordinate puts it.
  const CellBox need{box.x0 - 1, box.y0 - 1, box.x1 + 1, box.y1 + 1};
  if (!window_.empty() && need.intersected(window_) == need) return;
  const int m = config_.margin_cells, ch = config_.chunk_cells;
  CellBox grown = window_.united({need.x0 - m, need.y0 - m, need.x1 + m, need.y1 + m});
  grown = {floor_div(grown.x0, ch) * ch, floor_div(grown.y0, ch) * ch, ceil_div(grown.x1, ch) * ch,
           ceil_div(grown.y1, ch) * ch};
  const std::int64_t w = std::int64_t{grown.x1} - grown.x0, h = std::int64_t{grown.y1} - grown.y0;
  if (w > kMaxSideCells || h > kMaxSideCells || w * h > kMaxCells)
    throw Error("occupancy grid: growing to " + std::to_string(w) + " x " + std::to_string(h) +
                " cells of " + std::to_string(config_.cell_m) +
                " m exceeds the limit (65536 a side, 2^28 cells): a reading far off the map?");
  std::vector<Cell> cells(static_cast<std::size_t>(w * h));
  for (int y = window_.y0; y < window_.y1; ++y) {
    const Cell* src = &cells_[static_cast<std::size_t>(y - window_.y0) * stride_];
    std::copy(src, src + stride_,
              &cells[static_cast<std::size_t>(y - grown.y0) * w + (window_.x0 - grown.x0)]);
  }
  // The chunk versions move with their chunks (both windows are chunk-aligned).
  const int cw = static_cast<int>(w / ch), chh = static_cast<int>(h / ch);
  std::vector<std::uint64_t> versions(static_cast<std::size_t>(cw) * chh, 0);
  if (!window_.empty()) {
    const int ow = (window_.x1 - window_.x0) / ch, oh = (window_.y1 - window_.y0) / ch;
    const int dx = (window_.x0 - grown.x0) / ch, dy = (window_.y0 - grown.y0) / ch;
    for (int y = 0; y < oh; ++y)
      for (int x = 0; x < ow; ++x)
        versions[static_cast<std::size_t>(y + dy) * cw + (x + dx)] =
            chunk_version_[static_cast<std::size_t>(y) * ow + x];
  }
  chunk_version_ = std::move(versions);
  cells_ = std::move(cells);
  window_ = grown;
  stride_ = static_cast<std::size_t>(w);
}

void OccupancyGrid::mark_changed(const CellBox& box) {
  dirty_ = dirty_.united(box);
  const CellBox in = box.intersected(window_);
  if (in.empty()) return;
  const int ch = config_.chunk_cells, cw = (window_.x1 - window_.x0) / ch;
  for (int cy = (in.y0 - window_.y0) / ch; cy <= (in.y1 - 1 - window_.y0) / ch; ++cy)
    for (int cx = (in.x0 - window_.x0) / ch; cx <= (in.x1 - 1 - window_.x0) / ch; ++cx)
      chunk_version_[static_cast<std::size_t>(cy) * cw + cx] = version_;
}

std::vector<CellBox> OccupancyGrid::changed_chunks_since(std::uint64_t version) const {
  std::vector<CellBox> out;
  const int ch = config_.chunk_cells;
  const int cw = (window_.x1 - window_.x0) / ch, chh = (window_.y1 - window_.y0) / ch;
  for (int cy = 0; cy < chh; ++cy)
    for (int cx = 0; cx < cw; ++cx)
      if (chunk_version_[static_cast<std::size_t>(cy) * cw + cx] > version)
        out.push_back({window_.x0 + cx * ch, window_.y0 + cy * ch, window_.x0 + (cx + 1) * ch,
                       window_.y0 + (cy + 1) * ch});
  return out;
}

std::uint16_t OccupancyGrid::next_stamp() {
  if (++stamp_ == 0) {
    // 65,535 scans later the numbers come round: forget every old stamp once.
    for (Cell& c : cells_) c.stamp = 0;
    stamp_ = 1;
  }
  return stamp_;
}

void OccupancyGrid::insert(const ScanUpdate& scan) {
  if (scan.empty()) return;
  double lo_x = std::numeric_limits<double>::infinity(), lo_y = lo_x;
  double hi_x = -lo_x, hi_y = -lo_x;
  auto grow = [&](Vec2 p) {
    lo_x = std::min(lo_x, p.x);
    lo_y = std::min(lo_y, p.y);
    hi_x = std::max(hi_x, p.x);
    hi_y = std::max(hi_y, p.y);
  };
  for (const Vec2& p : scan.hits) grow(p);
  for (const auto& s : scan.free) {
    grow(s.from);
    grow(s.to);
  }
  if (!std::isfinite(lo_x) || !std::isfinite(lo_y) || !std::isfinite(hi_x) || !std::isfinite(hi_y))
    throw Error("occupancy grid: a scan point is not finite");
  const CellBox box{cell_index(lo_x), cell_index(lo_y), cell_index(hi_x) + 1, cell_index(hi_y) + 1};
  reserve(box);
  const std::uint16_t s = next_stamp();

  for (const Vec2& p : scan.hits) {
    Cell* c = cell_ptr(cell_index(p.x), cell_index(p.y));
    if (c->stamp == s) continue;
    c->stamp = s;
    c->log_odds = clamp_l(c->log_odds + hit_l_, min_l_, max_l_);
  }

  // The inner loop: no bounds test (reserve() stored the box, and the walk ends in the end
  // point's cell), no branch on the direction (conditional moves), and one store per cell.
  // Two segments are walked side by side: each walk's next cell depends on its last (a chain of
  // compare, select, add), so two independent chains keep the core busy. The result does not
  // depend on the order in which cells are visited: every cell crossed gets one miss per scan,
  // whichever segment reaches it first (the stamp), and none if a hit came first.
  Cell* const base = cells_.data();
  const std::ptrdiff_t stride = static_cast<std::ptrdiff_t>(stride_);
  const double ox = window_.x0, oy = window_.y0;
  const int miss = miss_l_, lmin = min_l_;
  auto apply = [&](std::ptrdiff_t i) {
    Cell& c = base[i];
    const int l = c.log_odds;
    const int nl = std::max(l + miss, lmin);
    c.log_odds = static_cast<std::int16_t>(c.stamp == s ? l : nl);
    c.stamp = s;
  };
  struct Walk {
    std::ptrdiff_t idx, sx, sy;
    std::int64_t err, ex, ey;
    int steps;
  };
  auto start = [&](const ScanUpdate::Segment& seg) {
    const RayWalk w = prepare_ray_walk({seg.from.x * inv_cell_ - ox, seg.from.y * inv_cell_ - oy},
                                       {seg.to.x * inv_cell_ - ox, seg.to.y * inv_cell_ - oy});
    return Walk{static_cast<std::ptrdiff_t>(w.j0) * stride + w.i0,
                w.step_x,
                w.step_y * stride,
                w.err,
                w.err_x,
                w.err_y,
                w.steps};
  };
  auto advance = [](Walk& w) {
    const bool xs = w.err > 0;
    w.idx += xs ? w.sx : w.sy;
    w.err += xs ? -w.ex : w.ey;
  };
  auto finish = [&](Walk& w, int from_step) {
    for (int k = from_step; k < w.steps; ++k) {
      advance(w);
      apply(w.idx);
    }
  };
  const std::size_t nseg = scan.free.size();
  std::size_t i = 0;
  for (; i + 1 < nseg; i += 2) {
    Walk a = start(scan.free[i]), b = start(scan.free[i + 1]);
    apply(a.idx);
    apply(b.idx);
    const int both = std::min(a.steps, b.steps);
    for (int k = 0; k < both; ++k) {
      advance(a);
      advance(b);
      apply(a.idx);
      apply(b.idx);
    }
    finish(a, both);
    finish(b, both);
  }
  if (i < nseg) {
    Walk a = start(scan.free[i]);
    apply(a.idx);
    finish(a, 0);
  }
  ++version_;
  mark_changed(box);
}

void OccupancyGrid::add_log_odds(int x0, int y0, const Grid<std::int16_t>& cells) {
  // The box of the nonzero cells: each row's first and last nonzero (a row read from both ends,
  // not a box united cell by cell: members and the master add whole windows every fusion).
  const int w = cells.width();
  int lo_x = w, hi_x = -1, lo_y = -1, hi_y = -1;
  for (int y = 0; y < cells.height(); ++y) {
    const std::int16_t* row = &cells(0, y);
    int a = 0;
    while (a < w && row[a] == 0) ++a;
    if (a == w) continue;
    int b = w - 1;
    while (row[b] == 0) --b;
    lo_x = std::min(lo_x, a);
    hi_x = std::max(hi_x, b);
    if (lo_y < 0) lo_y = y;
    hi_y = y;
  }
  if (lo_y < 0) return;
  const CellBox nz{x0 + lo_x, y0 + lo_y, x0 + hi_x + 1, y0 + hi_y + 1};
  reserve(nz);
  for (int y = nz.y0; y < nz.y1; ++y)
    for (int x = nz.x0; x < nz.x1; ++x) {
      const int v = cells(x - x0, y - y0);
      if (v == 0) continue;
      Cell* c = cell_ptr(x, y);
      c->log_odds = clamp_l(c->log_odds + v, min_l_, max_l_);
    }
  ++version_;
  mark_changed(nz);
}

void OccupancyGrid::add_log_odds(const OccupancyGrid& other) {
  if (std::abs(other.cell_m() - cell_m()) > 1e-12 * cell_m())
    throw Error("occupancy grid: cannot add a grid of " + std::to_string(other.cell_m()) +
                " m cells to one of " + std::to_string(cell_m()) + " m cells");
  add_log_odds(other.window_.x0, other.window_.y0, other.log_odds_window(other.window_));
}

std::int64_t OccupancyGrid::known_cells() const {
  std::int64_t n = 0;
  for (const Cell& c : cells_) n += c.log_odds != 0;
  return n;
}

}  // namespace swarmmap::mapping

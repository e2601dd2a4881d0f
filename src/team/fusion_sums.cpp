#include "team/fusion_sums.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

#include "core/error.hpp"

namespace swarmmap::team {

namespace {

// The common-frame cells whose centres may fall in `cells` (grid cells of `grid`), padded by two
// cells for rounding: a bound only, sum_log_odds's exact test decides which cells sample it.
mapping::CellBox reach(const mapping::GridInFrame& g, const mapping::CellBox& cells, double c) {
  const double gc = g.grid->cell_m();
  double lo_x = std::numeric_limits<double>::infinity(), lo_y = lo_x, hi_x = -lo_x, hi_y = -lo_x;
  for (int cx : {cells.x0, cells.x1})
    for (int cy : {cells.y0, cells.y1}) {
      const Vec2 p = g.to_common.transform({cx * gc, cy * gc});
      lo_x = std::min(lo_x, p.x);
      lo_y = std::min(lo_y, p.y);
      hi_x = std::max(hi_x, p.x);
      hi_y = std::max(hi_y, p.y);
    }
  return {static_cast<int>(std::floor(lo_x / c)) - 2, static_cast<int>(std::floor(lo_y / c)) - 2,
          static_cast<int>(std::ceil(hi_x / c)) + 2, static_cast<int>(std::ceil(hi_y / c)) + 2};
}

bool same_pose(const Pose2& a, const Pose2& b) {
  return a.position.x == b.position.x && a.position.y == b.position.y && a.yaw == b.yaw;
}

}  // namespace

mapping::CellBox fusion_box(const std::vector<mapping::GridInFrame>& grids, double c) {
  mapping::CellBox box;
  for (const mapping::GridInFrame& g : grids) {
    if (g.grid == nullptr) throw Error("team fusion: a grid to fuse is null");
    if (g.cells.empty()) continue;
    const double gc = g.grid->cell_m();
    double lo_x = std::numeric_limits<double>::infinity(), lo_y = lo_x, hi_x = -lo_x, hi_y = -lo_x;
    for (int cx : {g.cells.x0, g.cells.x1})
      for (int cy : {g.cells.y0, g.cells.y1}) {
        const Vec2 p = g.to_common.transform({cx * gc, cy * gc});
        lo_x = std::min(lo_x, p.x);
        lo_y = std::min(lo_y, p.y);
        hi_x = std::max(hi_x, p.x);
        hi_y = std::max(hi_y, p.y);
      }
    box =
        box.united({static_cast<int>(std::floor(lo_x / c)), static_cast<int>(std::floor(lo_y / c)),
                    static_cast<int>(std::ceil(hi_x / c)), static_cast<int>(std::ceil(hi_y / c))});
  }
  return box;
}

Grid<std::int32_t> FusionSums::sample(const mapping::GridInFrame& g,
                                      const mapping::CellBox& region) const {
  const double c = cell_m_, gc = g.grid->cell_m();
  // Only the grid's cells that the region's centres can fall in are read (with two cells to
  // spare for rounding): every centre of the region finds the cell it would find in the whole
  // window, and a cell outside the window is outside this box too.
  double lo_x = std::numeric_limits<double>::infinity(), lo_y = lo_x, hi_x = -lo_x, hi_y = -lo_x;
  for (int cx : {region.x0, region.x1})
    for (int cy : {region.y0, region.y1}) {
      const Vec2 p = g.to_common.inverse_transform({cx * c, cy * c});
      lo_x = std::min(lo_x, p.x);
      lo_y = std::min(lo_y, p.y);
      hi_x = std::max(hi_x, p.x);
      hi_y = std::max(hi_y, p.y);
    }
  const mapping::CellBox reachable = mapping::CellBox{static_cast<int>(std::floor(lo_x / gc)) - 2,
                                                      static_cast<int>(std::floor(lo_y / gc)) - 2,
                                                      static_cast<int>(std::ceil(hi_x / gc)) + 2,
                                                      static_cast<int>(std::ceil(hi_y / gc)) + 2}
                                         .intersected(g.cells);
  if (g.to_common.yaw == 0.0) {
    // Known start poses: a translation only. sum_log_odds's rotation by -0 rad leaves each
    // coordinate as it is, so a centre's grid column depends on its x only and its row on its y
    // only: each is computed once (the same expressions, so the same cells).
    Grid<std::int32_t> out(region.x1 - region.x0, region.y1 - region.y0, 0);
    if (reachable.empty()) return out;
    const Grid<std::int16_t> l = g.grid->log_odds_window(reachable);
    const double inv = 1.0 / gc;
    const Vec2 t = g.to_common.position;
    std::vector<int> col(static_cast<std::size_t>(out.width()));
    for (int x = 0; x < out.width(); ++x) {
      const int gx = static_cast<int>(std::floor(((region.x0 + x + 0.5) * c - t.x) * inv));
      col[static_cast<std::size_t>(x)] =
          gx >= reachable.x0 && gx < reachable.x1 ? gx - reachable.x0 : -1;
    }
    for (int y = 0; y < out.height(); ++y) {
      const int gy = static_cast<int>(std::floor(((region.y0 + y + 0.5) * c - t.y) * inv));
      if (gy < reachable.y0 || gy >= reachable.y1) continue;
      const std::int16_t* row = &l(0, gy - reachable.y0);
      std::int32_t* o = &out(0, y);
      for (int x = 0; x < out.width(); ++x)
        if (const int k = col[static_cast<std::size_t>(x)]; k >= 0) o[x] = row[k];
    }
    return out;
  }
  // The lattice centres of fuse_log_odds: the same expression for the same common-frame cell.
  return mapping::sum_log_odds({{g.grid, reachable, g.to_common}}, region.x1 - region.x0,
                               region.y1 - region.y0, c, [&](int x, int y) {
                                 return Vec2{(region.x0 + x + 0.5) * c, (region.y0 + y + 0.5) * c};
                               });
}

void FusionSums::start(const std::vector<mapping::GridInFrame>& grids,
                       const std::vector<int>& ids) {
  inputs_.clear();
  const int w = std::max(0, box_.x1 - box_.x0), h = std::max(0, box_.y1 - box_.y0);
  sum_ = Grid<std::int32_t>(w, h, 0);
  for (std::size_t i = 0; i < grids.size(); ++i) {
    Input in;
    in.id = ids[i];
    in.grid = grids[i].grid;
    in.frame = grids[i].to_common;
    in.version = grids[i].grid->version();
    in.part = Grid<std::int16_t>(w, h, 0);
    if (!box_.empty()) {
      const Grid<std::int32_t> s = sample(grids[i], box_);
      for (std::size_t k = 0; k < s.cells().size(); ++k) {
        in.part.cells()[k] = static_cast<std::int16_t>(s.cells()[k]);
        sum_.cells()[k] += s.cells()[k];
      }
    }
    inputs_.push_back(std::move(in));
  }
  nonzero_ = 0;
  for (const std::int32_t v : sum_.cells()) nonzero_ += v != 0;
}

mapping::CellBox FusionSums::update(const std::vector<mapping::GridInFrame>& grids,
                                    const std::vector<int>& ids,
                                    const mapping::OccupancyGridConfig& config) {
  if (ids.size() != grids.size())
    throw Error("team fusion: " + std::to_string(ids.size()) + " ids for " +
                std::to_string(grids.size()) + " grids");
  const mapping::OccupancyGrid probe(config);
  const mapping::CellBox box = fusion_box(grids, probe.cell_m());
  // A box that only grew (a grid's window grew) keeps the sums: no grid reached the new cells
  // before (the old box held every grid's window), and what a grid put there since lies in its
  // changed chunks.
  const bool grown = valid_ && box != box_ && box.intersected(box_) == box_;
  bool fresh = !valid_ || (box != box_ && !grown) || grids.size() != inputs_.size() ||
               probe.cell_m() != cell_m_ || probe.min_log_odds() != lo_ ||
               probe.max_log_odds() != hi_;
  for (std::size_t i = 0; !fresh && i < grids.size(); ++i) {
    const Input& in = inputs_[i];
    fresh = in.id != ids[i] || in.grid != grids[i].grid ||
            !same_pose(in.frame, grids[i].to_common) || grids[i].grid->version() < in.version ||
            grids[i].cells != grids[i].grid->window();
  }
  full_ = fresh;
  if (fresh) {
    box_ = box;
    cell_m_ = probe.cell_m();
    lo_ = probe.min_log_odds();
    hi_ = probe.max_log_odds();
    start(grids, ids);
    valid_ = true;
    return box_;
  }
  if (grown) regrow(box);
  mapping::CellBox touched;
  for (std::size_t i = 0; i < grids.size(); ++i) {
    Input& in = inputs_[i];
    const mapping::OccupancyGrid& g = *grids[i].grid;
    if (g.version() == in.version) continue;
    // Chunk by chunk: a robot's changes since the last fusion are a few chunks, often apart.
    const std::vector<mapping::CellBox> changed = g.changed_chunks_since(in.version);
    in.version = g.version();
    for (const mapping::CellBox& chunk : changed) {
      const mapping::CellBox region = reach(grids[i], chunk, cell_m_).intersected(box_);
      if (region.empty()) continue;
      const Grid<std::int32_t> s = sample(grids[i], region);
      for (int y = region.y0; y < region.y1; ++y) {
        const std::int32_t* src = &s(0, y - region.y0);
        std::int16_t* part = &in.part(region.x0 - box_.x0, y - box_.y0);
        std::int32_t* sum = &sum_(region.x0 - box_.x0, y - box_.y0);
        for (int x = 0; x < region.x1 - region.x0; ++x) {
          const std::int32_t d = src[x] - part[x];
          if (d == 0) continue;
          const bool was = sum[x] != 0;
          sum[x] += d;
          part[x] = static_cast<std::int16_t>(src[x]);
          nonzero_ += (sum[x] != 0) - was;
        }
      }
      touched = touched.united(region);
    }
  }
  return touched;
}

void FusionSums::regrow(const mapping::CellBox& box) {
  const int w = box.x1 - box.x0, h = box.y1 - box.y0;
  const int dx = box_.x0 - box.x0, dy = box_.y0 - box.y0, ow = box_.x1 - box_.x0;
  const auto moved = [&](const auto& old) {
    std::decay_t<decltype(old)> g(w, h, 0);
    for (int y = 0; y < old.height(); ++y) std::copy(&old(0, y), &old(0, y) + ow, &g(dx, y + dy));
    return g;
  };
  sum_ = moved(sum_);
  for (Input& in : inputs_) in.part = moved(in.part);
  box_ = box;
}

int FusionSums::log_odds(int x, int y) const {
  if (!box_.contains(x, y)) return 0;
  return std::clamp(sum_(x - box_.x0, y - box_.y0), lo_, hi_);
}

}  // namespace swarmmap::team

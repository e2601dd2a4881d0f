#include "team/mlif.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.hpp"

namespace swarmmap::team {

namespace {

// Sets the cells of `box` for which want(x, y, l) returns a value other than l to that value, in
// one add_log_odds of the differences. Returns the cells changed.
template <typename Want>
std::int64_t rewrite(mapping::OccupancyGrid& g, const mapping::CellBox& box, Want want) {
  if (box.empty()) return 0;
  Grid<std::int16_t> delta(box.x1 - box.x0, box.y1 - box.y0, 0);
  std::int64_t changed = 0;
  for (int y = box.y0; y < box.y1; ++y)
    for (int x = box.x0; x < box.x1; ++x) {
      const std::int16_t l = g.log_odds(x, y);
      const std::int16_t w = want(x, y, l);
      if (w == l) continue;
      delta(x - box.x0, y - box.y0) = static_cast<std::int16_t>(w - l);
      ++changed;
    }
  if (changed > 0) g.add_log_odds(box.x0, box.y0, delta);
  return changed;
}

}  // namespace

Grid<std::uint32_t> source_mask(const std::vector<mapping::GridInFrame>& grids,
                                const mapping::CellBox& box, double cell_m) {
  if (grids.size() > 32) throw Error("MLIF source mask: more than 32 grids");
  for (const auto& g : grids)
    if (g.grid == nullptr) throw Error("MLIF source mask: a null grid");
  if (box.empty()) return {};
  Grid<std::uint32_t> mask(box.x1 - box.x0, box.y1 - box.y0, 0);
  for (int y = box.y0; y < box.y1; ++y)
    for (int x = box.x0; x < box.x1; ++x) {
      const Vec2 centre{(x + 0.5) * cell_m, (y + 0.5) * cell_m};
      std::uint32_t bits = 0;
      for (std::size_t i = 0; i < grids.size(); ++i) {
        const mapping::GridInFrame& g = grids[i];
        if (g.cells.empty()) continue;
        const Vec2 p = g.to_common.inverse_transform(centre);
        const int gx = g.grid->cell_index(p.x), gy = g.grid->cell_index(p.y);
        if (g.cells.contains(gx, gy) && g.grid->log_odds(gx, gy) != 0) bits |= 1u << i;
      }
      mask(x - box.x0, y - box.y0) = bits;
    }
  return mask;
}

std::int64_t age_out_departed(mapping::OccupancyGrid& fused, const Grid<std::uint32_t>& mask,
                              const mapping::CellBox& box, std::uint32_t departed,
                              std::span<const double> since_departure_s, const MlifConfig& config) {
  if (box.empty()) return 0;
  if (mask.width() != box.x1 - box.x0 || mask.height() != box.y1 - box.y0)
    throw Error("MLIF age-out: the source mask does not cover the box");
  if (!(config.age_out_s > 0)) throw Error("MLIF age-out: age_out_s must be > 0");
  for (int i = 0; i < 32; ++i)
    if ((departed >> i & 1u) && static_cast<std::size_t>(i) >= since_departure_s.size())
      throw Error("MLIF age-out: no departure time for departed grid " + std::to_string(i));
  return rewrite(fused, box, [&](int x, int y, std::int16_t l) -> std::int16_t {
    const std::uint32_t bits = mask(x - box.x0, y - box.y0);
    if (bits == 0 || (bits & ~departed) != 0 || l == 0) return l;
    double t = 1e300;
    for (int i = 0; i < 32; ++i)
      if (bits >> i & 1u) t = std::min(t, since_departure_s[static_cast<std::size_t>(i)]);
    const double keep = std::max(0.0, 1.0 - t / config.age_out_s);
    return static_cast<std::int16_t>(std::lround(l * keep));
  });
}

std::int64_t remove_specks(mapping::OccupancyGrid& fused, const MlifConfig& config) {
  if (config.min_speck_cells < 1) throw Error("MLIF specks: min_speck_cells must be >= 1");
  const mapping::CellBox& w = fused.window();
  if (w.empty()) return 0;
  const int wd = w.x1 - w.x0, ht = w.y1 - w.y0;
  // Component labels by flood fill (8-connected); 0 = not occupied or not yet labelled.
  Grid<std::int32_t> label(wd, ht, 0);
  std::vector<std::int32_t> size{0};
  std::vector<std::pair<int, int>> stack;
  for (int y = 0; y < ht; ++y)
    for (int x = 0; x < wd; ++x) {
      if (label(x, y) != 0 || fused.state(x + w.x0, y + w.y0) != mapping::CellState::Occupied)
        continue;
      const auto id = static_cast<std::int32_t>(size.size());
      std::int32_t n = 0;
      label(x, y) = id;
      stack.assign(1, {x, y});
      while (!stack.empty()) {
        const auto [cx, cy] = stack.back();
        stack.pop_back();
        ++n;
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            const int nx = cx + dx, ny = cy + dy;
            if (!label.in_bounds(nx, ny) || label(nx, ny) != 0 ||
                fused.state(nx + w.x0, ny + w.y0) != mapping::CellState::Occupied)
              continue;
            label(nx, ny) = id;
            stack.push_back({nx, ny});
          }
      }
      size.push_back(n);
    }
  return rewrite(fused, w, [&](int x, int y, std::int16_t l) -> std::int16_t {
    const std::int32_t id = label(x - w.x0, y - w.y0);
    return id != 0 && size[static_cast<std::size_t>(id)] < config.min_speck_cells ? 0 : l;
  });
}

TeammateBodyFilter::TeammateBodyFilter(const MlifConfig& config) : radius_m_(config.body_radius_m) {
  if (!(radius_m_ > 0) || !std::isfinite(radius_m_))
    throw Error("MLIF body filter: body_radius_m must be > 0");
}

void TeammateBodyFilter::cover(const mapping::CellBox& window) {
  if (window == box_) return;
  std::vector<CellTag> grown(static_cast<std::size_t>(window.x1 - window.x0) *
                             (window.y1 - window.y0));
  const mapping::CellBox keep = window.intersected(box_);
  for (int y = keep.y0; y < keep.y1; ++y)
    for (int x = keep.x0; x < keep.x1; ++x)
      grown[static_cast<std::size_t>(y - window.y0) * (window.x1 - window.x0) + (x - window.x0)] =
          tags_[static_cast<std::size_t>(y - box_.y0) * (box_.x1 - box_.x0) + (x - box_.x0)];
  tags_ = std::move(grown);
  box_ = window;
}

void TeammateBodyFilter::observe(const mapping::OccupancyGrid& fused,
                                 std::span<const Vec2> teammates) {
  cover(fused.window());
  if (box_.empty()) return;
  const int wd = box_.x1 - box_.x0, ht = box_.y1 - box_.y0;
  covered_.assign(static_cast<std::size_t>(wd) * ht, 0);
  const double c = fused.cell_m();
  // A cell is under a body when its centre lies within the radius plus one cell (a reading of a
  // body's edge lands in the cell beyond the edge as often as in the one before it).
  const double reach = radius_m_ + c;
  for (const Vec2& p : teammates) {
    const int x0 = std::max(box_.x0, fused.cell_index(p.x - reach));
    const int x1 = std::min(box_.x1 - 1, fused.cell_index(p.x + reach));
    const int y0 = std::max(box_.y0, fused.cell_index(p.y - reach));
    const int y1 = std::min(box_.y1 - 1, fused.cell_index(p.y + reach));
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x)
        if (Vec2{(x + 0.5) * c - p.x, (y + 0.5) * c - p.y}.norm() <= reach)
          covered_[static_cast<std::size_t>(y - box_.y0) * wd + (x - box_.x0)] = 1;
  }
  for (int y = box_.y0; y < box_.y1; ++y)
    for (int x = box_.x0; x < box_.x1; ++x) {
      const std::size_t i = static_cast<std::size_t>(y - box_.y0) * wd + (x - box_.x0);
      CellTag& t = tags_[i];
      const std::int16_t l = fused.log_odds(x, y);
      if (fused.state_of(l) != mapping::CellState::Occupied) {
        t = {};  // whatever it was, it is no longer a wall or a body
        continue;
      }
      if (covered_[i]) {
        if (t.tag != Tag::Wall) t = {Tag::Touched, l};
        continue;
      }
      switch (t.tag) {
        case Tag::None:
          t.tag = Tag::Wall;
          break;
        case Tag::Touched:
        case Tag::Phantom:
          // Hit again after the teammate left: someone saw a wall there.
          t.tag = l > t.log_odds ? Tag::Wall : Tag::Phantom;
          break;
        case Tag::Wall:
          break;
      }
    }
}

std::int64_t TeammateBodyFilter::apply(mapping::OccupancyGrid& fused) const {
  const mapping::CellBox b = box_.intersected(fused.window());
  const int wd = box_.x1 - box_.x0;
  return rewrite(fused, b, [&](int x, int y, std::int16_t l) -> std::int16_t {
    const CellTag& t = tags_[static_cast<std::size_t>(y - box_.y0) * wd + (x - box_.x0)];
    return t.tag == Tag::Phantom ? 0 : l;
  });
}

std::int64_t TeammateBodyFilter::phantoms() const {
  return std::count_if(tags_.begin(), tags_.end(),
                       [](const CellTag& t) { return t.tag == Tag::Phantom; });
}

}  // namespace swarmmap::team

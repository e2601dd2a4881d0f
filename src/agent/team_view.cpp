#include "agent/team_view.hpp"

#include <cmath>
#include <vector>

namespace swarmmap::agent {

TeamView::TeamView(const mapping::OccupancyGridMap& own, Vec2 start_offset_m)
    : view_(own), offset_(start_offset_m) {}

void TeamView::sync(const mapping::OccupancyGridMap& own, const mapping::OccupancyGrid* fused) {
  if (fused == fused_ && (fused == nullptr || fused->version() == fused_version_)) return;
  fused_ = fused;
  fused_version_ = fused ? fused->version() : 0;
  ++overlays_;
  const mapping::OccupancyGrid& g = own.grid();
  const double c = g.cell_m();
  // Every cell that may differ: the view's and the own grid's, and the fused grid's window in
  // the robot frame.
  mapping::CellBox box = view_.grid().window().united(g.window());
  if (fused && !fused->window().empty()) {
    const double fc = fused->cell_m();
    const mapping::CellBox& w = fused->window();
    box = box.united({static_cast<int>(std::floor((w.x0 * fc - offset_.x) / c)),
                      static_cast<int>(std::floor((w.y0 * fc - offset_.y) / c)),
                      static_cast<int>(std::ceil((w.x1 * fc - offset_.x) / c)),
                      static_cast<int>(std::ceil((w.y1 * fc - offset_.y) / c))});
  }
  overlaid_ = 0;
  if (box.empty()) return;
  // Windows read once (not cell by cell: a member re-overlays at every fused version).
  const Grid<std::int16_t> own_l = g.log_odds_window(box),
                           view_l = view_.grid().log_odds_window(box);
  const mapping::CellBox fw = fused ? fused->window() : mapping::CellBox{};
  const Grid<std::int16_t> fused_l = fused ? fused->log_odds_window(fw) : Grid<std::int16_t>{};
  const double inv_f = fused ? 1.0 / fused->cell_m() : 0.0;
  // The fused cell holding a cell's centre (the rule of team::fuse_log_odds): its column
  // depends on x only and its row on y only, so each is computed once per column and row
  // (the same expressions as per cell, so the same cells).
  std::vector<int> fx_of, fy_of;
  if (fused) {
    fx_of.resize(static_cast<std::size_t>(box.x1 - box.x0));
    fy_of.resize(static_cast<std::size_t>(box.y1 - box.y0));
    for (int x = box.x0; x < box.x1; ++x)
      fx_of[static_cast<std::size_t>(x - box.x0)] =
          static_cast<int>(std::floor(((x + 0.5) * c + offset_.x) * inv_f));
    for (int y = box.y0; y < box.y1; ++y)
      fy_of[static_cast<std::size_t>(y - box.y0)] =
          static_cast<int>(std::floor(((y + 0.5) * c + offset_.y) * inv_f));
  }
  Grid<std::int16_t> diff(box.x1 - box.x0, box.y1 - box.y0, 0);
  for (int y = box.y0; y < box.y1; ++y)
    for (int x = box.x0; x < box.x1; ++x) {
      int v = own_l(x - box.x0, y - box.y0);
      if (v == 0 && fused) {
        const int fx = fx_of[static_cast<std::size_t>(x - box.x0)],
                  fy = fy_of[static_cast<std::size_t>(y - box.y0)];
        v = fw.contains(fx, fy) ? fused_l(fx - fw.x0, fy - fw.y0) : 0;
        if (v != 0) ++overlaid_;
      }
      diff(x - box.x0, y - box.y0) = static_cast<std::int16_t>(v - view_l(x - box.x0, y - box.y0));
    }
  view_.add_log_odds(box.x0, box.y0, diff);
}

}  // namespace swarmmap::agent

#include "report/map_error_plot.hpp"

#include <fmt/format.h>

namespace swarmmap::report {

using eval::CellAgreement;

MapErrorPlot plot_map_errors(const eval::MapTruth& truth, const mapping::CellStateGrid& map,
                             const Pose2& map_to_world, const std::string& map_name,
                             const std::string& path) {
  const Grid<std::uint8_t>& occ = truth.occupied.occupied;
  const int w = occ.width(), h = occ.height();
  // One mask per colour, each drawn at full colour by Figure::cells.
  enum { kCorrectFree, kCorrectOcc, kUnknownFree, kUnknownWall, kFalseFree, kFalseOcc, kN };
  std::vector<Grid<std::uint8_t>> masks(kN, Grid<std::uint8_t>(w, h, 0));
  MapErrorCounts n;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      switch (eval::compare_cell(truth, map, map_to_world, x, y)) {
        case CellAgreement::Unknown:
          ++n.unknown;
          masks[occ(x, y) ? kUnknownWall : kUnknownFree](x, y) = 1;
          break;
        case CellAgreement::CorrectFree:
          ++n.correct_free;
          masks[kCorrectFree](x, y) = 1;
          break;
        case CellAgreement::CorrectOccupied:
          ++n.correct_occupied;
          masks[kCorrectOcc](x, y) = 1;
          break;
        case CellAgreement::FalseFree:
          ++n.false_free;
          masks[kFalseFree](x, y) = 1;
          break;
        case CellAgreement::FalseOccupied:
          ++n.false_occupied;
          masks[kFalseOcc](x, y) = 1;
          break;
      }
    }
  namespace mc = map_error_colors;
  const Color palette[kN] = {mc::correct_free, mc::correct_occupied, mc::unknown_free,
                             mc::unknown_wall, mc::false_free,       mc::false_occupied};

  const double c = truth.occupied.resolution_m;
  const Vec2 o = truth.occupied.origin;
  Figure fig(1100, 860);
  fig.set_title(fmt::format("Map of {} against the truth", map_name));
  const std::int64_t known = n.correct_free + n.correct_occupied + n.false_free + n.false_occupied;
  fig.subtitle(fmt::format(
      "{:.3f} m cells, world frame; {} known, {:.1f} % agree; false free = truth wall, map free", c,
      known, known ? 100.0 * (n.correct_free + n.correct_occupied) / known : 0.0));
  fig.legend_outside(260);
  AxesSpec axes;
  axes.x_min = o.x;
  axes.y_min = o.y;
  axes.x_max = o.x + w * c;
  axes.y_max = o.y + h * c;
  axes.x_label = "x, world frame (m)";
  axes.y_label = "y, world frame (m)";
  axes.grid_lines = false;
  fig.set_axes(axes);
  for (int k = 0; k < kN; ++k) fig.cells(masks[k], o, c, palette[k]);
  // The map's window in the world.
  const mapping::MapGeometry& g = map.geometry;
  const Vec2 lo = g.origin_m, hi = g.origin_m + Vec2{g.width * g.cell_m, g.height * g.cell_m};
  std::vector<Vec2> outline;
  for (const Vec2 p : {lo, Vec2{hi.x, lo.y}, hi, Vec2{lo.x, hi.y}, lo})
    outline.push_back(map_to_world.transform(p));
  fig.polyline(outline, colors::blue, 1.2, true);

  fig.legend(fmt::format("FALSE FREE: {} cells", n.false_free), mc::false_free, LegendKind::Patch);
  fig.legend(fmt::format("false occupied: {} cells", n.false_occupied), mc::false_occupied,
             LegendKind::Patch);
  fig.legend(fmt::format("correct free: {} cells", n.correct_free), mc::correct_free,
             LegendKind::Patch);
  fig.legend(fmt::format("correct occupied: {} cells", n.correct_occupied), mc::correct_occupied,
             LegendKind::Patch);
  fig.legend(fmt::format("unknown: {} cells (dark: wall)", n.unknown), mc::unknown_wall,
             LegendKind::Patch);
  fig.legend("map window", colors::blue, LegendKind::Line);
  MapErrorPlot out{n, fig.mapping()};
  fig.write_png(path);
  return out;
}

}  // namespace swarmmap::report

#include "report/route_view.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "report/figure.hpp"

namespace swarmmap::report {
namespace {

// A grid in the frame's rows with row 0 at the south (what Figure::cells draws).
Grid<std::uint8_t> south_up(const RouteView& v, const Grid<std::uint8_t>& g) {
  if (!v.frame.rows_top_down) return g;
  Grid<std::uint8_t> out(g.width(), g.height(), 0);
  for (int y = 0; y < g.height(); ++y)
    for (int x = 0; x < g.width(); ++x) out(x, g.height() - 1 - y) = g(x, y) ? 1 : 0;
  return out;
}

void check(const RouteView& v) {
  if (!v.occupancy || v.occupancy->empty()) throw Error("route view: no grid to draw");
  if (!(v.frame.resolution_m > 0)) throw Error("route view: resolution must be positive");
  if (v.inflated && (v.inflated->width() != v.occupancy->width() ||
                     v.inflated->height() != v.occupancy->height()))
    throw Error("route view: the inflated zone's grid differs in size from the map");
}

Vec2 centre(const RouteView& v, planning::Cell c) {
  return planning::to_waypoints({c}, v.frame)[0];
}

}  // namespace

void draw_route(Figure& fig, const RouteView& v) {
  check(v);
  fig.set_title(v.title);
  if (!v.subtitle.empty()) fig.subtitle(v.subtitle);
  const double res = v.frame.resolution_m;
  const Vec2 o = v.frame.origin;
  AxesSpec axes;
  axes.x_min = o.x;
  axes.y_min = o.y;
  axes.x_max = o.x + v.occupancy->width() * res;
  axes.y_max = o.y + v.occupancy->height() * res;
  axes.grid_lines = false;
  fig.set_axes(axes);
  if (v.inflated) {
    fig.cells(south_up(v, *v.inflated), o, res, kInflatedColor);
    fig.legend(fmt::format("inflated by {:g} m (blocked)", v.inflate_m), kInflatedColor,
               LegendKind::Patch);
  }
  fig.cells(south_up(v, *v.occupancy), o, res, colors::black);
  const Color route = v.reached ? colors::green : colors::red;
  if (!v.path.empty()) {
    fig.polyline(planning::to_waypoints(v.path, v.frame), route, 2.5);
    fig.legend(v.reached ? "route" : "partial route (goal not reached)", route);
  }
  fig.markers({centre(v, v.start)}, colors::blue, 5);
  fig.legend("start", colors::blue, LegendKind::Marker);
  fig.markers({centre(v, v.goal)}, colors::orange, 5);
  fig.legend("goal", colors::orange, LegendKind::Marker);
}

void render_route_png(const RouteView& v, const std::string& path) {
  check(v);
  Figure fig(v.width_px, v.height_px);
  draw_route(fig, v);
  fig.write_png(path);
}

void render_route_3d_png(const RouteView& v, const std::string& path) {
  check(v);
  Figure fig(v.width_px, v.height_px);
  fig.set_title(v.title + " (3D)");
  if (!v.subtitle.empty()) fig.subtitle(v.subtitle);
  const Grid<std::uint8_t> g = south_up(v, *v.occupancy);
  const double res = v.frame.resolution_m;
  const double W = g.width() * res, H = g.height() * res, Z = res;
  // Isometric projection (x east, y north, z up): u = (x - y) cos 30, w = (x + y) sin 30 + z,
  // the viewer at the south-west looking north-east; fitted into the figure below the title.
  const double c30 = std::cos(M_PI / 6), s30 = 0.5;
  const double u_min = -H * c30, u_max = W * c30, w_min = 0, w_max = (W + H) * s30 + Z;
  const double top = 64, margin = 24;
  const double scale = std::min((v.width_px - 2 * margin) / (u_max - u_min),
                                (v.height_px - top - margin) / (w_max - w_min));
  const double cx =
      margin + (v.width_px - 2 * margin - scale * (u_max - u_min)) / 2 - scale * u_min;
  const double cy = v.height_px - margin;
  auto px = [&](double x, double y, double z) {
    return Vec2{cx + scale * (x - y) * c30, cy - scale * ((x + y) * s30 + z)};
  };
  cairo_t* cr = fig.cairo();
  auto quad = [&](Vec2 a, Vec2 b, Vec2 c, Vec2 d, double grey) {
    cairo_move_to(cr, a.x, a.y);
    cairo_line_to(cr, b.x, b.y);
    cairo_line_to(cr, c.x, c.y);
    cairo_line_to(cr, d.x, d.y);
    cairo_close_path(cr);
    cairo_set_source_rgb(cr, grey, grey, grey);
    cairo_fill_preserve(cr);
    cairo_set_source_rgb(cr, 0.35, 0.35, 0.35);
    cairo_set_line_width(cr, 0.4);
    cairo_stroke(cr);
  };
  // Floor.
  quad(px(0, 0, 0), px(W, 0, 0), px(W, H, 0), px(0, H, 0), 0.93);
  const double ox = v.frame.origin.x, oy = v.frame.origin.y;
  // Route on the floor first (boxes in front may hide parts of it, as in a 3D plot).
  const Color route = v.reached ? colors::green : colors::red;
  const auto wp = planning::to_waypoints(v.path, v.frame);
  if (wp.size() >= 2) {
    cairo_set_source_rgba(cr, route.r, route.g, route.b, 1.0);
    cairo_set_line_width(cr, 3.0);
    for (std::size_t i = 0; i < wp.size(); ++i) {
      const Vec2 p = px(wp[i].x - ox, wp[i].y - oy, 0.001);
      if (i == 0)
        cairo_move_to(cr, p.x, p.y);
      else
        cairo_line_to(cr, p.x, p.y);
    }
    cairo_stroke(cr);
  }
  // Boxes, painter's order: far (large x + y) first. Visible faces: top, south, west.
  for (int sum = g.width() + g.height() - 2; sum >= 0; --sum)
    for (int x = std::min(sum, g.width() - 1); x >= 0 && sum - x < g.height(); --x) {
      const int y = sum - x;
      if (!g(x, y)) continue;
      const double x0 = x * res, x1 = x0 + res, y0 = y * res, y1 = y0 + res;
      quad(px(x0, y0, 0), px(x1, y0, 0), px(x1, y0, Z), px(x0, y0, Z), 0.18);  // south
      quad(px(x0, y0, 0), px(x0, y1, 0), px(x0, y1, Z), px(x0, y0, Z), 0.28);  // west
      quad(px(x0, y0, Z), px(x1, y0, Z), px(x1, y1, Z), px(x0, y1, Z), 0.05);  // top
    }
  for (auto [c, col] : {std::pair{v.start, colors::blue}, std::pair{v.goal, colors::orange}}) {
    const Vec2 w = centre(v, c);
    const Vec2 p = px(w.x - ox, w.y - oy, 0.001);
    cairo_set_source_rgb(cr, col.r, col.g, col.b);
    cairo_arc(cr, p.x, p.y, 5, 0, 2 * M_PI);
    cairo_fill(cr);
  }
  fig.write_png(path);
}

}  // namespace swarmmap::report

#include "world/rasterize.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "world/footprint.hpp"
#include "world/polygon_ops.hpp"

namespace swarmmap::world {
namespace {

bool segments_cross(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  const double d1 = (b - a).cross(c - a), d2 = (b - a).cross(d - a);
  const double d3 = (d - c).cross(a - c), d4 = (d - c).cross(b - c);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0)) && d1 != 0 && d2 != 0 && d3 != 0 &&
         d4 != 0;
}

// Positive-area overlap of an axis-aligned square [lo, hi] with a simple polygon.
bool square_overlaps_polygon(Vec2 lo, Vec2 hi, const std::vector<Vec2>& poly) {
  const std::vector<Vec2> sq{lo, {hi.x, lo.y}, hi, {lo.x, hi.y}};
  for (const auto& c : sq)
    if (point_in_polygon(poly, c)) return true;
  for (const auto& v : poly)
    if (v.x > lo.x && v.x < hi.x && v.y > lo.y && v.y < hi.y) return true;
  for (std::size_t i = 0; i < poly.size(); ++i)
    for (int k = 0; k < 4; ++k)
      if (segments_cross(poly[i], poly[(i + 1) % poly.size()], sq[k], sq[(k + 1) % 4])) return true;
  // The centre test catches a polygon that coincides with the square edge for edge.
  return point_in_polygon(poly, (lo + hi) * 0.5);
}

struct CellRange {
  int x0, y0, x1, y1;  // inclusive
};

CellRange range_of(Vec2 mn, Vec2 mx, Vec2 origin, double res, int W, int H) {
  return {std::max(0, static_cast<int>(std::floor((mn.x - origin.x) / res))),
          std::max(0, static_cast<int>(std::floor((mn.y - origin.y) / res))),
          std::min(W - 1, static_cast<int>(std::floor((mx.x - origin.x) / res))),
          std::min(H - 1, static_cast<int>(std::floor((mx.y - origin.y) / res)))};
}

void poly_bbox(const std::vector<Vec2>& p, Vec2& mn, Vec2& mx) {
  mn = mx = p[0];
  for (const auto& v : p) {
    mn = {std::min(mn.x, v.x), std::min(mn.y, v.y)};
    mx = {std::max(mx.x, v.x), std::max(mx.y, v.y)};
  }
}

}  // namespace

namespace {
SourceGrid rasterize_from(const World& world, double res, const Vec2* anchor) {
  if (!(res > 0) || !std::isfinite(res)) throw Error("rasterize: resolution must be positive");
  if (world.source_grid && std::abs(world.source_grid->resolution_m - res) <= 1e-9 * res)
    return *world.source_grid;
  if (anchor && !(std::isfinite(anchor->x) && std::isfinite(anchor->y)))
    throw Error("rasterize: the lattice anchor is not finite");
  const Bounds b = world.bounds();
  SourceGrid g;
  g.resolution_m = res;
  g.origin = anchor ? Vec2{anchor->x + res * std::floor((b.min.x - anchor->x) / res),
                           anchor->y + res * std::floor((b.min.y - anchor->y) / res)}
                    : b.min;
  const double span_x = b.max.x - g.origin.x, span_y = b.max.y - g.origin.y;
  const double cells = std::ceil(span_x / res) * std::ceil(span_y / res);
  if (cells > 4e8) throw Error("rasterize: resolution too fine for the world's size");
  const int W = std::max(1, static_cast<int>(std::ceil(span_x / res - 1e-9)));
  const int H = std::max(1, static_cast<int>(std::ceil(span_y / res - 1e-9)));
  g.occupied = Grid<std::uint8_t>(W, H, 0);
  const double eps = 1e-6 * res;  // touching is not overlapping, whatever the rounding
  const Footprints f = footprints(world);
  for (const auto& poly : f.polygons) {
    Vec2 mn, mx;
    poly_bbox(poly, mn, mx);
    const CellRange r = range_of(mn, mx, g.origin, res, W, H);
    for (int y = r.y0; y <= r.y1; ++y)
      for (int x = r.x0; x <= r.x1; ++x) {
        if (g.occupied(x, y)) continue;
        const Vec2 lo = g.origin + Vec2{x * res + eps, y * res + eps};
        const Vec2 hi = g.origin + Vec2{(x + 1) * res - eps, (y + 1) * res - eps};
        if (square_overlaps_polygon(lo, hi, poly)) g.occupied(x, y) = 1;
      }
  }
  for (const auto& d : f.discs) {
    const Vec2 rr{d.radius, d.radius};
    const CellRange r = range_of(d.center - rr, d.center + rr, g.origin, res, W, H);
    for (int y = r.y0; y <= r.y1; ++y)
      for (int x = r.x0; x <= r.x1; ++x) {
        const Vec2 lo = g.origin + Vec2{x * res + eps, y * res + eps};
        const Vec2 hi = g.origin + Vec2{(x + 1) * res - eps, (y + 1) * res - eps};
        const Vec2 q{std::clamp(d.center.x, lo.x, hi.x), std::clamp(d.center.y, lo.y, hi.y)};
        if (distance(q, d.center) < d.radius) g.occupied(x, y) = 1;
      }
  }
  return g;
}
}  // namespace

SourceGrid rasterize(const World& world, double res) {
  return rasterize_from(world, res, nullptr);
}

SourceGrid rasterize(const World& world, double res, Vec2 anchor) {
  return rasterize_from(world, res, &anchor);
}

double free_area(const World& world) {
  Bounds interior;
  if (world.arena) {
    interior = world.arena->inner();
  } else if (world.source_grid) {
    const auto& sg = *world.source_grid;
    const bool only_grid = world.walls.empty() && world.polygons.empty() && world.discs.empty();
    if (only_grid) {
      std::size_t free_cells = 0;
      for (auto c : sg.occupied.cells()) free_cells += c == 0;
      return static_cast<double>(free_cells) * sg.resolution_m * sg.resolution_m;
    }
    interior = {sg.origin, sg.origin + Vec2{sg.occupied.width() * sg.resolution_m,
                                            sg.occupied.height() * sg.resolution_m}};
  } else {
    interior = world.bounds();
  }
  if (interior.width() <= 0 || interior.height() <= 0) return 0.0;
  const double step = std::max(interior.width(), interior.height()) / 2000;
  const int W = std::max(1, static_cast<int>(std::round(interior.width() / step)));
  const int H = std::max(1, static_cast<int>(std::round(interior.height() / step)));
  const double sx = interior.width() / W, sy = interior.height() / H;
  Grid<std::uint8_t> covered(W, H, 0);
  const Footprints f = footprints(world);
  auto mark = [&](Vec2 mn, Vec2 mx, auto inside) {
    const int x0 = std::max(0, static_cast<int>(std::floor((mn.x - interior.min.x) / sx)));
    const int y0 = std::max(0, static_cast<int>(std::floor((mn.y - interior.min.y) / sy)));
    const int x1 = std::min(W - 1, static_cast<int>(std::floor((mx.x - interior.min.x) / sx)));
    const int y1 = std::min(H - 1, static_cast<int>(std::floor((mx.y - interior.min.y) / sy)));
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x)
        if (!covered(x, y) && inside(interior.min + Vec2{(x + 0.5) * sx, (y + 0.5) * sy}))
          covered(x, y) = 1;
  };
  for (const auto& poly : f.polygons) {
    Vec2 mn, mx;
    poly_bbox(poly, mn, mx);
    mark(mn, mx, [&](Vec2 p) { return point_in_polygon(poly, p); });
  }
  for (const auto& d : f.discs) {
    const Vec2 rr{d.radius, d.radius};
    mark(d.center - rr, d.center + rr, [&](Vec2 p) { return distance(p, d.center) < d.radius; });
  }
  std::size_t free_cells = 0;
  for (auto c : covered.cells()) free_cells += c == 0;
  return static_cast<double>(free_cells) * sx * sy;
}

}  // namespace swarmmap::world

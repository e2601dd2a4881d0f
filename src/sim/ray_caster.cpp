#include "sim/ray_caster.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"

namespace swarmmap::sim {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kMargin = 1.0;  // m of empty grid around the geometry, for robots at the edge
// A segment entry of a cell: the segment index, and which side neighbours list it too.
constexpr std::uint32_t kIndexMask = (1u << 28) - 1;
constexpr std::uint32_t kAlsoLeft = 1u << 28, kAlsoRight = 1u << 29, kAlsoBelow = 1u << 30,
                        kAlsoAbove = 1u << 31;

// Ray against a circle: the entry distance, or 0 when the origin is inside it.
bool ray_circle(Vec2 o, Vec2 d, Vec2 c, double r, double& t) {
  const Vec2 oc = o - c;
  const double b = oc.dot(d);
  const double cc = oc.squared_norm() - r * r;
  if (cc <= 0.0) {
    t = 0.0;
    return true;
  }
  const double disc = b * b - cc;
  if (disc < 0.0) return false;
  t = -b - std::sqrt(disc);
  return t >= 0.0;
}
}  // namespace

// floor((x - origin) / cell) clamped to the grid; the clamp is done on the double, so the
// truncating cast equals the floor (the quotient is >= 0 then) and never overflows.
int RayCaster::cell_x(double x) const {
  return static_cast<int>(std::clamp((x - origin_.x) / cell_, 0.0, nx_ - 1.0));
}
int RayCaster::cell_y(double y) const {
  return static_cast<int>(std::clamp((y - origin_.y) / cell_, 0.0, ny_ - 1.0));
}

RayCaster::RayCaster(const StaticGeometry& g, double cell_m) : geometry_(g), cell_(cell_m) {
  world::Bounds b = g.bounds();
  if (b.width() <= 0 || b.height() <= 0) b = {{-1, -1}, {1, 1}};
  origin_ = b.min - Vec2{kMargin, kMargin};
  // Cap the grid at 4096 x 4096 cells by growing the cell when the world is huge.
  const double w = b.width() + 2 * kMargin, h = b.height() + 2 * kMargin;
  cell_ = std::max(cell_, std::max(w, h) / 4096.0);
  nx_ = std::max(1, static_cast<int>(std::ceil(w / cell_)));
  ny_ = std::max(1, static_cast<int>(std::ceil(h / cell_)));
  far_corner_ = origin_ + Vec2{nx_ * cell_, ny_ * cell_};
  if (g.segments().size() > kIndexMask)
    throw Error(fmt::format("{} obstacle edges are more than the ray caster's limit of {}",
                            g.segments().size(), kIndexMask));
  const std::size_t ncell = static_cast<std::size_t>(nx_) * ny_;

  // Two passes (count, fill) over the cells each item crosses. A segment is put in the cells of
  // its bounding box whose square it really crosses (separating-axis test on its normal).
  auto crosses = [&](const Segment& s, int x, int y) {
    if (x < 0 || x >= nx_ || y < 0 || y >= ny_) return false;
    if (x < cell_x(std::min(s.a.x, s.b.x)) || x > cell_x(std::max(s.a.x, s.b.x))) return false;
    if (y < cell_y(std::min(s.a.y, s.b.y)) || y > cell_y(std::max(s.a.y, s.b.y))) return false;
    const Vec2 e = (s.b - s.a).normalized();
    const double reach = cell_ / 2 * (std::abs(e.x) + std::abs(e.y));
    const Vec2 c = origin_ + Vec2{(x + 0.5) * cell_, (y + 0.5) * cell_};
    return std::abs(e.cross(c - s.a)) <= reach + 1e-12;
  };
  auto for_segment_cells = [&](const Segment& s, auto&& f) {
    const int x0 = cell_x(std::min(s.a.x, s.b.x)), x1 = cell_x(std::max(s.a.x, s.b.x));
    const int y0 = cell_y(std::min(s.a.y, s.b.y)), y1 = cell_y(std::max(s.a.y, s.b.y));
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x)
        if (crosses(s, x, y)) f(static_cast<std::size_t>(y) * nx_ + x);
  };
  auto for_circle_cells = [&](const Circle& k, auto&& f) {
    const int x0 = cell_x(k.center.x - k.radius), x1 = cell_x(k.center.x + k.radius);
    const int y0 = cell_y(k.center.y - k.radius), y1 = cell_y(k.center.y + k.radius);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) f(static_cast<std::size_t>(y) * nx_ + x);
  };
  std::vector<std::int32_t> nseg(ncell, 0), ncircle(ncell, 0);
  for (const auto& s : g.segments()) for_segment_cells(s, [&](std::size_t c) { ++nseg[c]; });
  for (const auto& k : g.circles()) for_circle_cells(k, [&](std::size_t c) { ++ncircle[c]; });
  cells_.resize(ncell);
  std::int32_t total = 0;
  for (std::size_t c = 0; c < ncell; ++c) {
    cells_[c] = {total, total + nseg[c], total + nseg[c] + ncircle[c], -1};
    total = cells_[c].end;
  }
  static_items_.assign(static_cast<std::size_t>(total), 0);
  std::vector<std::int32_t> seg_cursor(ncell), circle_cursor(ncell);
  for (std::size_t c = 0; c < ncell; ++c) {
    seg_cursor[c] = cells_[c].begin;
    circle_cursor[c] = cells_[c].circles;
  }
  for (std::size_t i = 0; i < g.segments().size(); ++i)
    for_segment_cells(g.segments()[i], [&](std::size_t c) {
      static_items_[seg_cursor[c]++] = static_cast<std::uint32_t>(i);
    });
  for (std::size_t i = 0; i < g.circles().size(); ++i)
    for_circle_cells(g.circles()[i], [&](std::size_t c) {
      static_items_[circle_cursor[c]++] = static_cast<std::uint32_t>(i);
    });
  // Mark each segment entry with the side neighbours that list the same segment: a ray that
  // enters a cell from such a neighbour has tested it already there.
  for (int y = 0; y < ny_; ++y)
    for (int x = 0; x < nx_; ++x) {
      const CellEntry& cell = cells_[static_cast<std::size_t>(y) * nx_ + x];
      for (std::int32_t k = cell.begin; k < cell.circles; ++k) {
        const Segment& sg = g.segments()[static_items_[k]];
        if (crosses(sg, x - 1, y)) static_items_[k] |= kAlsoLeft;
        if (crosses(sg, x + 1, y)) static_items_[k] |= kAlsoRight;
        if (crosses(sg, x, y - 1)) static_items_[k] |= kAlsoBelow;
        if (crosses(sg, x, y + 1)) static_items_[k] |= kAlsoAbove;
      }
    }
  hot_.reserve(g.segments().size());
  for (const Segment& sg : g.segments())
    hot_.push_back({sg.a.x, sg.a.y, sg.e.x, sg.e.y, sg.height_m});
}

void RayCaster::set_robots(std::span<const Vec2> centers, std::span<const double> radii) {
  robot_center_.assign(centers.begin(), centers.end());
  robot_radius_.assign(radii.begin(), radii.end());
  // The cells each disc covers; when none changed (a robot crosses a cell edge every few
  // hundred steps), the cell lists are still right and only the discs' positions are new.
  bool same = robot_ranges_.size() == robot_center_.size();
  robot_ranges_.resize(robot_center_.size());
  for (std::size_t i = 0; i < robot_center_.size(); ++i) {
    const Vec2 c = robot_center_[i];
    const double r = robot_radius_[i];
    const CellRange k{cell_x(c.x - r), cell_x(c.x + r), cell_y(c.y - r), cell_y(c.y + r)};
    same = same && k.x0 == robot_ranges_[i].x0 && k.x1 == robot_ranges_[i].x1 &&
           k.y0 == robot_ranges_[i].y0 && k.y1 == robot_ranges_[i].y1;
    robot_ranges_[i] = k;
  }
  if (same) return;
  for (std::int32_t c : robot_cells_) cells_[c].robot_head = -1;
  robot_cells_.clear();
  robot_entries_.clear();
  for (std::size_t i = 0; i < robot_ranges_.size(); ++i) {
    const CellRange& k = robot_ranges_[i];
    for (int y = k.y0; y <= k.y1; ++y)
      for (int x = k.x0; x <= k.x1; ++x) {
        const std::int32_t cell = y * nx_ + x;
        std::int32_t& head = cells_[cell].robot_head;
        if (head < 0) robot_cells_.push_back(cell);
        robot_entries_.push_back({static_cast<std::int32_t>(i), head});
        head = static_cast<std::int32_t>(robot_entries_.size() - 1);
      }
  }
}

bool RayCaster::disc_is_clear(const Vec2& c, double r, int skip_robot, int* hint) const {
  const auto& segs = geometry_.segments();
  // Squared distance from c to the segment (no square root on the common path).
  auto touches = [&](const Segment& sg) {
    const Vec2 ac = c - sg.a;
    const double len2 = sg.e.squared_norm();
    const double u = len2 > 0 ? std::clamp(ac.dot(sg.e) / len2, 0.0, 1.0) : 0.0;
    return (ac - sg.e * u).squared_norm() < r * r;
  };
  // A segment that touched the disc last time usually still does (a robot pressed on a wall):
  // test it first. It lies in the cells scanned below, so the answer is the same either way.
  if (hint && *hint >= 0 && static_cast<std::size_t>(*hint) < segs.size() && touches(segs[*hint]))
    return false;
  const int x0 = cell_x(c.x - r), x1 = cell_x(c.x + r);
  const int y0 = cell_y(c.y - r), y1 = cell_y(c.y + r);
  const auto& circles = geometry_.circles();
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      const CellEntry& cell = cells_[static_cast<std::size_t>(y) * nx_ + x];
      for (std::int32_t k = cell.begin; k < cell.circles; ++k) {
        const int item = static_cast<int>(static_items_[k] & kIndexMask);
        if (touches(segs[item])) {
          if (hint) *hint = item;
          return false;
        }
      }
      for (std::int32_t k = cell.circles; k < cell.end; ++k) {
        const Circle& k2 = circles[static_items_[k]];
        if (distance(c, k2.center) < r + k2.radius) return false;
      }
      for (std::int32_t k = cell.robot_head; k >= 0; k = robot_entries_[k].next) {
        const int o = robot_entries_[k].robot;
        if (o != skip_robot && distance(c, robot_center_[o]) < r + robot_radius_[o]) return false;
      }
    }
  // A disc wholly inside a solid would touch no segment, but placement and contacts keep robots
  // out of solids, so the outlines suffice.
  if (hint) *hint = -1;
  return true;
}

bool RayCaster::cast(double ox, double oy, double dx, double dy, double max_range,
                     double min_height, int skip_robot, RayHit& hit) const {
  const Vec2 o{ox, oy}, d{dx, dy};
  // Clip the ray to the grid (slab test). A sensor's origin is almost always inside the grid;
  // then the ray starts at t = 0 and leaving the grid ends the walk below, so no clip is needed.
  double t0 = 0.0;
  const Vec2 lo = origin_, hi = far_corner_;
  if (!(o.x >= lo.x && o.x <= hi.x && o.y >= lo.y && o.y <= hi.y)) {
    double t1 = max_range;
    for (int axis = 0; axis < 2; ++axis) {
      const double oa = axis ? o.y : o.x, da = axis ? d.y : d.x;
      const double la = axis ? lo.y : lo.x, ha = axis ? hi.y : hi.x;
      if (da == 0.0) {
        if (oa < la || oa > ha) return false;
      } else {
        double ta = (la - oa) / da, tb = (ha - oa) / da;
        if (ta > tb) std::swap(ta, tb);
        t0 = std::max(t0, ta);
        t1 = std::min(t1, tb);
      }
    }
    if (t0 > t1) return false;
  }

  const Vec2 p = o + d * t0;
  int ix = cell_x(p.x), iy = cell_y(p.y);
  const int sx = d.x > 0 ? 1 : -1, sy = d.y > 0 ? 1 : -1;
  const std::ptrdiff_t step_y = sy > 0 ? nx_ : -nx_;
  double tmx = d.x != 0.0 ? (origin_.x + (ix + (sx > 0)) * cell_ - o.x) / d.x : kInf;
  double tmy = d.y != 0.0 ? (origin_.y + (iy + (sy > 0)) * cell_ - o.y) / d.y : kInf;
  const double tdx = d.x != 0.0 ? cell_ / std::abs(d.x) : kInf;
  const double tdy = d.y != 0.0 ? cell_ / std::abs(d.y) : kInf;

  // best starts at the range: a cell whose exit lies beyond it is the last one either way (a
  // crossing exactly at the range lies on both cells' common edge and is listed in both).
  double best = max_range;
  bool found = false;
  int best_seg = -1, best_circle = -1, best_robot = -1;
  const auto& segs = geometry_.segments();
  const auto& circles = geometry_.circles();
  const CellEntry* cell = &cells_[static_cast<std::size_t>(iy) * nx_ + ix];
  // Segments the previous cell listed too were tested there (with a farther or equal best, so
  // the outcome cannot change): skip them. Nothing is skipped in the first cell.
  const std::uint32_t seen_x = sx > 0 ? kAlsoLeft : kAlsoRight;
  const std::uint32_t seen_y = sy > 0 ? kAlsoBelow : kAlsoAbove;
  std::uint32_t seen = 0;
  for (;;) {
    for (std::int32_t k = cell->begin; k < cell->circles; ++k) {
      // o + t d = a + u e: t = (a - o) x e / (d x e), u = (a - o) x d / (d x e); the range
      // tests are done on the numerators (for either sign of d x e) so only an accepted hit
      // pays for a division.
      const std::uint32_t entry = static_items_[k];
      if (entry & seen) continue;
      const int item = static_cast<int>(entry & kIndexMask);
      const HotSegment& s = hot_[item];
      if (s.height_m < min_height) continue;
      const double denom = d.x * s.ey - d.y * s.ex;
      const double aox = s.ax - o.x, aoy = s.ay - o.y;
      const double tn = aox * s.ey - aoy * s.ex;
      const double un = aox * d.y - aoy * d.x;
      if (denom > 0.0) {
        if (tn < 0.0 || tn > best * denom || un < 0.0 || un > denom) continue;
      } else if (denom < 0.0) {
        if (tn > 0.0 || tn < best * denom || un > 0.0 || un < denom) continue;
      } else {
        continue;
      }
      best = tn / denom;
      found = true;
      best_seg = item, best_circle = -1, best_robot = -1;
    }
    for (std::int32_t k = cell->circles; k < cell->end; ++k) {
      const int item = static_cast<int>(static_items_[k]);
      const Circle& k2 = circles[item];
      if (k2.height_m < min_height) continue;
      double t;
      if (ray_circle(o, d, k2.center, k2.radius, t) && t <= best) {
        best = t;
        found = true;
        best_seg = -1, best_circle = item, best_robot = -1;
      }
    }
    for (std::int32_t k = cell->robot_head; k >= 0; k = robot_entries_[k].next) {
      const int r = robot_entries_[k].robot;
      if (r == skip_robot) continue;
      double t;
      if (ray_circle(o, d, robot_center_[r], robot_radius_[r], t) && t <= best) {
        best = t;
        found = true;
        best_seg = -1, best_circle = -1, best_robot = r;
      }
    }
    if (tmx < tmy) {
      if (best <= tmx) break;
      ix += sx;
      if (static_cast<unsigned>(ix) >= static_cast<unsigned>(nx_)) break;
      tmx += tdx;
      cell += sx;
      seen = seen_x;
    } else {
      if (best <= tmy) break;
      iy += sy;
      if (static_cast<unsigned>(iy) >= static_cast<unsigned>(ny_)) break;
      tmy += tdy;
      cell += step_y;
      seen = seen_y;
    }
  }
  if (!found) return false;
  hit.distance_m = best;
  hit.point = o + d * best;
  if (best_seg >= 0) {
    const Segment& s = segs[best_seg];
    // Outlines are counter-clockwise, so (e.y, -e.x) points out of the solid. When the nearest
    // crossing leaves a solid, the origin is inside it: the sensor is covered, distance 0.
    const Vec2 out = s.outward;
    if (out.dot(d) > 0) {
      hit.distance_m = 0.0;
      hit.point = o;
    }
    hit.normal = out.dot(d) > 0 ? out : -out;
    hit.reflectance = s.reflectance;
    hit.obstacle = s.obstacle;
    hit.robot = -1;
  } else if (best_circle >= 0) {
    const Circle& k = circles[best_circle];
    hit.normal = (hit.point - k.center).normalized();
    hit.reflectance = k.reflectance;
    hit.obstacle = k.obstacle;
    hit.robot = -1;
  } else {
    hit.normal = (hit.point - robot_center_[best_robot]).normalized();
    hit.reflectance = 1.0;
    hit.obstacle = -1;
    hit.robot = best_robot;
  }
  return true;
}

}  // namespace swarmmap::sim

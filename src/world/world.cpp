#include "world/world.hpp"

#include <algorithm>
#include <limits>

namespace swarmmap::world {

std::array<Vec2, 4> OrientedBox::corners() const {
  const Vec2 u = Vec2::from_angle(yaw) * (length / 2);
  const Vec2 v = Vec2::from_angle(yaw).perp() * (thickness / 2);
  return {center - u - v, center + u - v, center + u + v, center - u + v};
}

bool Region::contains(Vec2 p) const {
  // Even-odd rule; points on the boundary count as inside for axis-aligned rectangles.
  bool inside = false;
  const std::size_t n = polygon.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Vec2 a = polygon[i], b = polygon[j];
    if ((a.y > p.y) != (b.y > p.y)) {
      const double x = a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y);
      if (p.x < x) inside = !inside;
    }
  }
  return inside;
}

Vec2 Region::centroid() const {
  double a2 = 0;
  Vec2 c;
  const std::size_t n = polygon.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 p = polygon[i], q = polygon[(i + 1) % n];
    const double cr = p.cross(q);
    a2 += cr;
    c += (p + q) * cr;
  }
  if (a2 == 0) return n ? polygon[0] : Vec2{};
  return c / (3 * a2);
}

Bounds World::bounds() const {
  constexpr double inf = std::numeric_limits<double>::infinity();
  Bounds b{{inf, inf}, {-inf, -inf}};
  auto add = [&](Vec2 p) {
    b.min.x = std::min(b.min.x, p.x);
    b.min.y = std::min(b.min.y, p.y);
    b.max.x = std::max(b.max.x, p.x);
    b.max.y = std::max(b.max.y, p.y);
  };
  if (arena) {
    const Bounds in = arena->inner();
    add(in.min - Vec2{arena->wall_thickness, arena->wall_thickness});
    add(in.max + Vec2{arena->wall_thickness, arena->wall_thickness});
  }
  for (const auto* list : {&walls, &boxes})
    for (const auto& o : *list)
      for (const auto& c : o.corners()) add(c);
  for (const auto& p : polygons)
    for (const auto& v : p.vertices) add(v);
  for (const auto& d : discs) {
    add(d.center - Vec2{d.radius, d.radius});
    add(d.center + Vec2{d.radius, d.radius});
  }
  for (const auto& r : sections)
    for (const auto& v : r.polygon) add(v);
  for (const auto& s : starts)
    for (const auto& p : s.poses) add(p.position);
  for (const auto& g : goals) {
    add(g.center - Vec2{g.radius, g.radius});
    add(g.center + Vec2{g.radius, g.radius});
  }
  if (source_grid) {
    add(source_grid->origin);
    add(source_grid->origin + Vec2{source_grid->occupied.width() * source_grid->resolution_m,
                                   source_grid->occupied.height() * source_grid->resolution_m});
  }
  if (b.min.x > b.max.x) return {};
  return b;
}

const StartSet* World::find_start(const std::string& n) const {
  for (const auto& s : starts)
    if (s.name == n) return &s;
  return nullptr;
}

const Goal* World::find_goal(const std::string& n) const {
  for (const auto& g : goals)
    if (g.name == n) return &g;
  return nullptr;
}

}  // namespace swarmmap::world

#include "sim/static_geometry.hpp"

#include <fmt/format.h>
#include <algorithm>

#include "world/polygon_ops.hpp"

namespace swarmmap::sim {

void StaticGeometry::add_outline(ObstacleKind kind, int index, std::string name,
                                 std::vector<Vec2> outline, const world::Surface& surface) {
  const int id = static_cast<int>(obstacles_.size());
  // Counter-clockwise, so every segment's outward side is known (sensing from inside a solid).
  double area2 = 0;
  for (std::size_t i = 0; i < outline.size(); ++i)
    area2 += outline[i].cross(outline[(i + 1) % outline.size()]);
  if (area2 < 0) std::reverse(outline.begin(), outline.end());
  const std::size_t n = outline.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a = outline[i], b = outline[(i + 1) % n], e = b - a;
    segments_.push_back(
        {a, b, e, Vec2{e.y, -e.x}.normalized(), surface.reflectance, surface.height_m, id});
  }
  obstacles_.push_back({kind, index, std::move(name), std::move(outline), {}, 0.0});
}

StaticGeometry::StaticGeometry(const world::World& world) : arena_(world.arena) {
  if (world.arena) {
    const world::Arena& a = *world.arena;
    const world::Bounds in = a.inner();
    const double t = a.wall_thickness;
    const world::Surface s{1.0, a.wall_height};
    // South, east, north, west sides, each a box just outside the inner face.
    const Vec2 lo = in.min, hi = in.max;
    const std::vector<std::vector<Vec2>> sides = {
        {{lo.x - t, lo.y - t}, {hi.x + t, lo.y - t}, {hi.x + t, lo.y}, {lo.x - t, lo.y}},
        {{hi.x, lo.y - t}, {hi.x + t, lo.y - t}, {hi.x + t, hi.y + t}, {hi.x, hi.y + t}},
        {{lo.x - t, hi.y}, {hi.x + t, hi.y}, {hi.x + t, hi.y + t}, {lo.x - t, hi.y + t}},
        {{lo.x - t, lo.y - t}, {lo.x, lo.y - t}, {lo.x, hi.y + t}, {lo.x - t, hi.y + t}}};
    const char* names[] = {"arena south wall", "arena east wall", "arena north wall",
                           "arena west wall"};
    for (int i = 0; i < 4; ++i) add_outline(ObstacleKind::Arena, i, names[i], sides[i], s);
  }
  auto box_name = [](const world::OrientedBox& b, const char* what, std::size_t i) {
    return b.name.empty() ? fmt::format("{}({})", what, i) : b.name;
  };
  for (std::size_t i = 0; i < world.walls.size(); ++i) {
    const auto c = world.walls[i].corners();
    add_outline(ObstacleKind::Wall, static_cast<int>(i), box_name(world.walls[i], "wall", i),
                {c.begin(), c.end()}, world.walls[i].surface);
  }
  for (std::size_t i = 0; i < world.boxes.size(); ++i) {
    const auto c = world.boxes[i].corners();
    add_outline(ObstacleKind::Box, static_cast<int>(i), box_name(world.boxes[i], "box", i),
                {c.begin(), c.end()}, world.boxes[i].surface);
  }
  for (std::size_t i = 0; i < world.polygons.size(); ++i) {
    const auto& p = world.polygons[i];
    add_outline(ObstacleKind::Polygon, static_cast<int>(i),
                p.name.empty() ? fmt::format("polygon({})", i) : p.name, p.vertices, p.surface);
  }
  for (std::size_t i = 0; i < world.discs.size(); ++i) {
    const auto& d = world.discs[i];
    const int id = static_cast<int>(obstacles_.size());
    circles_.push_back({d.center, d.radius, d.surface.reflectance, d.surface.height_m, id});
    obstacles_.push_back({ObstacleKind::Disc,
                          static_cast<int>(i),
                          d.name.empty() ? fmt::format("disc({})", i) : d.name,
                          {},
                          d.center,
                          d.radius});
  }
  bounds_ = world.bounds();
}

std::optional<int> StaticGeometry::overlapping_obstacle(Vec2 c, double r) const {
  for (const Segment& s : segments_)
    if (world::distance_to_segment(c, s.a, s.b) < r) return s.obstacle;
  for (const Circle& k : circles_)
    if (distance(c, k.center) < r + k.radius) return k.obstacle;
  for (std::size_t i = 0; i < obstacles_.size(); ++i)
    if (!obstacles_[i].outline.empty() && world::point_in_polygon(obstacles_[i].outline, c))
      return static_cast<int>(i);
  return std::nullopt;
}

}  // namespace swarmmap::sim

#include "world/footprint.hpp"

#include <algorithm>
#include <limits>

#include "world/polygon_ops.hpp"

namespace swarmmap::world {

std::vector<OrientedBox> arena_walls(const Arena& a) {
  const Bounds in = a.inner();
  const double t = a.wall_thickness;
  const double w = in.width() + 2 * t;  // the east and west walls' corners are covered by these
  Surface s;
  s.height_m = a.wall_height;
  auto wall = [&](const char* name, Vec2 c, double yaw, double len) {
    OrientedBox b;
    b.name = name;
    b.center = c;
    b.yaw = yaw;
    b.length = len;
    b.thickness = t;
    b.surface = s;
    return b;
  };
  const Vec2 c = a.center;
  return {wall("arena_south", {c.x, in.min.y - t / 2}, 0.0, w),
          wall("arena_north", {c.x, in.max.y + t / 2}, 0.0, w),
          wall("arena_west", {in.min.x - t / 2, c.y}, kPi / 2, in.height()),
          wall("arena_east", {in.max.x + t / 2, c.y}, kPi / 2, in.height())};
}

Footprints footprints(const World& world) {
  Footprints f;
  auto add_box = [&](const OrientedBox& b) {
    const auto c = b.corners();
    f.polygons.emplace_back(c.begin(), c.end());
  };
  if (world.arena)
    for (const auto& b : arena_walls(*world.arena)) add_box(b);
  for (const auto& b : world.walls) add_box(b);
  for (const auto& b : world.boxes) add_box(b);
  for (const auto& p : world.polygons) f.polygons.push_back(p.vertices);
  f.discs = world.discs;
  return f;
}

double clearance(const World& world, Vec2 p) {
  const Footprints f = footprints(world);
  double d = std::numeric_limits<double>::infinity();
  for (const auto& poly : f.polygons) d = std::min(d, distance_to_polygon(poly, p));
  for (const auto& disc : f.discs)
    d = std::min(d, std::max(0.0, distance(p, disc.center) - disc.radius));
  return d;
}

}  // namespace swarmmap::world

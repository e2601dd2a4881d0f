// The 2D footprints of a world's obstacles: every wall, box, polygon and arena wall as a convex or
// simple polygon, every disc as a disc. One list that rasterising, clearance and rendering share.
#pragma once

#include <vector>

#include "world/world.hpp"

namespace swarmmap::world {

/// The four boundary walls of an arena, outside its inner faces (as Webots RectangleArena).
std::vector<OrientedBox> arena_walls(const Arena& arena);

struct Footprints {
  std::vector<std::vector<Vec2>> polygons;  ///< counter-clockwise vertex lists (m)
  std::vector<Disc> discs;
};

/// Footprints of all static obstacles, arena walls included.
Footprints footprints(const World& world);

/// Distance (m) from p to the nearest obstacle footprint; 0 inside one. Infinity when the world
/// has no obstacles.
double clearance(const World& world, Vec2 p);

}  // namespace swarmmap::world

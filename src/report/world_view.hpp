// A top view of a world as a Figure: arena, walls, boxes, polygons, discs (grid worlds: their
// exact cells), sections with their names at their centroids, starts as pose arrows, goals as
// discs, robots with their sensor directions.
#pragma once

#include <string>

#include "report/figure.hpp"
#include "world/world.hpp"

namespace swarmmap::report {

struct WorldViewOptions {
  int width_px = 900;
  int height_px = 900;
  bool sensor_rays = true;  ///< draw each placed robot's sensor directions
};

/// Draws the world into a fresh figure (axes = the world bounds plus a margin).
void draw_world(Figure& fig, const world::World& world, const WorldViewOptions& opt);
/// draw_world into a PNG written atomically at path.
void render_world_png(const world::World& world, const std::string& path,
                      const WorldViewOptions& opt = {});

}  // namespace swarmmap::report

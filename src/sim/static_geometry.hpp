// The world's static obstacles flattened for sensing and placement: every obstacle outline as
// line segments, every disc as a circle, each tagged with the obstacle it belongs to (kind,
// index in its World list, name) and the surface a sensor sees (reflectance, height).
// The arena boundary becomes four walls lying just outside its inner faces.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/vec2.hpp"
#include "world/world.hpp"

namespace swarmmap::sim {

enum class ObstacleKind { Arena, Wall, Box, Polygon, Disc };

struct ObstacleInfo {
  ObstacleKind kind = ObstacleKind::Wall;
  int index = -1;             ///< index in its World list (arena sides: 0..3)
  std::string name;           ///< "wall(3)", the file's name when it has one
  std::vector<Vec2> outline;  ///< counter-clockwise polygon (reordered if given clockwise);
                              ///< empty for discs
  Vec2 center;                ///< disc centre (discs only)
  double radius = 0.0;        ///< disc radius (m, discs only)
};

struct Segment {
  Vec2 a, b;     ///< end points (m)
  Vec2 e;        ///< b - a (m)
  Vec2 outward;  ///< unit normal pointing out of the solid (outlines are CCW)
  double reflectance = 1.0;
  double height_m = 0.1;
  int obstacle = -1;  ///< index into StaticGeometry::obstacles
};

struct Circle {
  Vec2 center;
  double radius = 0.0;  ///< m
  double reflectance = 1.0;
  double height_m = 0.1;
  int obstacle = -1;
};

class StaticGeometry {
 public:
  explicit StaticGeometry(const world::World& world);

  const std::vector<Segment>& segments() const { return segments_; }
  const std::vector<Circle>& circles() const { return circles_; }
  const std::vector<ObstacleInfo>& obstacles() const { return obstacles_; }
  /// Bounds of all geometry (m); the placement limit when the world has no arena.
  const world::Bounds& bounds() const { return bounds_; }
  const std::optional<world::Arena>& arena() const { return arena_; }

  /// The first obstacle a disc (centre, radius m) overlaps or lies inside, if any.
  std::optional<int> overlapping_obstacle(Vec2 center, double radius) const;

 private:
  void add_outline(ObstacleKind kind, int index, std::string name, std::vector<Vec2> outline,
                   const world::Surface& surface);
  std::vector<Segment> segments_;
  std::vector<Circle> circles_;
  std::vector<ObstacleInfo> obstacles_;
  world::Bounds bounds_;
  std::optional<world::Arena> arena_;
};

}  // namespace swarmmap::sim

// A world: the static geometry of an arena plus its named regions, starts and goals. Every
// loader (swarmmap YAML, Webots .wbt, ROS map, Moving AI .map, PNG bitmap) returns this.
// Frame: world x east, y north, metres; yaw in rad counter-clockwise from +x (REP-103).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/grid.hpp"
#include "core/pose2.hpp"
#include "core/robot_description.hpp"

namespace swarmmap::world {

/// Axis-aligned bounds (m).
struct Bounds {
  Vec2 min{0, 0};
  Vec2 max{0, 0};
  double width() const { return max.x - min.x; }
  double height() const { return max.y - min.y; }
  bool contains(Vec2 p) const {
    return p.x >= min.x && p.x <= max.x && p.y >= min.y && p.y <= max.y;
  }
};

/// Surface properties shared by every obstacle.
struct Surface {
  double reflectance = 1.0;  ///< for infra-red sensors (Webots: red channel of the colour), 0..1
  double height_m = 0.1;     ///< obstacles lower than a sensor's height are not seen by it
};

/// A box of size length (along yaw) x thickness, centred at center. Walls and boxes both.
struct OrientedBox {
  std::string name;
  Vec2 center;
  double yaw = 0.0;        ///< rad
  double length = 0.0;     ///< m, along the box's own x (its yaw direction)
  double thickness = 0.0;  ///< m, along the box's own y
  Surface surface;
  int source_line = 0;  ///< line in the file it came from (0 = generated)
  /// The four corners, counter-clockwise.
  std::array<Vec2, 4> corners() const;
};

struct Polygon {
  std::string name;
  std::vector<Vec2> vertices;  ///< counter-clockwise, not closed (first != last)
  Surface surface;
  int source_line = 0;
};

struct Disc {
  std::string name;
  Vec2 center;
  double radius = 0.0;
  Surface surface;
  int source_line = 0;
};

/// The square boundary of a Webots RectangleArena-like floor (inner faces at center +- size/2).
struct Arena {
  Vec2 center;
  double size_x = 0.0;
  double size_y = 0.0;
  double wall_thickness = 0.01;
  double wall_height = 0.1;
  Bounds inner() const {
    return {{center.x - size_x / 2, center.y - size_y / 2},
            {center.x + size_x / 2, center.y + size_y / 2}};
  }
};

/// A named region (thesis map-1 sections): a polygon, counter-clockwise.
struct Region {
  std::string name;  ///< "1" ... "9" for the thesis sections
  std::vector<Vec2> polygon;
  bool contains(Vec2 p) const;
  Vec2 centroid() const;
};

/// A named start: one pose, or several for a team ("team").
struct StartSet {
  std::string name;
  std::vector<Pose2> poses;
};

/// A goal disc (the thesis checkpoint).
struct Goal {
  std::string name;
  Vec2 center;
  double radius = 0.0;
  bool contains(Vec2 p) const { return distance(p, center) <= radius; }
};

/// A robot placed in the world by its source file (Webots Robot nodes).
struct PlacedRobot {
  std::string name;
  Pose2 pose;
  RobotDescription description;
};

/// An occupancy bitmap a world was made from (ROS map, Moving AI, PNG), kept so that grid
/// algorithms can use the exact cells. Cell (x, y) covers
/// [origin.x + x*res, origin.x + (x+1)*res) x [origin.y + y*res, ...): row 0 is the SOUTH row.
struct SourceGrid {
  Grid<std::uint8_t> occupied;  ///< 1 = obstacle, 0 = free
  double resolution_m = 1.0;
  Vec2 origin;  ///< world position of the lower-left corner of cell (0, 0)
  /// For Moving AI maps: row 0 of the file is the NORTH row; file_row(y) = height - 1 - y.
  bool file_rows_top_down = false;
};

struct World {
  std::string name;
  std::string source_path;
  std::optional<Arena> arena;
  std::vector<OrientedBox> walls;
  std::vector<OrientedBox> boxes;
  std::vector<Polygon> polygons;
  std::vector<Disc> discs;
  std::vector<Region> sections;
  std::vector<StartSet> starts;
  std::vector<Goal> goals;
  std::vector<PlacedRobot> robots;
  std::optional<SourceGrid> source_grid;

  /// Bounds of all geometry (arena, obstacles, regions, starts, goals).
  Bounds bounds() const;
  const StartSet* find_start(const std::string& name) const;
  const Goal* find_goal(const std::string& name) const;
};

}  // namespace swarmmap::world

// Ray casting against the static geometry and the robots, through a uniform grid
// (Amanatides & Woo 1987, "A fast voxel traversal algorithm for ray tracing"). Each cell lists
// the segments and circles that cross it (compressed rows, built once) and the robot discs
// over it (rebuilt by set_robots when a disc covers other cells). A ray visits cells in order
// and stops as soon as its best hit lies before the exit of the current cell; a segment the
// previous cell listed too is not tested again. No allocation per ray. The robots' lists are
// linked lists through a flat array, and only the cells used last time are cleared, so moving
// few robots over a large grid costs nothing per empty cell.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "sim/static_geometry.hpp"

namespace swarmmap::sim {

struct RayHit {
  double distance_m = 0.0;  ///< along the ray from its origin
  Vec2 point;               ///< world point (m)
  Vec2 normal;              ///< unit surface normal facing the ray
  double reflectance = 1.0;
  int obstacle = -1;  ///< StaticGeometry obstacle index, or -1 for a robot
  int robot = -1;     ///< robot index, or -1 for an obstacle
};

class RayCaster {
 public:
  /// Builds the grid over the geometry's bounds (plus a margin) with square cells of cell_m.
  RayCaster(const StaticGeometry& geometry, double cell_m);

  /// Robots as discs (centre m, radius m), indexed as given. Call again when they move.
  void set_robots(std::span<const Vec2> centers, std::span<const double> radii);

  /// Nearest hit of the ray origin + t * dir (dir a unit vector), 0 <= t <= max_range_m,
  /// against obstacles at least min_height_m tall and every robot except skip_robot. An origin
  /// inside a solid (obstacle or robot) hits it at distance 0.
  bool cast(Vec2 origin, Vec2 dir, double max_range_m, double min_height_m, int skip_robot,
            RayHit& hit) const {
    return cast(origin.x, origin.y, dir.x, dir.y, max_range_m, min_height_m, skip_robot, hit);
  }
  /// The same with the vectors as coordinates. (GCC passes a Vec2 argument through the stack
  /// as two 8-byte stores and reads it back as one 16-byte load, which cannot be forwarded and
  /// stalls every ray; coordinates in registers avoid that.)
  bool cast(double ox, double oy, double dx, double dy, double max_range_m, double min_height_m,
            int skip_robot, RayHit& hit) const;

  /// True when no obstacle (of any height) and no robot other than skip_robot comes within
  /// `radius_m` of `center` (robots as given to the last set_robots).
  /// `hint`, if given, is a segment index (or -1) tested first and updated to the segment that
  /// touched: keep one per disc across calls. It changes the cost, never the answer.
  bool disc_is_clear(const Vec2& center, double radius_m, int skip_robot,
                     int* hint = nullptr) const;

  double cell_m() const { return cell_; }
  int nx() const { return nx_; }
  int ny() const { return ny_; }

 private:
  int cell_x(double x) const;
  int cell_y(double y) const;
  const StaticGeometry& geometry_;
  double cell_ = 0.25;
  Vec2 origin_;      ///< lower-left corner of the grid (m)
  Vec2 far_corner_;  ///< upper-right corner of the grid (m)
  int nx_ = 1, ny_ = 1;
  // Per cell, one 16-byte record: static items [begin, circles) are segment indices and
  // [circles, end) circle indices into static_items_; robot_head is the cell's first robot
  // entry or -1. A ray reads one record per cell visited.
  struct CellEntry {
    std::int32_t begin, circles, end, robot_head;
  };
  std::vector<CellEntry> cells_;
  /// Segment entries: index in the low 28 bits, and 4 bits naming the side neighbours
  /// (left, right, below, above) whose lists hold the same segment. Circle entries: the index.
  std::vector<std::uint32_t> static_items_;
  struct RobotEntry {
    std::int32_t robot;
    std::int32_t next;  ///< next entry of the same cell, -1 at the end
  };
  std::vector<RobotEntry> robot_entries_;
  std::vector<std::int32_t> robot_cells_;  ///< cells with a robot (cleared on the next call)
  struct CellRange {
    int x0, x1, y0, y1;  ///< inclusive cell index ranges a robot's disc covers
  };
  std::vector<CellRange> robot_ranges_;  ///< per robot, as listed by the last set_robots
  struct HotSegment {                    ///< what the ray test reads, packed (40 bytes)
    double ax, ay, ex, ey, height_m;
  };
  std::vector<HotSegment> hot_;
  std::vector<Vec2> robot_center_;
  std::vector<double> robot_radius_;
};

}  // namespace swarmmap::sim

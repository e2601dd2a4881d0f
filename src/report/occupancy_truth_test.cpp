// The occupancy grid built from perfect lidar scans of a known room, compared cell by cell with
// the room rasterised at the grid's cell size (mapping + world + eval together: report is the
// module that may use all three).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/angle.hpp"
#include "core/rng.hpp"
#include "eval/map_score.hpp"
#include "mapping/inverse_sensor_model.hpp"
#include "mapping/occupancy_grid.hpp"

namespace swarmmap {
namespace {

// A 4 m x 3 m arena with a box whose edges fall between cell boundaries and a box turned 30 deg.
world::World room() {
  world::World w;
  w.name = "room";
  w.arena = world::Arena{{0, 0}, 4.0, 3.0, 0.1, 0.5};
  world::OrientedBox a;
  a.name = "a";
  a.center = {0.763, -0.412};
  a.length = 0.517;
  a.thickness = 0.331;
  a.surface.height_m = 0.5;
  world::OrientedBox b = a;
  b.name = "b";
  b.center = {-0.9, 0.55};
  b.yaw = deg2rad(30);
  b.length = 0.8;
  b.thickness = 0.2;
  w.boxes = {a, b};
  return w;
}

// Distance along a ray to the nearest face: the arena's inner faces and each box's four edges.
double cast(const world::World& w, Vec2 o, Vec2 d) {
  double best = std::numeric_limits<double>::infinity();
  const world::Bounds in = w.arena->inner();
  if (d.x > 0) best = std::min(best, (in.max.x - o.x) / d.x);
  if (d.x < 0) best = std::min(best, (in.min.x - o.x) / d.x);
  if (d.y > 0) best = std::min(best, (in.max.y - o.y) / d.y);
  if (d.y < 0) best = std::min(best, (in.min.y - o.y) / d.y);
  for (const auto& b : w.boxes) {
    const auto c = b.corners();
    for (int k = 0; k < 4; ++k) {
      const Vec2 p = c[k], e = c[(k + 1) % 4] - c[k];
      const double den = d.cross(e);
      if (std::abs(den) < 1e-12) continue;
      const double t = (p - o).cross(e) / den, u = (p - o).cross(d) / den;
      if (t > 0 && u >= 0 && u <= 1) best = std::min(best, t);
    }
  }
  return best;
}

struct Built {
  eval::MapTruth truth;
  eval::MapScore score;
};

// Eight poses around the room, 1,450-beam scans (noisy when rng is given, with the RPLidar A1
// profile's 0.5 cm + 1 % sigma), into a 2.5 cm grid whose frame is the robot's: the start at
// world (-1.6, -1.2) is its origin. Every cell the map knows is compared with the truth.
Built build_and_score(Rng* rng, int turns) {
  const world::World w = room();
  const Vec2 start{-1.6, -1.2};
  LidarSpec spec;
  if (!rng) spec.range_noise_m = spec.range_noise_rel = 0.0;
  mapping::OccupancyGrid grid;
  mapping::ScanUpdate u;
  const Vec2 poses[8] = {{-1.6, -1.2}, {0.0, -1.0}, {1.6, -1.1}, {1.7, 0.2},
                         {1.5, 1.2},   {0.0, 1.2},  {-1.7, 1.2}, {-0.2, 0.1}};
  for (int turn = 0; turn < turns; ++turn)
    for (const Vec2& p : poses) {
      LidarScan scan;
      scan.angle_min_rad = -kPi;
      scan.angle_increment_rad = kTwoPi / spec.points_per_scan;
      scan.max_range_m = spec.max_range_m;
      for (int k = 0; k < spec.points_per_scan; ++k) {
        double r = cast(w, p, Vec2::from_angle(scan.angle_min_rad + k * scan.angle_increment_rad));
        if (rng) r += spec.range_noise_m * rng->normal() + spec.range_noise_rel * r * rng->normal();
        scan.ranges_m.push_back(r >= spec.min_range_m && r <= spec.max_range_m
                                    ? static_cast<float>(r)
                                    : std::numeric_limits<float>::infinity());
      }
      u.clear();
      mapping::add_lidar_scan(u, Pose2(p - start, 0.0), scan, spec);
      grid.insert(u);
    }
  Built b{eval::make_map_truth(w, grid.cell_m(), start), {}};
  b.score = eval::score_map(b.truth, grid.snapshot(), Pose2(start, 0.0));
  return b;
}

// Noise-free. The map can only be wrong where a surface cuts a cell: a truth cell is occupied
// when an obstacle overlaps any part of it, and a beam on its way to a neighbouring hit may
// cross that cell's free part. Of the ~19,000 cells known about 740 are surface cells
// ((14 m arena + 3.3 m of box faces) / 2.5 cm), so 0.99 allows a quarter of them to be wrong;
// every other cell must agree. Recall: surface cells hidden from all eight poses (behind the
// boxes' corners) stay unknown, hence 0.85 and not 1.
TEST(OccupancyTruth, PerfectLidarScansOfAKnownRoomMatchTheRasterisedTruth) {
  const Built b = build_and_score(nullptr, 1);
  const eval::MapScore& s = b.score;
  EXPECT_GT(s.known_cells, 18000);
  EXPECT_GE(s.map_accuracy, 0.99);
  EXPECT_GE(s.occupied_precision, 0.99);  // a hit lies on a surface: its cell overlaps the obstacle
  EXPECT_GE(s.occupied_recall, 0.85);
  EXPECT_GE(s.explored_fraction, 0.99);  // eight poses see the whole room
  EXPECT_LE(s.false_free_cells + s.false_occupied_cells, b.truth.surface_cells / 4);
}

// With the A1's range noise (sigma 1.5 cm at 1 m, 3.5 cm at 3 m: one to one and a half cells),
// three turns of the eight poses. Short readings now end in the free cell in front of a surface,
// and one hit in a scan outweighs that scan's misses of the cell (the one-update rule applies
// hits first), so about one ring of cells in front of each surface reads occupied: ~740 cells of
// ~20,000, hence 0.95 and not 0.99 (measured: 0.970). The dangerous error stays rare: free
// space stops 2 sigma short of each reading, so a long reading seldom clears the surface cell
// (measured: 7 false free cells; bound: a tenth of the surface cells).
TEST(OccupancyTruth, NoisyLidarScansOfAKnownRoomKeepFalseFreeRare) {
  Rng rng(42);
  const Built b = build_and_score(&rng, 3);
  const eval::MapScore& s = b.score;
  EXPECT_GE(s.map_accuracy, 0.95);
  EXPECT_GE(s.explored_fraction, 0.95);
  EXPECT_GE(s.occupied_recall, 0.95);
  EXPECT_LE(s.false_free_cells, b.truth.surface_cells / 10);
}

}  // namespace
}  // namespace swarmmap

// Inserting RPLidar A1 scans (1,450 beams, 0.15-12 m) into the occupancy grid (2.5 cm cells), on
// ranges ray-cast against a world: thesis map 1 (a 5 m arena of corridors: short beams) and a
// 16 m x 10 m room with furniture-sized boxes (long beams). The grid is warm (grown to hold every
// scan once), as on a robot that has seen the place; each iteration is one scan: the inverse
// model (add_lidar_scan) plus OccupancyGrid::insert.
//
// Counters: cell_visits/s = cells the traversal walks (every cell of every beam, the hit cells
// included), the figure the 100 M cell updates/s target is about; distinct_cells/s =
// cells whose value one scan may change (each counted once per scan, the one-update rule).
#include <benchmark/benchmark.h>

#include <set>
#include <utility>
#include <vector>

#include "core/angle.hpp"
#include "core/rng.hpp"
#include "mapping/grid_ray.hpp"
#include "mapping/inverse_sensor_model.hpp"
#include "mapping/occupancy_grid.hpp"
#include "sim/ray_caster.hpp"
#include "sim/static_geometry.hpp"
#include "world/load_world.hpp"

namespace swarmmap::bench {
namespace {

world::World big_room() {
  world::World w;
  w.name = "room-16x10";
  w.arena = world::Arena{{0, 0}, 16.0, 10.0, 0.1, 0.5};
  Rng rng(5);
  for (int k = 0; k < 12; ++k) {
    world::OrientedBox b;
    b.name = "box" + std::to_string(k);
    b.center = {rng.uniform(-7, 7), rng.uniform(-4, 4)};
    b.yaw = rng.uniform(0, kPi);
    b.length = rng.uniform(0.4, 1.6);
    b.thickness = rng.uniform(0.4, 0.8);
    b.surface.height_m = 0.5;
    w.boxes.push_back(b);
  }
  return w;
}

struct Scans {
  std::vector<Pose2> poses;
  std::vector<LidarScan> scans;
  double visits_per_scan = 0, distinct_per_scan = 0;
};

Scans make_scans(const world::World& w, Vec2 lo, Vec2 hi) {
  const sim::StaticGeometry g(w);
  const sim::RayCaster caster(g, 0.25);
  LidarSpec spec;  // RPLidar A1: 1,450 points, 0.15-12 m
  Scans s;
  Rng rng(7);
  while (s.poses.size() < 32) {
    const Vec2 p{rng.uniform(lo.x, hi.x), rng.uniform(lo.y, hi.y)};
    if (g.overlapping_obstacle(p, 0.1)) continue;
    s.poses.emplace_back(p, rng.uniform(-kPi, kPi));
    LidarScan scan;
    scan.angle_min_rad = -kPi;
    scan.angle_increment_rad = kTwoPi / spec.points_per_scan;
    scan.max_range_m = spec.max_range_m;
    scan.ranges_m.assign(spec.points_per_scan, std::numeric_limits<float>::infinity());
    sim::RayHit hit;
    for (int k = 0; k < spec.points_per_scan; ++k) {
      const double a = s.poses.back().yaw + scan.angle_min_rad + k * scan.angle_increment_rad;
      if (caster.cast(p, Vec2::from_angle(a), spec.max_range_m, 0.1, -1, hit) &&
          hit.distance_m >= spec.min_range_m)
        scan.ranges_m[k] = static_cast<float>(hit.distance_m);
    }
    s.scans.push_back(std::move(scan));
  }
  // What one scan walks, counted with the same traversal the grid uses.
  const double inv = 1.0 / 0.025;
  for (std::size_t i = 0; i < s.scans.size(); ++i) {
    mapping::ScanUpdate u;
    mapping::add_lidar_scan(u, s.poses[i], s.scans[i], spec);
    std::set<std::pair<int, int>> distinct;
    for (const Vec2& h : u.hits)
      distinct.emplace(int(std::floor(h.x * inv)), int(std::floor(h.y * inv)));
    s.visits_per_scan += u.hits.size();
    for (const auto& seg : u.free) {
      const mapping::RayWalk wk = mapping::prepare_ray_walk(seg.from * inv, seg.to * inv);
      s.visits_per_scan += wk.steps + 1;
      mapping::traverse_cells(seg.from * inv, seg.to * inv,
                              [&](int x, int y) { distinct.emplace(x, y); });
    }
    s.distinct_per_scan += distinct.size();
  }
  s.visits_per_scan /= s.scans.size();
  s.distinct_per_scan /= s.scans.size();
  return s;
}

void run(benchmark::State& state, const Scans& s) {
  mapping::OccupancyGrid grid;
  mapping::ScanUpdate u;
  const LidarSpec spec;
  for (std::size_t i = 0; i < s.scans.size(); ++i) {  // warm: the window holds every scan
    u.clear();
    mapping::add_lidar_scan(u, s.poses[i], s.scans[i], spec);
    grid.insert(u);
  }
  std::size_t i = 0;
  for (auto _ : state) {
    u.clear();
    mapping::add_lidar_scan(u, s.poses[i], s.scans[i], spec);
    grid.insert(u);
    benchmark::DoNotOptimize(grid.version());
    i = (i + 1) % s.scans.size();
  }
  state.counters["cell_visits"] =
      benchmark::Counter(s.visits_per_scan, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["distinct_cells"] =
      benchmark::Counter(s.distinct_per_scan, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["visits_per_scan"] = s.visits_per_scan;
}

void BM_LidarScanInsertMap1(benchmark::State& state) {
  static const Scans s =
      make_scans(world::load_world(std::string(SWARMMAP_ROOT) + "/worlds/thesis-map1.yaml").world,
                 {-2.45, -2.45}, {2.45, 2.45});
  run(state, s);
}
BENCHMARK(BM_LidarScanInsertMap1);

void BM_LidarScanInsertRoom16x10(benchmark::State& state) {
  static const Scans s = make_scans(big_room(), {-7.5, -4.5}, {7.5, 4.5});
  run(state, s);
}
BENCHMARK(BM_LidarScanInsertRoom16x10);

}  // namespace
}  // namespace swarmmap::bench

BENCHMARK_MAIN();

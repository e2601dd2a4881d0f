// Test and benchmark fixture: robot grids on thesis map 1 built as robots build them, with the
// simulator's ray caster (sim::RayCaster, what the simulated sensors cast against) and the
// inverse sensor model, each grid in its robot's own frame (its start pose). Links sim/ and
// world/: for tests and benchmarks only (the mapping library does not).
#pragma once

#include <cstdint>
#include <functional>

#include "core/angle.hpp"
#include "core/rng.hpp"
#include "mapping/inverse_sensor_model.hpp"
#include "mapping/occupancy_grid.hpp"
#include "sim/ray_caster.hpp"
#include "sim/static_geometry.hpp"
#include "sim/thesis_map1_fixture.hpp"

namespace swarmmap::mapping::testing {

struct Map1 {
  world::World world = sim::thesis_map1_world();
  sim::StaticGeometry geometry{world};
  sim::RayCaster caster{geometry, 0.25};
};

// A robot starting at `start` (world) scans `scans` times from random free poses (0.1 m clear of
// every obstacle) of the world region `region`: 360 beams to range_m, range noise sigma 0.01 m,
// each scan's pose off by N(0, 0.01 m) and N(0, 0.5 deg). Its grid is in its own frame.
inline OccupancyGrid robot_grid(const Map1& m, const Pose2& start,
                                const std::function<bool(Vec2)>& region, double range_m, int scans,
                                std::uint64_t seed) {
  Rng rng = Rng::stream(seed, "map_alignment_map1");
  OccupancyGrid grid;
  ScanUpdate scan;
  const double sigma = 0.01;
  int done = 0;
  while (done < scans) {
    const Pose2 truth(rng.uniform(-2.4, 2.4), rng.uniform(-2.4, 2.4), rng.uniform(-kPi, kPi));
    if (!region(truth.position) || !m.caster.disc_is_clear(truth.position, 0.1, -1)) continue;
    ++done;
    const Pose2 believed = start.inverse().compose(
        Pose2(truth.position + Vec2{rng.normal(0, 0.01), rng.normal(0, 0.01)},
              truth.yaw + deg2rad(rng.normal(0, 0.5))));
    scan.clear();
    for (int k = 0; k < 360; ++k) {
      const double a = deg2rad(k);
      sim::RayHit hit;
      const bool found =
          m.caster.cast(truth.position, Vec2::from_angle(truth.yaw + a), range_m, 0.0, -1, hit);
      if (found) {
        const double r = hit.distance_m + rng.normal(0, sigma);
        add_ray_reading(scan, believed.position, believed.yaw + a, r, false, 2 * sigma);
      } else {
        add_ray_reading(scan, believed.position, believed.yaw + a, range_m - 3 * sigma, true, 0.0);
      }
    }
    grid.insert(scan);
  }
  return grid;
}

}  // namespace swarmmap::mapping::testing

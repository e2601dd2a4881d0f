// Ray casts on thesis map 1: the simulator's grid traversal (RayCaster) against Box2D's
// b2World::RayCast (dynamic tree), the same 2 m rays from the same free points.
#include <benchmark/benchmark.h>

#include <vector>

#include "core/angle.hpp"
#include "core/rng.hpp"
#include "sim/box2d_world.hpp"
#include "sim/ray_caster.hpp"
#include "world/load_world.hpp"

namespace swarmmap::bench {
namespace {

struct Rays {
  std::vector<Vec2> origin, dir;
};

Rays make_rays(const sim::StaticGeometry& g) {
  Rays r;
  Rng rng(3);
  while (r.origin.size() < 4096) {
    const Vec2 o{rng.uniform(-2.45, 2.45), rng.uniform(-2.45, 2.45)};
    if (g.overlapping_obstacle(o, 0.08)) continue;
    r.origin.push_back(o);
    r.dir.push_back(Vec2::from_angle(rng.uniform(-kPi, kPi)));
  }
  return r;
}

const world::World& map1() {
  static const world::World w =
      world::load_world(std::string(SWARMMAP_ROOT) + "/worlds/thesis-map1.yaml").world;
  return w;
}

void BM_RayCasterGrid(benchmark::State& state) {
  const sim::StaticGeometry g(map1());
  const sim::RayCaster caster(g, state.range(0) / 100.0);
  const Rays rays = make_rays(g);
  std::size_t i = 0;
  sim::RayHit hit;
  for (auto _ : state) {
    benchmark::DoNotOptimize(caster.cast(rays.origin[i], rays.dir[i], 2.0, 0.085, -1, hit));
    i = (i + 1) & 4095;
  }
  state.counters["rays"] = benchmark::Counter(1, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_RayCasterGrid)->Arg(25)->Arg(50);

void BM_Box2dRayCast(benchmark::State& state) {
  const sim::StaticGeometry g(map1());
  const sim::Box2dWorld world(g);
  const Rays rays = make_rays(g);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(world.ray_cast_static(rays.origin[i], rays.dir[i], 2.0));
    i = (i + 1) & 4095;
  }
  state.counters["rays"] = benchmark::Counter(1, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_Box2dRayCast);

}  // namespace
}  // namespace swarmmap::bench

BENCHMARK_MAIN();

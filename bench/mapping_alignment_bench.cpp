// Map alignment with unknown relative pose (mapping/map_alignment.hpp) on map-1-sized grids: two
// robots' grids of thesis map 1 built with the simulator's ray caster and the inverse sensor
// model (mapping/map1_robot_grids.hpp), overlapping (x < 0.3 and x > -0.5, 2 m range) as in
// map_alignment_map1_test. One iteration = one full alignment (every rotation, branch and
// bound, refinement, omega). Counters: rotations, branch-and-bound nodes, B's occupied cells.
#include <benchmark/benchmark.h>

#include <cstdio>

#include "core/angle.hpp"
#include "mapping/map1_robot_grids.hpp"
#include "mapping/map_alignment.hpp"

namespace {

using namespace swarmmap;
using namespace swarmmap::mapping;

void BM_AlignMap1Robots(benchmark::State& state) {
  const testing::Map1 m;
  const Pose2 start_a(-2.31867, -2.11749, deg2rad(90));
  const Pose2 start_b(1.8, 1.2, deg2rad(-120));
  const OccupancyGrid a = testing::robot_grid(
      m, start_a, [](Vec2 p) { return p.x < 0.3; }, 2.0, 150, 1);
  const OccupancyGrid b = testing::robot_grid(
      m, start_b, [](Vec2 p) { return p.x > -0.5; }, 2.0, 150, 101);
  MapAlignmentConfig c;
  c.point_stride_cells = static_cast<int>(state.range(1));
  if (state.range(0) == 0) {  // a compass-aligned team: the yaw difference known to 10 deg
    c.rotation_guess_rad = wrap_angle(start_b.yaw - start_a.yaw);
    c.max_rotation_rad = deg2rad(10);
  }
  MapAligner aligner(c);
  MapAlignment r;
  for (auto _ : state) {
    r = aligner.align(a, b);
    benchmark::DoNotOptimize(r);
  }
  state.counters["rotations"] = static_cast<double>(r.rotations);
  state.counters["nodes"] = static_cast<double>(r.nodes);
  state.counters["b_occupied"] = static_cast<double>(r.b_occupied_cells);
  char label[96];
  std::snprintf(label, sizeof label, "omega %.4f %s", r.omega,
                r.accepted ? "accepted" : "rejected");
  state.SetLabel(label);
}
// Args: whole circle (1) or compass-aligned (0); point stride (cells).
BENCHMARK(BM_AlignMap1Robots)
    ->Args({1, 1})
    ->Args({1, 2})
    ->Args({0, 2})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);

}  // namespace

BENCHMARK_MAIN();

// The hot paths of `study thesis` that issue 14 item 31 and issue 15 s. 6 sped up:
//  - BM_SonarMeasure: one HC-SR04-like sonar (5 rays in a 15 deg cone) measured on thesis map 1
//    from free poses, the per-step work of the sonar variants (the echo rule was an acos per
//    ray, now a cosine threshold);
//  - BM_ManyMarkers: an hour's obstacle points (N markers along lines, as a laser run's) drawn
//    into a 900 x 900 figure, the obstacle-point plot (cairo filled every disc, now each disc is
//    stamped into a mask).
// Run pinned: taskset -c 0 build/bench/output_speed_bench (note cat /proc/loadavg).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/angle.hpp"
#include "core/rng.hpp"
#include "report/figure.hpp"
#include "sim/distance_sensor.hpp"
#include "sim/ray_caster.hpp"
#include "world/load_world.hpp"

namespace swarmmap::bench {
namespace {

const world::World& map1() {
  static const world::World w =
      world::load_world(std::string(SWARMMAP_ROOT) + "/worlds/thesis-map1.yaml").world;
  return w;
}

void BM_SonarMeasure(benchmark::State& state) {
  const sim::StaticGeometry g(map1());
  const sim::RayCaster caster(g, 0.25);
  DistanceSensorSpec s;
  s.name = "ds_0";
  s.height_m = 0.085;
  s.type = DistanceSensorType::Sonar;
  s.lookup_table = {{0, 2, 0}, {0.02, 2, 0.005}, {2, 200, 0.005}};
  s.number_of_rays = static_cast<int>(state.range(0));
  s.aperture_rad = 0.2618;
  s.gaussian_width = 1;
  s.resolution = 0.3;
  const sim::DistanceSensor sensor(s);
  std::vector<Pose2> poses;
  Rng place(5);
  while (poses.size() < 4096) {
    const Vec2 p{place.uniform(-2.4, 2.4), place.uniform(-2.4, 2.4)};
    if (!g.overlapping_obstacle(p, 0.08)) poses.push_back({p.x, p.y, place.uniform(-kPi, kPi)});
  }
  Rng rng(1);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(sensor.measure(poses[i], caster, -1, rng));
    i = (i + 1) & 4095;
  }
  state.counters["rays"] = benchmark::Counter(static_cast<double>(state.range(0)),
                                              benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_SonarMeasure)->Arg(1)->Arg(5);

void BM_ManyMarkers(benchmark::State& state) {
  // Points along 60 lines across a 5 m arena, as a laser hour's wall hits pile up.
  std::vector<Vec2> pts;
  Rng rng(2);
  const auto n = static_cast<std::size_t>(state.range(0));
  while (pts.size() < n) {
    const double y = 0.2 + 4.6 * static_cast<double>(pts.size() % 60) / 60.0;
    pts.push_back({rng.uniform(0.1, 4.9), y + rng.normal() * 0.01});
  }
  for (auto _ : state) {
    report::Figure fig(900, 900);
    fig.set_axes({0, 5, 0, 5, "x (m)", "y (m)", true, true});
    fig.markers(pts, report::colors::black, 1.2);
    benchmark::DoNotOptimize(fig.cairo());
  }
  state.counters["markers"] =
      benchmark::Counter(static_cast<double>(n), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_ManyMarkers)->Arg(20000)->Arg(550000)->Unit(benchmark::kMillisecond);

// The same points filled by cairo in paths of 4,096 discs (the one-path branch, called per
// chunk): what the plot cost before the stamps, for comparison in the same process.
void BM_ManyMarkersCairoPaths(benchmark::State& state) {
  std::vector<Vec2> pts;
  Rng rng(2);
  const auto n = static_cast<std::size_t>(state.range(0));
  while (pts.size() < n) {
    const double y = 0.2 + 4.6 * static_cast<double>(pts.size() % 60) / 60.0;
    pts.push_back({rng.uniform(0.1, 4.9), y + rng.normal() * 0.01});
  }
  for (auto _ : state) {
    report::Figure fig(900, 900);
    fig.set_axes({0, 5, 0, 5, "x (m)", "y (m)", true, true});
    for (std::size_t i = 0; i < n; i += 4096)
      fig.markers({pts.begin() + static_cast<std::ptrdiff_t>(i),
                   pts.begin() + static_cast<std::ptrdiff_t>(std::min(n, i + 4096))},
                  report::colors::black, 1.2);
    benchmark::DoNotOptimize(fig.cairo());
  }
  state.counters["markers"] =
      benchmark::Counter(static_cast<double>(n), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_ManyMarkersCairoPaths)->Arg(20000)->Arg(550000)->Unit(benchmark::kMillisecond);

// The sonar echo rule on its own over cosines in [0, 1]: acos per ray (before) against the
// threshold (now); the answers are the same (DistanceSensor.SonarCosineThreshold... test).
std::vector<double> cosines() {
  std::vector<double> c(4096);
  Rng rng(4);
  for (double& x : c) x = rng.uniform(0.0, 1.0);
  return c;
}
void BM_EchoRuleAcos(benchmark::State& state) {
  const std::vector<double> c = cosines();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(std::acos(c[i]) < sim::kSonarMaxIncidenceRad);
    i = (i + 1) & 4095;
  }
}
BENCHMARK(BM_EchoRuleAcos);
void BM_EchoRuleThreshold(benchmark::State& state) {
  const std::vector<double> c = cosines();
  const double t = sim::sonar_echo_min_cosine();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(c[i] >= t);
    i = (i + 1) & 4095;
  }
}
BENCHMARK(BM_EchoRuleThreshold);

}  // namespace
}  // namespace swarmmap::bench

BENCHMARK_MAIN();

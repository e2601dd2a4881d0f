// 1000 robots with six distance sensors each on a 100 m x 100 m world with obstacles
// (generated from a fixed seed), 32 ms step, scripted driving. Counter rtf = simulated seconds
// per wall-clock second on one core (target >= 1).
#include <benchmark/benchmark.h>

#include "core/error.hpp"
#include "core/rng.hpp"
#include "sim/robot_profile.hpp"
#include "sim/simulator.hpp"
#include "sim_scripted_driver.hpp"

namespace swarmmap::bench {
namespace {

world::World obstacle_field(std::uint64_t seed) {
  world::World w;
  w.name = "swarm field";
  w.arena = world::Arena{{0, 0}, 100, 100, 0.2, 0.3};
  Rng rng = Rng::stream(seed, "bench/field");
  for (int i = 0; i < 600; ++i) {  // boxes of 0.3 - 2 m
    world::OrientedBox b;
    b.center = {rng.uniform(-48, 48), rng.uniform(-48, 48)};
    b.yaw = rng.uniform(0, kPi);
    b.length = rng.uniform(0.3, 2.0);
    b.thickness = rng.uniform(0.3, 2.0);
    w.boxes.push_back(b);
  }
  for (int i = 0; i < 200; ++i) {  // walls of 2 - 8 m
    world::OrientedBox b;
    b.center = {rng.uniform(-45, 45), rng.uniform(-45, 45)};
    b.yaw = rng.below(2) ? 0.0 : kPi / 2;
    b.length = rng.uniform(2, 8);
    b.thickness = 0.1;
    w.walls.push_back(b);
  }
  return w;
}

void place_robots(sim::Simulator& s, const RobotDescription& d, int n, std::uint64_t seed) {
  Rng rng = Rng::stream(seed, "bench/starts");
  while (s.robot_count() < n) {
    try {
      s.add_robot(d, {rng.uniform(-49, 49), rng.uniform(-49, 49), rng.uniform(-kPi, kPi)});
    } catch (const Error&) {
      // occupied: draw again
    }
  }
}

void run_swarm(benchmark::State& state, const char* profile) {
  const world::World w = obstacle_field(11);
  const RobotDescription d =
      sim::load_robot_profile(std::string(SWARMMAP_ROOT) + "/profiles/" + profile + ".yaml")
          .description;
  sim::Simulator s(w, {0.032, 11, 0.5});
  place_robots(s, d, static_cast<int>(state.range(0)), 11);
  const double cruise = 0.25 / d.wheel_radius_m;  // 0.25 m/s
  for (auto _ : state) {
    scripted_drive(s, cruise, profile[0] == 't' ? 30.0 : 300.0);
    s.step();
  }
  state.counters["rtf"] = benchmark::Counter(0.032, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["robots"] = static_cast<double>(s.robot_count());
}

// Six single-ray lasers per robot (thesis-webots).
void BM_Swarm1000Lasers(benchmark::State& state) {
  run_swarm(state, "thesis-webots");
}
BENCHMARK(BM_Swarm1000Lasers)->Arg(1000)->Unit(benchmark::kMillisecond)->MinTime(2.0);

// Six five-ray ToF sensors per robot (pololu-3pi-plus: 30 rays per robot).
void BM_Swarm1000Tof(benchmark::State& state) {
  run_swarm(state, "pololu-3pi-plus");
}
BENCHMARK(BM_Swarm1000Tof)->Arg(1000)->Unit(benchmark::kMillisecond)->MinTime(2.0);

}  // namespace
}  // namespace swarmmap::bench

BENCHMARK_MAIN();

// One thesis robot (six lasers, every step) on thesis map 1 with a 3 ms step, scripted
// driving, map from worlds/thesis-map1.yaml. Counter rtf = simulated seconds per wall-clock second
// (target >= 2000).
#include <benchmark/benchmark.h>

#include "sim/robot_profile.hpp"
#include "sim/simulator.hpp"
#include "sim_scripted_driver.hpp"
#include "world/load_world.hpp"

namespace swarmmap::bench {
namespace {

void BM_ThesisRobotMap1(benchmark::State& state) {
  const world::World w =
      world::load_world(std::string(SWARMMAP_ROOT) + "/worlds/thesis-map1.yaml").world;
  const RobotDescription d =
      sim::load_robot_profile(std::string(SWARMMAP_ROOT) + "/profiles/thesis-webots.yaml")
          .description;
  sim::Simulator s(w, {0.003, 1, state.range(0) / 100.0});
  s.add_robot(d, {-2.31867, -2.11749, 1.5708});
  for (auto _ : state) {
    scripted_drive(s, 8.0, 25.0);
    s.step();
  }
  benchmark::DoNotOptimize(s.state_hash());
  state.counters["rtf"] = benchmark::Counter(0.003, benchmark::Counter::kIsIterationInvariantRate);
}
// Argument: the ray grid cell in cm.
BENCHMARK(BM_ThesisRobotMap1)->Arg(25)->Arg(50)->Arg(100)->Unit(benchmark::kMicrosecond);

// The same without the sensors' share: the Box2D step and the drive alone.
void BM_ThesisRobotMap1NoSensors(benchmark::State& state) {
  const world::World w =
      world::load_world(std::string(SWARMMAP_ROOT) + "/worlds/thesis-map1.yaml").world;
  RobotDescription d =
      sim::load_robot_profile(std::string(SWARMMAP_ROOT) + "/profiles/thesis-webots.yaml")
          .description;
  d.distance_sensors.clear();
  sim::Simulator s(w, {0.003, 1});
  s.add_robot(d, {-2.31867, -2.11749, 1.5708});
  long i = 0;
  for (auto _ : state) {
    const bool turn = (i++ / 300) % 2;
    s.set_command(0, turn ? WheelCommand{-2, 2} : WheelCommand{8, 8});
    s.step();
  }
  state.counters["rtf"] = benchmark::Counter(0.003, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_ThesisRobotMap1NoSensors)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace swarmmap::bench

BENCHMARK_MAIN();

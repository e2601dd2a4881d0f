// The thesis's team mission end to end (scenarios/team-map1.yaml): three robots, 3 ms step,
// explore 2 min, share through the radio and the fusion node, plan on the merged map and follow
// to the checkpoint; the run stops when every robot is done. Nothing is written (no run
// directory), so this is the simulation and the brains alone. Counter rtf = simulated seconds
// per wall-clock second (issue 5: at least 500). Second case: the single-robot return to start.
#include <benchmark/benchmark.h>

#include "runner/run.hpp"
#include "runner/scenario.hpp"

namespace swarmmap::bench {
namespace {

void run_mission(benchmark::State& state, const std::string& file) {
  const runner::Scenario s = runner::load_scenario(std::string(SWARMMAP_ROOT) + "/" + file);
  double sim_s = 0.0;
  int reached = 0, robots = 0;
  for (auto _ : state) {
    const runner::RunResult r = runner::run_scenario(s, {});
    sim_s += r.metrics.sim_time_s;
    for (const auto& m : r.metrics.robots) {
      ++robots;
      reached += m.navigation && m.navigation->goal_reached;
    }
  }
  state.counters["rtf"] = benchmark::Counter(sim_s, benchmark::Counter::kIsRate);
  state.counters["sim_s"] = benchmark::Counter(sim_s, benchmark::Counter::kAvgIterations);
  state.counters["reached_pct"] = robots ? 100.0 * reached / robots : 0.0;
}

void BM_TeamMissionMap1(benchmark::State& state) {
  run_mission(state, "scenarios/team-map1.yaml");
}
BENCHMARK(BM_TeamMissionMap1)->Unit(benchmark::kMillisecond)->MinTime(2.0);

void BM_ReturnToStartS1(benchmark::State& state) {
  run_mission(state, "scenarios/return-to-start-s1.yaml");
}
BENCHMARK(BM_ReturnToStartS1)->Unit(benchmark::kMillisecond)->MinTime(2.0);

}  // namespace
}  // namespace swarmmap::bench

BENCHMARK_MAIN();

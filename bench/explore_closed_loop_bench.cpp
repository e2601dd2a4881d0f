// The whole closed loop of one frontier-exploring robot on thesis map 1 (issue 10's speed
// target): the simulator with the profile's sensors, the agent's estimator, its occupancy grid fed
// every step, the frontier explorer, route planning and replanning, and the path follower, stepped
// through the run's own step loop (runner/step_loop.hpp). Nothing else: no recorder, no coverage
// scoring against the truth, no run directory (those are the run's outputs, not the robot).
// Each iteration is one whole run of the scenario
// (scenarios/explore-frontier-{tof,lidar}-map1.yaml: explore until the explorer ends or its time
// runs out, then plan and drive back to the start), ending when the mission is done or the
// scenario's duration is reached. Counters: rtf = simulated seconds per CPU second of this process
// (real-time factor on one core; pin it: taskset -c 0), sim_s = simulated seconds per run, steps
// per run. Run: taskset -c 0 build/bench/explore_closed_loop_bench
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <string>

#include "runner/run_assembly.hpp"
#include "runner/scenario.hpp"
#include "runner/step_loop.hpp"

namespace swarmmap::bench {
namespace {

// The brains only: each agent steps on its frame, its command goes to the simulator.
class BrainDriver final : public runner::StepDriver {
 public:
  explicit BrainDriver(runner::RunAssembly& run) : run_(run) {}
  bool drive(std::int64_t, double) override {
    bool all_done = true;
    for (int i = 0; i < run_.robots(); ++i) {
      agent::Agent& a = *run_.agents[i];
      all_done = all_done && a.phase() == agent::MissionPhase::Done;
      outbox_.clear();
      run_.sim.set_command(i, a.step(run_.sim.frame(i), inbox_, outbox_));
    }
    return !all_done;
  }
  void stepped(std::int64_t) override {}

 private:
  runner::RunAssembly& run_;
  agent::Inbox inbox_;
  agent::Outbox outbox_;
};

void BM_FrontierClosedLoopMap1(benchmark::State& state, const char* scenario) {
  const runner::Scenario s =
      runner::load_scenario(std::string(SWARMMAP_ROOT) + "/scenarios/" + scenario);
  const auto max_steps = static_cast<std::int64_t>(std::llround(s.duration_s / s.dt_s));
  double sim_s = 0.0;
  std::int64_t steps = 0;
  for (auto _ : state) {
    state.PauseTiming();
    auto run = runner::assemble_run(s, world::load_world(s.world));
    BrainDriver driver(*run);
    state.ResumeTiming();
    steps = runner::run_steps(run->sim, max_steps, driver);
    sim_s = run->sim.time_s();
    benchmark::DoNotOptimize(run->sim.state_hash());
    state.PauseTiming();
    run.reset();
    state.ResumeTiming();
  }
  state.counters["rtf"] = benchmark::Counter(sim_s, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["sim_s"] = sim_s;
  state.counters["steps"] = static_cast<double>(steps);
}
BENCHMARK_CAPTURE(BM_FrontierClosedLoopMap1, tof, "explore-frontier-tof-map1.yaml")
    ->Iterations(1)
    ->Unit(benchmark::kSecond);
BENCHMARK_CAPTURE(BM_FrontierClosedLoopMap1, lidar, "explore-frontier-lidar-map1.yaml")
    ->Iterations(1)
    ->Unit(benchmark::kSecond);

}  // namespace
}  // namespace swarmmap::bench

BENCHMARK_MAIN();

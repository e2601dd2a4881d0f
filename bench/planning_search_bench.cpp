// Grid search speed on the Moving AI benchmarks: for each scenario set and algorithm, every
// benchmark iteration solves the next problem of a fixed sample (arena: all 130, in 8 passes;
// random512-10-0: every 4th; maze512-1-0: every 20th; Dijkstra and Theta* on the 512 maps every
// 4th of that). Arena's 130 queries take about 40 us in all for JPS, shorter than a scheduler
// time slice, so one pass measures mostly whether another process evicted the map's data from
// the caches just before; over 8 passes the median is the steady per-query cost of a planner
// answering many queries on one map (the first pass's cold queries fall outside the median);
// counters report the median time per query (the planners' own wall-clock stats), the mean CPU
// time per query of this thread over the whole sample (robust when other processes share the
// cores), expansions per CPU second, and mismatches against the optimal lengths (must be 0).
// The thread CPU clock is read once before and once after the sample, never around each query:
// it is a system call, and on this machine (page-table isolation without PCID) every system call
// flushes the TLB, so a read before each query made that query start cold and added about
// 0.3 us (JPS) to 0.6 us (A*) to each arena median, more than JPS's whole warm query.
// NAME/jps_vs_astar runs A* and JPS in alternating blocks and reports both medians and their
// ratio from the same stretch of time (see run_paired).
// Run: build/bench/planning_search_bench [--benchmark_filter=arena]
#include <benchmark/benchmark.h>

#include <chrono>

#include <time.h>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "planning/planner.hpp"
#include "world/movingai_map.hpp"

namespace {

using namespace swarmmap;
using namespace swarmmap::planning;

double thread_cpu_us() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e6 + ts.tv_nsec * 1e-3;
}

struct Set {
  std::string name;
  int every;
  int passes;
  Grid<std::uint8_t> grid;
  std::vector<world::MovingAiProblem> problems;
};

PlanProblem problem(const world::MovingAiProblem& p, Algorithm algo, bool timed = true) {
  PlanProblem pr;
  pr.query.start = {p.start_x, p.start_y};
  pr.query.goal = {p.goal_x, p.goal_y};
  pr.query.timed = timed;
  pr.algorithm = algo;
  return pr;
}

void run(benchmark::State& state, const Set* set, Algorithm algo, std::size_t stride) {
  const GridMap map(set->grid);
  Planner planner(map);
  std::vector<double> times;
  times.reserve(static_cast<std::size_t>(state.max_iterations));
  std::uint64_t expansions = 0;
  int mismatches = 0;
  std::size_t i = 0;
  {
    // One untimed query first: JPS builds its JPS+ table once per map on its first query, a
    // one-off cost the per-query figures leave out (docs/planning.md gives it separately).
    const auto& p = set->problems.front();
    const PlanProblem pr = problem(p, algo);
    benchmark::DoNotOptimize(planner.solve(pr).path.data());
  }
  const double c0 = thread_cpu_us();
  for (auto _ : state) {
    const auto& p = set->problems[(i++ * stride) % set->problems.size()];
    const PlanProblem pr = problem(p, algo);
    const PlanResult r = planner.solve(pr);
    benchmark::DoNotOptimize(r.path.data());
    times.push_back(r.stats.time_us);
    expansions += r.stats.expansions;
    const double err = r.stats.length_cells - p.optimal_length;
    if (r.status != PlanStatus::Exact ||
        (algo == Algorithm::ThetaStar ? err > 1e-4 : std::abs(err) > 1e-4))
      ++mismatches;
  }
  // The sample's CPU time includes the bookkeeping above (a push and a comparison per query).
  const double total_cpu_us = thread_cpu_us() - c0;
  std::nth_element(times.begin(), times.begin() + times.size() / 2, times.end());
  state.counters["median_query_us"] = times[times.size() / 2];
  state.counters["mean_query_cpu_us"] = total_cpu_us / static_cast<double>(times.size());
  state.counters["expansions_per_cpu_s"] =
      total_cpu_us > 0 ? expansions / (total_cpu_us * 1e-6) : 0;
  state.counters["mismatches"] = mismatches;
}

double median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

// A* and JPS in alternating blocks, so both medians come from the same stretch of time: on a
// shared machine the load changes from one second to the next, and the ratio of two separate
// runs mixes moments. A block is one algorithm over the whole sample, once untimed (so its data
// are back in the caches after the other algorithm's block, as in a run of its own) and once
// recorded; arena has 8 blocks per algorithm (each ~40 to 200 us), the 512 maps one. Reports
// both medians and astar_over_jps = astar_median_us / jps_median_us.
void run_paired(benchmark::State& state, const Set* set) {
  const GridMap map(set->grid);
  Planner planner(map);
  std::vector<double> astar, jps, astar_batch, jps_batch;
  int mismatches = 0;
  auto pass = [&](Algorithm a, std::vector<double>* times) {
    for (const auto& p : set->problems) {
      const PlanProblem pr = problem(p, a);
      const PlanResult r = planner.solve(pr);
      benchmark::DoNotOptimize(r.path.data());
      if (r.status != PlanStatus::Exact || std::abs(r.stats.length_cells - p.optimal_length) > 1e-4)
        ++mismatches;
      if (times) times->push_back(r.stats.time_us);
    }
  };
  // Each problem solved `reps` times in a row untimed inside (PlanQuery::timed off: no clock
  // reads in the planner) between two clock reads of our own: its time per query without the
  // measuring in it. On arena a JPS query lasts ~0.25 us, and the planner's own two reads
  // (~28 ns each here) would be a tenth of it.
  const int reps = set->passes > 1 ? 8 : 1;
  auto repeated = [&](Algorithm a, std::vector<double>* times) {
    for (const auto& p : set->problems) {
      const PlanProblem pr = problem(p, a, false);
      const auto t0 = std::chrono::steady_clock::now();
      for (int k = 0; k < reps; ++k) benchmark::DoNotOptimize(planner.solve(pr).path.data());
      const double us =
          std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
      times->push_back(us / reps);
    }
  };
  for (auto _ : state)
    for (int b = 0; b < set->passes; ++b)
      for (Algorithm a : b % 2 == 0 ? std::array{Algorithm::AStar, Algorithm::Jps}
                                    : std::array{Algorithm::Jps, Algorithm::AStar}) {
        if (set->passes > 1) pass(a, nullptr);
        pass(a, a == Algorithm::AStar ? &astar : &jps);
        repeated(a, a == Algorithm::AStar ? &astar_batch : &jps_batch);
      }
  const double a = median(astar), j = median(jps);
  state.counters["astar_median_us"] = a;
  state.counters["jps_median_us"] = j;
  state.counters["astar_over_jps"] = j > 0 ? a / j : 0;
  const double ab = median(astar_batch), jb = median(jps_batch);
  state.counters["astar_median_rep_us"] = ab;
  state.counters["jps_median_rep_us"] = jb;
  state.counters["astar_over_jps_rep"] = jb > 0 ? ab / jb : 0;
  state.counters["mismatches"] = mismatches;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string dir = std::string(SWARMMAP_ROOT) + "/../shared/datasets/movingai/";
  static std::vector<std::unique_ptr<Set>> sets;
  struct Sample {
    const char* name;
    int every;   // every N-th problem of the .scen
    int passes;  // times over the sample
  };
  for (auto [name, every, passes] :
       {Sample{"arena", 1, 8}, Sample{"random512-10-0", 4, 1}, Sample{"maze512-1-0", 20, 1}}) {
    const std::string map = dir + name + ".map";
    if (!std::filesystem::exists(map)) {
      std::fprintf(stderr, "missing %s: skipping the %s set\n", map.c_str(), name);
      continue;
    }
    auto s = std::make_unique<Set>();
    s->name = name;
    s->every = every;
    s->passes = passes;
    s->grid = world::read_movingai_grid(map);
    const auto all = world::read_movingai_scen(map + ".scen");
    for (std::size_t i = 0; i < all.size(); i += every) s->problems.push_back(all[i]);
    sets.push_back(std::move(s));
  }
  for (const auto& s : sets)
    for (Algorithm a :
         {Algorithm::Dijkstra, Algorithm::AStar, Algorithm::Jps, Algorithm::ThetaStar}) {
      // Dijkstra and Theta* on the 512 maps: a smaller sample keeps the run short.
      std::size_t n = s->problems.size() * static_cast<std::size_t>(s->passes), stride = 1;
      if ((a == Algorithm::Dijkstra || a == Algorithm::ThetaStar) && s->name != "arena")
        n /= 4, stride = 4;
      benchmark::RegisterBenchmark((s->name + "/" + to_string(a)).c_str(), run, s.get(), a, stride)
          ->Iterations(static_cast<benchmark::IterationCount>(n))
          ->Unit(benchmark::kMicrosecond);
    }
  for (const auto& s : sets)
    benchmark::RegisterBenchmark((s->name + "/jps_vs_astar").c_str(), run_paired, s.get())
        ->Iterations(1)
        ->Unit(benchmark::kMillisecond);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

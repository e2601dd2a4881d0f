// Grid search speed on the Moving AI benchmarks: for each scenario set and algorithm, every
// benchmark iteration solves the next problem of a fixed sample (arena: all 130; random512-10-0:
// every 4th; maze512-1-0: every 20th); counters report the median time per query (from the
// planners' own stats), expansions per second, and mismatches against the optimal lengths (must
// be 0). Run: build/bench/planning_search_bench [--benchmark_filter=arena]
#include <benchmark/benchmark.h>

#include <algorithm>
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

struct Set {
  std::string name;
  int every;
  Grid<std::uint8_t> grid;
  std::vector<world::MovingAiProblem> problems;
};

void run(benchmark::State& state, const Set* set, Algorithm algo) {
  const GridMap map(set->grid);
  Planner planner(map);
  std::vector<double> times;
  std::uint64_t expansions = 0;
  double total_us = 0;
  int mismatches = 0;
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& p = set->problems[i++ % set->problems.size()];
    PlanProblem pr;
    pr.query.start = {p.start_x, p.start_y};
    pr.query.goal = {p.goal_x, p.goal_y};
    pr.algorithm = algo;
    const PlanResult r = planner.solve(pr);
    benchmark::DoNotOptimize(r.path.data());
    times.push_back(r.stats.time_us);
    total_us += r.stats.time_us;
    expansions += r.stats.expansions;
    const double err = r.stats.length_cells - p.optimal_length;
    if (r.status != PlanStatus::Exact ||
        (algo == Algorithm::ThetaStar ? err > 1e-4 : std::abs(err) > 1e-4))
      ++mismatches;
  }
  std::nth_element(times.begin(), times.begin() + times.size() / 2, times.end());
  state.counters["median_query_us"] = times[times.size() / 2];
  state.counters["mean_query_us"] = total_us / static_cast<double>(times.size());
  state.counters["expansions_per_s"] = total_us > 0 ? expansions / (total_us * 1e-6) : 0;
  state.counters["mismatches"] = mismatches;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string dir = std::string(SWARMMAP_ROOT) + "/../shared/datasets/movingai/";
  static std::vector<std::unique_ptr<Set>> sets;
  for (auto [name, every] : {std::pair{"arena", 1}, {"random512-10-0", 4}, {"maze512-1-0", 20}}) {
    const std::string map = dir + name + ".map";
    if (!std::filesystem::exists(map)) {
      std::fprintf(stderr, "missing %s: skipping the %s set\n", map.c_str(), name);
      continue;
    }
    auto s = std::make_unique<Set>();
    s->name = name;
    s->every = every;
    s->grid = world::read_movingai_grid(map);
    const auto all = world::read_movingai_scen(map + ".scen");
    for (std::size_t i = 0; i < all.size(); i += every) s->problems.push_back(all[i]);
    sets.push_back(std::move(s));
  }
  for (const auto& s : sets)
    for (Algorithm a :
         {Algorithm::Dijkstra, Algorithm::AStar, Algorithm::Jps, Algorithm::ThetaStar}) {
      // Dijkstra and Theta* on the 512 maps: a smaller sample keeps the run short.
      std::size_t n = s->problems.size();
      if ((a == Algorithm::Dijkstra || a == Algorithm::ThetaStar) && s->name != "arena") n = n / 4;
      benchmark::RegisterBenchmark((s->name + "/" + to_string(a)).c_str(), run, s.get(), a)
          ->Iterations(static_cast<benchmark::IterationCount>(n))
          ->Unit(benchmark::kMicrosecond);
    }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

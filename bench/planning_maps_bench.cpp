// Planner speed by map class: swarmmap's A* and JPS (through Planner, the API every version
// since the room and open generators has) on a fixed seeded query set per map. Map classes:
// generated room maps (8 x 8 rooms of 64 cells and 16 x 16 rooms of 32, 512 x 512, like Moving
// AI's 64room / 32room sets) and an open arena-style map (512 x 512, 6 % in blocks and pillars,
// like the larger Dragon Age arenas), each with 10 starts x 10 goals and optimal lengths from a
// cost field (planning/benchmark_maps.hpp), plus the Moving AI sets of ../shared/datasets (or
// $SWARMMAP_DATASETS/movingai): arena all 130 problems (each solved 8 times in a row inside the
// timing, with an untimed warm pass first: they last well under a microsecond), random512-10-0
// every 20th, maze512-1-0 every 200th. Counters per SET/ALGO: median_us and mean_us per query,
// expansions per query and mismatches (results not exact or off the optimum by more than 1e-4:
// must be 0). Each query is timed by the bench with PlanQuery::timed off.
//
// SET/jps_modes: the current JPS in its three jump modes (Online, DiagonalTable, Precomputed),
// in rotating blocks, median per query of each (left out with SWARMMAP_BENCH_NO_JUMP_MODES).
//
// Old against new: apart from jps_modes this file uses nothing newer than commit fb9895c, so
// scripts/bench_baseline.sh builds it against an earlier commit in a temporary worktree and runs
// both binaries in alternation, pinned to one core (the old code is built, not copied).
// Run: taskset -c 0 build/bench/planning_maps_bench [--benchmark_filter=rooms64]
#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>

#include "planning/benchmark_maps.hpp"
#include "planning/planner.hpp"
#include "world/movingai_map.hpp"

namespace {

using namespace swarmmap;
using namespace swarmmap::planning;

struct Set {
  std::string name;
  Grid<std::uint8_t> grid;
  std::vector<BenchQuery> queries;
  int blocks = 2;     // per implementation
  int reps = 1;       // solves per timed query
  bool warm = false;  // an untimed pass before each timed one
};

double median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

void run_set(benchmark::State& state, const Set* set, Algorithm algo) {
  const GridMap map(set->grid);
  Planner planner(map);
  planner.prepare(algo);
  std::vector<double> times;
  double expansions = 0;
  int mismatches = 0;
  for (auto _ : state)
    for (int b = 0; b < set->blocks; ++b)
      for (int timed = set->warm ? 0 : 1; timed < 2; ++timed)
        for (const BenchQuery& bq : set->queries) {
          PlanProblem pr;
          pr.query.start = bq.start, pr.query.goal = bq.goal, pr.query.timed = false;
          pr.algorithm = algo;
          const auto t0 = std::chrono::steady_clock::now();
          PlanResult r;
          for (int k = 0; k < set->reps; ++k) {
            r = planner.solve(pr);
            benchmark::DoNotOptimize(r.path.data());
          }
          const double us =
              std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0)
                  .count();
          if (!timed) continue;
          times.push_back(us / set->reps);
          expansions += static_cast<double>(r.stats.expansions);
          if (r.status != PlanStatus::Exact ||
              std::abs(r.stats.length_cells - bq.optimal_length) > 1e-4)
            ++mismatches;
        }
  double sum = 0;
  for (double t : times) sum += t;
  state.counters["median_us"] = median(times);
  state.counters["mean_us"] = sum / static_cast<double>(times.size());
  state.counters["expansions"] = expansions / static_cast<double>(times.size());
  state.counters["mismatches"] = mismatches;
}

#ifndef SWARMMAP_BENCH_NO_JUMP_MODES
// The three jump modes of the current JPS (tables built before timing) in rotating blocks:
// median per query of each, and mismatches over all of them.
void run_modes(benchmark::State& state, const Set* set) {
  const GridMap map(set->grid);
  const std::array modes{JumpMode::Online, JumpMode::DiagonalTable, JumpMode::Precomputed};
  std::vector<std::unique_ptr<JumpPointSearch>> jps;
  for (JumpMode m : modes) {
    jps.push_back(std::make_unique<JumpPointSearch>(map, m));
    jps.back()->prepare();
  }
  std::array<std::vector<double>, 3> times;
  int mismatches = 0;
  for (auto _ : state)
    for (int b = 0; b < 3 * set->blocks; ++b) {
      const std::size_t m = static_cast<std::size_t>(b % 3);
      for (int timed = set->warm ? 0 : 1; timed < 2; ++timed)
        for (const BenchQuery& bq : set->queries) {
          PlanQuery q;
          q.start = bq.start, q.goal = bq.goal, q.timed = false;
          const auto t0 = std::chrono::steady_clock::now();
          PlanResult r;
          for (int k = 0; k < set->reps; ++k) {
            r = jps[m]->solve(q);
            benchmark::DoNotOptimize(r.path.data());
          }
          const double us =
              std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0)
                  .count();
          if (!timed) continue;
          times[m].push_back(us / set->reps);
          if (r.status != PlanStatus::Exact ||
              std::abs(r.stats.length_cells - bq.optimal_length) > 1e-4)
            ++mismatches;
        }
    }
  state.counters["online_median_us"] = median(times[0]);
  state.counters["diagonal_table_median_us"] = median(times[1]);
  state.counters["table_median_us"] = median(times[2]);
  state.counters["mismatches"] = mismatches;
}

#endif

}  // namespace

int main(int argc, char** argv) {
  static std::vector<std::unique_ptr<Set>> sets;
  auto generated = [](std::string name, Grid<std::uint8_t> g) {
    auto s = std::make_unique<Set>();
    s->name = std::move(name);
    s->grid = std::move(g);
    s->queries = bench_queries(s->grid, 10, 10, 1);
    sets.push_back(std::move(s));
  };
  generated("rooms64", room_map({512, 512, 64, 8, 0.5}, 1));
  generated("rooms32", room_map({512, 512, 32, 6, 0.5}, 1));
  generated("open", open_map({512, 512, 0.06, 3, 24, 0.1}, 1));
  const char* datasets = std::getenv("SWARMMAP_DATASETS");
  const std::string dir =
      (datasets ? std::string(datasets) : std::string(SWARMMAP_ROOT) + "/../shared/datasets") +
      "/movingai/";
  for (auto [name, every, reps] : {std::tuple{"arena", 1, 8}, std::tuple{"random512-10-0", 20, 1},
                                   std::tuple{"maze512-1-0", 200, 1}}) {
    const std::string map = dir + name + ".map";
    if (!std::filesystem::exists(map)) {
      std::fprintf(stderr, "missing %s: skipping the %s set\n", map.c_str(), name);
      continue;
    }
    auto s = std::make_unique<Set>();
    s->name = name;
    s->reps = reps;
    s->blocks = reps > 1 ? 8 : 2;
    s->warm = reps > 1;
    s->grid = world::read_movingai_grid(map);
    const auto all = world::read_movingai_scen(map + ".scen");
    for (std::size_t i = 0; i < all.size(); i += static_cast<std::size_t>(every))
      s->queries.push_back({{all[i].start_x, all[i].start_y},
                            {all[i].goal_x, all[i].goal_y},
                            all[i].optimal_length});
    sets.push_back(std::move(s));
  }
  for (const auto& s : sets)
    for (Algorithm a : {Algorithm::AStar, Algorithm::Jps})
      benchmark::RegisterBenchmark((s->name + "/" + to_string(a)).c_str(), run_set, s.get(), a)
          ->Iterations(1)
          ->Unit(benchmark::kMillisecond);
#ifndef SWARMMAP_BENCH_NO_JUMP_MODES
  for (const auto& s : sets)
    benchmark::RegisterBenchmark((s->name + "/jps_modes").c_str(), run_modes, s.get())
        ->Iterations(1)
        ->Unit(benchmark::kMillisecond);
#endif
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

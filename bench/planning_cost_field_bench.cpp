// Cost to every reachable cell from one start on an 800 x 800 map (a 20 m x 20 m world at
// 0.025 m), before and after: the GraphSearch flood (Dijkstra, h = 0, towards a blocked cell so
// it exhausts the component; what the frontier explorer ran) against planning::CostField (the
// same costs, bit for bit: cost_field_test.cpp). Maps: "rooms", 2 m rooms with 0.5 m doors
// inflated as the frontier explorer does (0.0485 m robot, 0.15 m inflation, k = 10 /m, cost
// weight 1: a weighted map), and "random10", 10 % random obstacles without costs (octile
// move counts). Start at the centre. Counter ns_per_cell: this thread's CPU time per reached
// cell (robust when other processes share the core); cells: cells reached per flood.
// BM_CostFieldBounded stops at a 4 m bound (160 cells of cost), as the explorer's first window.
// Run: taskset -c 0 build/bench/planning_cost_field_bench
#include <benchmark/benchmark.h>

#include <time.h>

#include <cstdint>

#include "planning/cost_field.hpp"
#include "planning/costmap.hpp"
#include "planning/graph_search.hpp"
#include "planning/random_map.hpp"

namespace {

using namespace swarmmap;
using namespace swarmmap::planning;

double thread_cpu_us() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e6 + ts.tv_nsec * 1e-3;
}

constexpr int kN = 800;
constexpr double kCell = 0.025;

Grid<std::uint8_t> rooms() {
  Grid<std::uint8_t> g(kN, kN, 0);
  for (int y = 0; y < kN; ++y)
    for (int x = 0; x < kN; ++x) {
      const bool wx = x % 80 == 0, wy = y % 80 == 0;
      const bool door_y = y % 80 >= 30 && y % 80 < 50, door_x = x % 80 >= 30 && x % 80 < 50;
      if (x == 0 || y == 0 || x == kN - 1 || y == kN - 1 || (wx && !door_y) || (wy && !door_x))
        g(x, y) = 1;
    }
  return g;
}

const GridMap& map_for(int which) {
  static const GridMap rooms_map = [] {
    const Grid<std::uint8_t> occ = rooms();
    InflationParams p;
    p.cell_size_m = kCell;
    p.inscribed_radius_m = 0.0485;
    p.inflation_radius_m = 0.15;
    p.cost_scaling_factor = 10.0;
    return GridMap(occ, inflate(occ, p), 1.0, kCell);
  }();
  static const GridMap random_map10 = [] {
    Grid<std::uint8_t> occ = random_map(kN, kN, 0.10, 1);
    occ(0, 0) = 1;  // the flood's unreachable goal
    return GridMap(occ, kCell);
  }();
  return which == 0 ? rooms_map : random_map10;
}

Cell centre_start(const GridMap& m) {
  for (int d = 0;; ++d)
    if (m.passable({kN / 2 + d, kN / 2 + 5})) return {kN / 2 + d, kN / 2 + 5};
}

void report(benchmark::State& state, double cpu_us, std::uint64_t cells) {
  const double n = static_cast<double>(state.iterations());
  state.counters["ns_per_cell"] = cpu_us * 1e3 / (n * static_cast<double>(cells));
  state.counters["cells"] = static_cast<double>(cells);
  state.counters["cpu_ms"] = cpu_us * 1e-3 / n;
}

void BM_GraphSearchFlood(benchmark::State& state) {
  const GridMap& m = map_for(static_cast<int>(state.range(0)));
  GraphSearch gs(m);
  PlanQuery q;
  q.start = centre_start(m);
  q.goal = {0, 0};
  q.timed = false;
  std::uint64_t cells = gs.solve(q, Heuristic::Zero).stats.expansions;  // warm
  const double c0 = thread_cpu_us();
  for (auto _ : state) {
    const PlanResult r = gs.solve(q, Heuristic::Zero);
    cells = r.stats.expansions;
    benchmark::DoNotOptimize(r.path.data());
  }
  report(state, thread_cpu_us() - c0, cells);
}

void BM_CostField(benchmark::State& state) {
  const GridMap& m = map_for(static_cast<int>(state.range(0)));
  CostField f(m);
  const Cell s = centre_start(m);
  f.compute(s);  // warm
  const double c0 = thread_cpu_us();
  for (auto _ : state) {
    f.compute(s);
    benchmark::ClobberMemory();
  }
  report(state, thread_cpu_us() - c0, f.reached_count());
}

void BM_CostFieldBounded(benchmark::State& state) {
  const GridMap& m = map_for(static_cast<int>(state.range(0)));
  CostField f(m);
  const Cell s = centre_start(m);
  CostFieldOptions o;
  o.bound = 4.0 / kCell;
  f.compute(s, o);
  const double c0 = thread_cpu_us();
  for (auto _ : state) {
    f.compute(s, o);
    benchmark::ClobberMemory();
  }
  report(state, thread_cpu_us() - c0, f.reached_count());
}

// Arg 0: rooms (weighted), 1: random10 (unweighted).
BENCHMARK(BM_GraphSearchFlood)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(BM_CostField)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(BM_CostFieldBounded)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->MinTime(1.0);

}  // namespace

BENCHMARK_MAIN();

// Our Dijkstra against the textbook one that copies the partial path at every push (the
// thesis's way, textbook_dijkstra.hpp), both 4-connected, on one long query across
// random512-10-0 (the lower-left-most free cell to the upper-right-most one). The ratio of the two
// times is the figure the issue asks for (>= 50x). Both must return the same length.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <filesystem>

#include "planning/planner.hpp"
#include "textbook_dijkstra.hpp"
#include "world/movingai_map.hpp"

namespace {

using namespace swarmmap;

struct Query {
  Grid<std::uint8_t> grid;
  planning::Cell s, t;
  bool ok = false;
};

const Query& query() {
  static Query q = [] {
    Query r;
    const std::string map =
        std::string(SWARMMAP_ROOT) + "/../shared/datasets/movingai/random512-10-0.map";
    if (!std::filesystem::exists(map)) return r;
    r.grid = world::read_movingai_grid(map);
    r.s = {0, 0};
    r.t = {r.grid.width() - 1, r.grid.height() - 1};
    while (r.grid(r.s.x, r.s.y)) ++r.s.x;
    while (r.grid(r.t.x, r.t.y)) --r.t.x;
    r.ok = true;
    return r;
  }();
  return q;
}

void BM_TextbookDijkstra(benchmark::State& state) {
  const Query& q = query();
  if (!q.ok) return state.SkipWithError("random512-10-0.map missing");
  std::size_t len = 0;
  for (auto _ : state) {
    const auto p = bench::textbook_dijkstra(q.grid, {q.s.x, q.s.y}, {q.t.x, q.t.y});
    len = p.size();
    benchmark::DoNotOptimize(p.data());
  }
  state.counters["path_cells"] = static_cast<double>(len);
}

void BM_OurDijkstra(benchmark::State& state) {
  const Query& q = query();
  if (!q.ok) return state.SkipWithError("random512-10-0.map missing");
  const planning::GridMap map(q.grid);
  planning::Planner planner(map);
  planning::PlanProblem pr;
  pr.query.start = q.s;
  pr.query.goal = q.t;
  pr.query.connectivity = planning::Connectivity::Four;
  pr.algorithm = planning::Algorithm::Dijkstra;
  std::size_t len = 0;
  double exp = 0;
  for (auto _ : state) {
    const auto r = planner.solve(pr);
    len = r.path.size();
    exp = static_cast<double>(r.stats.expansions);
    benchmark::DoNotOptimize(r.path.data());
  }
  state.counters["path_cells"] = static_cast<double>(len);
  state.counters["expansions"] = exp;
}

BENCHMARK(BM_TextbookDijkstra)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_OurDijkstra)->Unit(benchmark::kMillisecond)->Iterations(20);

}  // namespace

BENCHMARK_MAIN();

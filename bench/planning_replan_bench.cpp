// Replanning on a growing map, before and after warm replanning (agent::RoutePlanner): a 10 m x
// 10 m world of 2 m rooms with 0.5 m doors at 0.025 m cells, revealed as a robot with a 1.2 m
// sensor reach (a ToF ring's) drives a serpentine through every room, 0.25 m between replans.
// Each iteration reveals the disc around the next robot position (outside the timing), then
// plans from the robot back to the first room with the navigator's default settings (0.078 m
// radius, 0.25 m inflation, A*, 8-connected, shortcutting):
//   BM_ReplanFresh  plan_route: window, full inflation, grid and planner built afresh (before);
//   BM_ReplanWarm   one RoutePlanner: costmap re-inflated around changed cells, grid and planner
//                   rebuilt in place (after). Its routes are checked equal to the fresh ones.
//   BM_CostmapFull / BM_CostmapIncremental: the costmap step alone over the same windows.
// Counter us_per_replan: this thread's CPU time per iteration (robust when other processes share
// the core). One pass is 400 replans (the serpentine); iterations are fixed at one pass.
// Run: taskset -c 0 build/bench/planning_replan_bench
#include <benchmark/benchmark.h>

#include <time.h>

#include <cmath>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <vector>

#include "agent/route_planning.hpp"
#include "planning/costmap.hpp"
#include "planning/incremental_costmap.hpp"

namespace {

using namespace swarmmap;

double thread_cpu_us() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e6 + ts.tv_nsec * 1e-3;
}

constexpr double kCell = 0.025;
constexpr int kN = 400;  // 10 m
constexpr int kPass = 400;

bool truth_wall(int x, int y) {
  if (x == 0 || y == 0 || x == kN - 1 || y == kN - 1) return true;
  const int room = 80, door_lo = 30, door_hi = 50;
  if (x % room == 0 && !(y % room >= door_lo && y % room < door_hi)) return true;
  if (y % room == 0 && !(x % room >= door_lo && x % room < door_hi)) return true;
  return false;
}

// The robot's map: truth cells revealed in discs; obstacles only (as route planning reads it).
class RevealMap final : public mapping::Map {
 public:
  void reveal(Vec2 p, double r) {
    const int cx = static_cast<int>(std::floor(p.x / kCell)),
              cy = static_cast<int>(std::floor(p.y / kCell)), rc = static_cast<int>(r / kCell);
    for (int y = std::max(0, cy - rc); y <= std::min(kN - 1, cy + rc); ++y)
      for (int x = std::max(0, cx - rc); x <= std::min(kN - 1, cx + rc); ++x)
        if ((x - cx) * (x - cx) + (y - cy) * (y - cy) <= rc * rc && truth_wall(x, y) &&
            !known_(x, y)) {
          known_(x, y) = 1;
          extent_.add(Vec2{x * kCell, y * kCell});
          extent_.add(Vec2{(x + 1) * kCell, (y + 1) * kCell});
        }
    ++version_;
  }
  void insert(const Pose2&, const SensorFrame&) override {}
  mapping::CellState state_at(Vec2 p) const override {
    const int x = static_cast<int>(std::floor(p.x / kCell)),
              y = static_cast<int>(std::floor(p.y / kCell));
    return known_.in_bounds(x, y) && known_(x, y) ? mapping::CellState::Occupied
                                                  : mapping::CellState::Unknown;
  }
  double occupied_probability(Vec2 p) const override {
    return state_at(p) == mapping::CellState::Occupied ? 1.0 : 0.5;
  }
  mapping::CellStateGrid snapshot(const mapping::MapGeometry& w) const override {
    mapping::CellStateGrid g{w, Grid<mapping::CellState>(w.width, w.height)};
    for (int y = 0; y < w.height; ++y)
      for (int x = 0; x < w.width; ++x) g.cells(x, y) = state_at(w.center(x, y));
    return g;
  }
  std::uint64_t version() const override { return version_; }
  mapping::MapBox changed_since(std::uint64_t) const override { return extent_; }
  mapping::MapBox extent() const override { return extent_; }
  void occupancy(const mapping::MapGeometry& w, Grid<std::uint8_t>& out) const override {
    if (out.width() != w.width || out.height() != w.height) out.assign(w.width, w.height, 0);
    for (int y = 0; y < w.height; ++y)
      for (int x = 0; x < w.width; ++x)
        out(x, y) = state_at(w.center(x, y)) == mapping::CellState::Occupied;
  }
  void assign_obstacle_points(const std::vector<Vec2>&) override {}
  std::unique_ptr<mapping::Map> clone() const override {
    return std::make_unique<RevealMap>(*this);
  }
  std::vector<Vec2> obstacle_points() const override { return {}; }
  const char* kind() const override { return "bench"; }

 private:
  Grid<std::uint8_t> known_{kN, kN, 0};
  mapping::MapBox extent_;
  std::uint64_t version_ = 0;
};

// The serpentine through the room centres (y = 1, 3, ..., 9 m), 0.25 m steps.
std::vector<Vec2> serpentine() {
  std::vector<Vec2> pts;
  for (int row = 0; row < 5; ++row) {
    const double y = 1.0 + 2.0 * row;
    for (int k = 0; k <= 32; ++k) {
      const double x = row % 2 == 0 ? 1.0 + 0.25 * k : 9.0 - 0.25 * k;
      pts.push_back({x, y});
    }
    if (row < 4)
      for (int k = 1; k < 8; ++k) pts.push_back({row % 2 == 0 ? 9.0 : 1.0, y + 0.25 * k});
  }
  while (static_cast<int>(pts.size()) < kPass) pts.push_back(pts.back());
  pts.resize(kPass);
  return pts;
}

constexpr Vec2 kHome{1.0, 1.0};

void BM_ReplanFresh(benchmark::State& state) {
  const std::vector<Vec2> path = serpentine();
  RevealMap map;
  const agent::RoutePlanningConfig cfg;
  double cpu = 0.0;
  std::size_t k = 0;
  for (auto _ : state) {
    map.reveal(path[k], 1.2);
    const double c0 = thread_cpu_us();
    const agent::PlannedRoute r = agent::plan_route(map, path[k], kHome, cfg);
    cpu += thread_cpu_us() - c0;
    benchmark::DoNotOptimize(r.length_m);
    ++k;
  }
  state.counters["us_per_replan"] = cpu / static_cast<double>(state.iterations());
}
BENCHMARK(BM_ReplanFresh)->Iterations(kPass)->Unit(benchmark::kMicrosecond);

void BM_ReplanWarm(benchmark::State& state) {
  const std::vector<Vec2> path = serpentine();
  RevealMap map;
  const agent::RoutePlanningConfig cfg;
  agent::RoutePlanner planner(cfg);
  agent::PlannedRoute r;
  double cpu = 0.0;
  std::size_t k = 0;
  int differing = 0;
  for (auto _ : state) {
    map.reveal(path[k], 1.2);
    const double c0 = thread_cpu_us();
    planner.plan(map, path[k], kHome, r);
    cpu += thread_cpu_us() - c0;
    if (k % 20 == 0) {  // the same route as a fresh plan (outside the timing)
      state.PauseTiming();
      const agent::PlannedRoute fresh = agent::plan_route(map, path[k], kHome, cfg);
      differing += !(fresh.waypoints == r.waypoints && fresh.costmap == r.costmap);
      state.ResumeTiming();
    }
    ++k;
  }
  if (differing) state.SkipWithError("warm routes differ from fresh ones");
  const planning::IncrementalCostmap& c = *planner.costmap();
  state.counters["us_per_replan"] = cpu / static_cast<double>(state.iterations());
  state.counters["changed_cells_per_replan"] =
      static_cast<double>(c.stats().changed_cells) / static_cast<double>(state.iterations());
  state.counters["recomputed_cells_per_replan"] =
      static_cast<double>(c.stats().recomputed_cells) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_ReplanWarm)->Iterations(kPass)->Unit(benchmark::kMicrosecond);

// The costmap step alone: the windows route planning reads (as plan_route computes them).
struct WindowSeq {
  std::vector<int> x0, y0;
  std::vector<Grid<std::uint8_t>> occupancy;
};
const WindowSeq& windows() {
  static const WindowSeq seq = [] {
    WindowSeq s;
    const std::vector<Vec2> path = serpentine();
    RevealMap map;
    const agent::RoutePlanningConfig cfg;
    for (const Vec2& p : path) {
      map.reveal(p, 1.2);
      const agent::PlannedRoute r = agent::plan_route(map, p, kHome, cfg);
      s.x0.push_back(static_cast<int>(std::lround(r.workspace.origin.x / kCell)));
      s.y0.push_back(static_cast<int>(std::lround(r.workspace.origin.y / kCell)));
      s.occupancy.push_back(r.workspace.cells);
    }
    return s;
  }();
  return seq;
}

void BM_CostmapFull(benchmark::State& state) {
  const WindowSeq& s = windows();
  const planning::InflationParams ip = agent::route_inflation(agent::RoutePlanningConfig{});
  double cpu = 0.0;
  std::size_t k = 0;
  for (auto _ : state) {
    const double c0 = thread_cpu_us();
    benchmark::DoNotOptimize(planning::inflate(s.occupancy[k], ip).data());
    cpu += thread_cpu_us() - c0;
    ++k;
  }
  state.counters["us_per_replan"] = cpu / static_cast<double>(state.iterations());
}
BENCHMARK(BM_CostmapFull)->Iterations(kPass)->Unit(benchmark::kMicrosecond);

void BM_CostmapIncremental(benchmark::State& state) {
  const WindowSeq& s = windows();
  planning::IncrementalCostmap inc(agent::route_inflation(agent::RoutePlanningConfig{}));
  Grid<std::uint8_t> out;
  double cpu = 0.0;
  std::size_t k = 0;
  for (auto _ : state) {
    const double c0 = thread_cpu_us();
    inc.update(s.x0[k], s.y0[k], s.occupancy[k]);
    inc.window_costs(out);
    benchmark::DoNotOptimize(out.data());
    cpu += thread_cpu_us() - c0;
    ++k;
  }
  state.counters["us_per_replan"] = cpu / static_cast<double>(state.iterations());
}
BENCHMARK(BM_CostmapIncremental)->Iterations(kPass)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();

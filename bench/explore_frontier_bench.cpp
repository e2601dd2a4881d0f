// Frontier detection and choice (explore/frontier_explorer.hpp) on a 20 m x 20 m map of
// 0.025 m cells (800 x 800): 2 m rooms with 0.5 m doors, known within `known_m` of the centre
// (the rest unknown), the robot at the centre. Each iteration of BM_FrontierChoice first
// reveals a 1.2 m disc (a ToF ring's reach) at the next point of a circle on the known edge, so
// the map changed, then runs one update at a time when a choice is due: the map compared with
// the last one, the changed window's costmap re-inflated, frontiers detected, the Dijkstra from
// the robot, goals, gains and the choice. BM_FrontierDetect is the detection alone on the same
// map. Counter us_per_choice is this thread's CPU time per iteration (robust when other
// processes share the core).
// Run: taskset -c 0 build/bench/explore_frontier_bench
#include <benchmark/benchmark.h>

#include <time.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <vector>

#include "explore/frontier_explorer.hpp"

namespace {

using namespace swarmmap;
using mapping::CellState;

double thread_cpu_us() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e6 + ts.tv_nsec * 1e-3;
}

constexpr double kCell = 0.025;
int kN = 800;  // cells per side; BM_FrontierExploreLoop sets it per run

bool truth_wall(int x, int y) {
  if (x == 0 || y == 0 || x == kN - 1 || y == kN - 1) return true;
  const int room = 80;  // 2 m
  const int door_lo = 30, door_hi = 50;
  const bool wall_x = x % room == 0, wall_y = y % room == 0;
  if (wall_x && !(y % room >= door_lo && y % room < door_hi)) return true;
  if (wall_y && !(x % room >= door_lo && x % room < door_hi)) return true;
  return false;
}

mapping::CellStateGrid make_map(double known_m) {
  mapping::CellStateGrid g;
  g.geometry = {{-kN * kCell / 2, -kN * kCell / 2}, kCell, kN, kN};
  g.cells = Grid<CellState>(kN, kN, CellState::Unknown);
  for (int y = 0; y < kN; ++y)
    for (int x = 0; x < kN; ++x) {
      const Vec2 c = g.geometry.center(x, y);
      if (c.norm() <= known_m)
        g.cells(x, y) = truth_wall(x, y) ? CellState::Occupied : CellState::Free;
    }
  return g;
}

void reveal(mapping::CellStateGrid& g, Vec2 p, double r) {
  const int cx = g.geometry.cell_x(p.x), cy = g.geometry.cell_y(p.y);
  const int rc = static_cast<int>(r / kCell);
  for (int y = cy - rc; y <= cy + rc; ++y)
    for (int x = cx - rc; x <= cx + rc; ++x)
      if (g.geometry.in_bounds(x, y) && (x - cx) * (x - cx) + (y - cy) * (y - cy) <= rc * rc)
        g.cells(x, y) = truth_wall(x, y) ? CellState::Occupied : CellState::Free;
}

// range(0): known radius (m); range(1): 1 = the robot sits 0.6 m inside the known edge where it
// has just revealed (it explores there: the typical case), 0 = at the centre, every frontier
// metres away (after a dead end: the worst case).
// range(2): 1 = every iteration is a full choice (the event path: the goal failed, was reached or
// its frontier vanished; made here by reporting a failure with entries that expire at once),
// 0 = the periodic update that keeps a goal (frontier still there: detection + an A* route).
void BM_FrontierChoice(benchmark::State& state) {
  const double known_m = static_cast<double>(state.range(0));
  const bool near = state.range(1) != 0;
  const bool full = state.range(2) != 0;
  mapping::CellStateGrid map = make_map(known_m);
  explore::FrontierExplorerConfig c;
  c.sensor_range_m = 1.2;
  c.replan_period_s = 1.0;
  c.stall_timeout_s = 1e6;
  c.blacklist_time_s = 1e-6;
  c.max_consecutive_failures = 100000;
  c.max_goal_attempts = 1000;
  explore::FrontierExplorer ex(c);
  Pose2 robot({0.05, 0.05}, 0.0);
  double t = 0.0;
  ex.update(map, robot, t);  // warm: first read, full inflation
  int k = 0;
  double cpu = 0.0;
  std::size_t frontiers = 0;
  for (auto _ : state) {
    state.PauseTiming();
    const double a = 2 * std::numbers::pi * (k++ % 97) / 97.0;
    reveal(map, {known_m * std::cos(a), known_m * std::sin(a)}, 1.2);
    if (near) robot.position = {(known_m - 0.6) * std::cos(a), (known_m - 0.6) * std::sin(a)};
    t += 1.0;
    if (full) ex.report_goal_failed(t - 0.5, "bench");
    state.ResumeTiming();
    const double c0 = thread_cpu_us();
    benchmark::DoNotOptimize(ex.update(map, robot, t));
    cpu += thread_cpu_us() - c0;
    frontiers = ex.frontiers().size();
  }
  state.counters["us_per_choice"] = cpu / static_cast<double>(state.iterations());
  state.counters["frontiers"] = static_cast<double>(frontiers);
  state.counters["searches_per_choice"] =
      static_cast<double>(ex.stats().searches) / std::max(1, ex.stats().choices);
}
BENCHMARK(BM_FrontierChoice)
    ->ArgsProduct({{2, 6, 9}, {1, 0}, {1, 0}})
    ->ArgNames({"known_m", "near", "full"})
    ->Unit(benchmark::kMillisecond);

// A small closed loop on the same kind of world (range(0) cells a side): the robot reveals a 1.2 m
// disc around itself (no line of sight: a bench, not a sensor), the explorer updates once per
// simulated second, and the robot moves 0.25 m (one second at 0.25 m/s) along the route it was
// given. Each iteration is one such second; the explorer starts afresh when it ends. Counters: CPU
// us per update and the share of updates that ran a full choice (the rest kept their goal:
// detection + an A* route).
void BM_FrontierExploreLoop(benchmark::State& state) {
  kN = static_cast<int>(state.range(0));
  explore::FrontierExplorerConfig c;
  c.sensor_range_m = 1.2;
  auto ex = std::make_unique<explore::FrontierExplorer>(c);
  mapping::CellStateGrid map = make_map(0.0);
  Pose2 robot({1.05, 1.05}, 0.0);
  reveal(map, robot.position, 1.2);
  std::vector<Vec2> route;
  std::size_t next = 0;
  double t = 0.0, cpu = 0.0;
  long long updates = 0, full = 0, ends = 0;
  for (auto _ : state) {
    state.PauseTiming();
    if (ex->done()) {
      ++ends;
      ex = std::make_unique<explore::FrontierExplorer>(c);
      map = make_map(0.0);
      robot.position = {1.05, 1.05};
      t = 0.0;
    }
    reveal(map, robot.position, 1.2);
    const int searches = ex->stats().searches;
    state.ResumeTiming();
    const double c0 = thread_cpu_us();
    const explore::FrontierDecision& d = ex->update(map, robot, t);
    cpu += thread_cpu_us() - c0;
    state.PauseTiming();
    ++updates;
    full += ex->stats().searches != searches;
    if (d.action == explore::FrontierDecision::Action::Goal) {
      if (!d.path_m.empty()) route = d.path_m, next = 0;
      for (int k = 0; k < 10 && next < route.size(); ++k) robot.position = route[next++];
    }
    t += 1.0;
    state.ResumeTiming();
  }
  state.counters["us_per_update"] = cpu / static_cast<double>(updates);
  state.counters["full_choice_share"] = static_cast<double>(full) / static_cast<double>(updates);
  state.counters["runs_ended"] = static_cast<double>(ends);
  kN = 800;
}
// 208 cells: a 5.2 m world (thesis map 1's size); 800: 20 m.
BENCHMARK(BM_FrontierExploreLoop)
    ->Arg(208)
    ->Arg(800)
    ->Iterations(600)
    ->Unit(benchmark::kMillisecond);

void BM_FrontierDetect(benchmark::State& state) {
  const mapping::CellStateGrid map = make_map(static_cast<double>(state.range(0)));
  explore::FrontierExplorer ex(explore::FrontierExplorerConfig{});
  for (auto _ : state) benchmark::DoNotOptimize(ex.detect(map));
}
BENCHMARK(BM_FrontierDetect)->Arg(6)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();

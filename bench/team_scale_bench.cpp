// Issue 12's scale target: 20 robots with brains (each its own EKF, log-odds grid, frontier
// explorer, navigator and the DSCT protocol sharing grids with the elected master over the
// radio) on thesis map 1 at >= 50x real time on one core. The 20 starts are the free points of
// a 0.45 m lattice over the arena with 0.2 m of clearance, taken evenly; the run writes nothing
// (no run directory), so this is the simulation, the brains and the team layer. Counter rtf =
// simulated seconds per wall-clock second. Run pinned: taskset -c 0 build/bench/team_scale_bench.
// The same scenario through the CLI (metrics.json real_time_factor): scripts/bench_team_scale.sh.
#include <benchmark/benchmark.h>

#include <fmt/format.h>

#include "runner/run.hpp"
#include "runner/scenario.hpp"
#include "sim/static_geometry.hpp"
#include "world/load_world.hpp"

namespace swarmmap::bench {
namespace {

std::string twenty_robot_scenario(int robots, double duration_s, bool mlif, double share_period_s) {
  const std::string world = std::string(SWARMMAP_ROOT) + "/worlds/thesis-map1.yaml";
  const world::World w = world::load_world(world).world;
  const sim::StaticGeometry geo(w);
  const world::Bounds b = w.arena ? w.bounds() : geo.bounds();
  std::vector<Vec2> free;
  for (double y = b.min.y + 0.3; y < b.max.y - 0.3; y += 0.45)
    for (double x = b.min.x + 0.3; x < b.max.x - 0.3; x += 0.45)
      if (!geo.overlapping_obstacle({x, y}, 0.2)) free.push_back({x, y});
  if (static_cast<int>(free.size()) < robots) throw Error("team bench: too few free starts");
  std::string yaml =
      fmt::format("name: team-scale-{}\nworld: {}\nseed: 1\nduration_s: {}\nrobots:\n", robots,
                  world, duration_s);
  for (int i = 0; i < robots; ++i) {
    const Vec2 p = free[static_cast<std::size_t>(i) * free.size() / robots];
    yaml += fmt::format("  - {{name: r{}, profile: pololu-3pi-plus, start: [{}, {}, 1.5708]}}\n", i,
                        p.x, p.y);
  }
  yaml += fmt::format(
      "behaviour:\n"
      "  mission:\n"
      "    - {{phase: explore, duration_s: {}}}\n"
      "  explorer: {{kind: frontier, robot_radius_m: 0.085, sensor_range_m: 1.2, follow_route: 1, "
      "retire_radius_m: 0.3}}\n"
      "  estimation: {{kind: ekf}}\n"
      "  mapping: {{kind: occupancy_grid, grid_cell_m: 0.025}}\n"
      "  navigation: {{controller: lqr, robot_radius_m: 0.07, cruise_wheel_speed_rad_s: 20}}\n"
      "team:\n"
      "  protocol: dsct\n"
      "  dsct: {{heartbeat_period_s: 0.5, missed_heartbeats: 3, join_retry_s: 1}}\n"
      "  mlif: {{enabled: {}}}\n"
      "  map_share_period_s: {}\n",
      duration_s, mlif ? "true" : "false", share_period_s);
  return yaml;
}

void team_scale(benchmark::State& state) {
  const int robots = static_cast<int>(state.range(0));
  const double duration_s = static_cast<double>(state.range(1));
  const bool mlif = state.range(2) != 0;
  const double share_period_s = static_cast<double>(state.range(3)) * 1e-3;
  const runner::Scenario s =
      runner::parse_scenario(twenty_robot_scenario(robots, duration_s, mlif, share_period_s),
                             "team-scale.yaml", SWARMMAP_ROOT);
  double sim_s = 0.0;
  for (auto _ : state) {
    const runner::RunResult r = runner::run_scenario(s, {});
    sim_s += r.metrics.sim_time_s;
  }
  state.counters["rtf"] = benchmark::Counter(sim_s, benchmark::Counter::kIsRate);
  state.counters["robots"] = robots;
}

// 20 robots, 30 s simulated (the star forms at 1.5 s; every robot is exploring and sharing).
// Args: robots, simulated s, MLIF on, team.map_share_period_s in ms (0: the default, a member
// sends whenever its last delta was acknowledged; 500: at most every 0.5 s, docs/team.md
// "Scale, third pass").
BENCHMARK(team_scale)
    ->Args({20, 30, 0, 0})
    ->Args({20, 30, 1, 0})
    ->Args({20, 30, 0, 500})
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->UseRealTime();

}  // namespace
}  // namespace swarmmap::bench
BENCHMARK_MAIN();

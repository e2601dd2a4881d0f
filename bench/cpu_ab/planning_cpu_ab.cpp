// A/B driver for issue 14 item 34 (not built by CMake; see docs/planning.md "Second round"): one
// set and algorithm, this thread's CPU time per query over REPS passes (one clock pair per pass),
// so preemption on the loaded machine does not enter. Usage: planning_cpu_ab SET astar|jps REPS
// (Moving AI sets from $SWARMMAP_DATASETS, default ../shared/datasets)
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <string>
#include <vector>
#include "planning/benchmark_maps.hpp"
#include "planning/planner.hpp"
#include "world/movingai_map.hpp"
using namespace swarmmap;
using namespace swarmmap::planning;
static double cpu() {
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}
int main(int argc, char** argv) {
  std::string set = argv[1];
  Algorithm a = std::strcmp(argv[2], "jps") == 0 ? Algorithm::Jps : Algorithm::AStar;
  int reps = std::atoi(argv[3]);
  Grid<std::uint8_t> g;
  std::vector<BenchQuery> qs;
  if (set == "open")
    g = open_map({512, 512, 0.06, 3, 24, 0.1}, 1);
  else if (set == "rooms32")
    g = room_map({512, 512, 32, 6, 0.5}, 1);
  else if (set == "rooms64")
    g = room_map({512, 512, 64, 8, 0.5}, 1);
  if (!g.width()) {
    const char* d = std::getenv("SWARMMAP_DATASETS");
    std::string m = std::string(d ? d : "../shared/datasets") + "/movingai/" + set + ".map";
    g = world::read_movingai_grid(m);
    auto all = world::read_movingai_scen(m + ".scen");
    int every = set == "arena" ? 1 : set == "maze512-1-0" ? 200 : 20;
    for (std::size_t i = 0; i < all.size(); i += every)
      qs.push_back({{all[i].start_x, all[i].start_y},
                    {all[i].goal_x, all[i].goal_y},
                    all[i].optimal_length});
  } else
    qs = bench_queries(g, 10, 10, 1);
  GridMap map(g);
  Planner p(map);
  p.prepare(a);
  double exp = 0;
  int mm = 0;
  std::vector<double> per(qs.size(), 1e30);
  for (auto& q : qs) {
    PlanProblem pr;
    pr.query.start = q.start;
    pr.query.goal = q.goal;
    pr.query.timed = false;
    pr.algorithm = a;
    p.solve(pr);
  }
  double tot = 0;
  for (int r = 0; r < reps; ++r) {
    double tp = cpu();
    for (std::size_t i = 0; i < qs.size(); ++i) {
      auto& q = qs[i];
      PlanProblem pr;
      pr.query.start = q.start;
      pr.query.goal = q.goal;
      pr.query.timed = false;
      pr.algorithm = a;
      auto res = p.solve(pr);
      exp += res.stats.expansions;
      if (res.status != PlanStatus::Exact ||
          std::abs(res.stats.length_cells - q.optimal_length) > 1e-4)
        ++mm;
    }
    tot += cpu() - tp;
  }
  double n = reps * qs.size();
  std::printf("%s %s mean_us %.3f exp %.1f mism %d\n", set.c_str(), argv[2], tot / n * 1e6, exp / n,
              mm);
}

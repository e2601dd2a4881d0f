#include "planning/particle_swarm_path.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/rng.hpp"
#include "planning/line_of_sight.hpp"
#include "planning/search_common.hpp"

namespace swarmmap::planning {
namespace {

struct Evaluation {
  double fitness;
  int collisions;
};

}  // namespace

PlanResult particle_swarm_path(const GridMap& m, const PlanQuery& q, const ParticleSwarmParams& p,
                               Termination term) {
  if (p.particles < 1 || p.iterations < 1 || p.waypoints < 1 || p.restarts < 1)
    throw Error("pso: particles, iterations, waypoints and restarts must be >= 1");
  if (!(p.inertia >= 0) || !(p.c1 >= 0) || !(p.c2 >= 0) || !(p.v_max_fraction > 0))
    throw Error("pso: need w, c1, c2 >= 0 and v_max_fraction > 0");
  const auto t0 = std::chrono::steady_clock::now();
  term.start();
  PlanResult r;
  Cell start;
  auto finish = [&]() {
    set_lengths(m, &r);
    r.stats.time_us =
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
  };
  if (auto early = check_query(m, q, &start)) {
    r = *early;
    finish();
    return r;
  }
  r.start_used = start;
  const int K = p.waypoints, D = 2 * K, N = p.particles;
  const double hi[2] = {double(m.width() - 1), double(m.height() - 1)};
  const double v_max = p.v_max_fraction * std::max(m.width(), m.height());
  const double penalty =
      p.collision_penalty < 0 ? double(m.width() + m.height()) : p.collision_penalty;
  std::uint64_t evaluations = 0;

  auto polyline = [&](const double* x) {
    std::vector<Cell> pts{start};
    for (int k = 0; k < K; ++k) {
      const Cell c{int(std::lround(x[2 * k])), int(std::lround(x[2 * k + 1]))};
      if (!(c == pts.back())) pts.push_back(c);
    }
    if (!(q.goal == pts.back())) pts.push_back(q.goal);
    return pts;
  };
  auto evaluate = [&](const double* x) {
    ++evaluations;
    const auto pts = polyline(x);
    int hits = 0;
    for (std::size_t i = 1; i < pts.size(); ++i)
      hits += blocked_cells_on_segment(m, pts[i - 1], pts[i]);
    return Evaluation{polyline_length(pts) + penalty * hits, hits};
  };

  std::vector<double> best_overall;
  Evaluation best_overall_eval{std::numeric_limits<double>::infinity(), 1};
  bool stopped = false;
  for (int restart = 0; restart < p.restarts && !stopped; ++restart) {
    Rng rng = Rng::stream(p.seed, "planning/pso/" + std::to_string(restart));
    std::vector<double> X(std::size_t(N) * D), V(std::size_t(N) * D), pbest(std::size_t(N) * D);
    std::vector<Evaluation> pbest_eval(N);
    for (int i = 0; i < N; ++i)
      for (int d = 0; d < D; ++d) {
        X[i * D + d] = rng.uniform(0, hi[d % 2]);
        V[i * D + d] = rng.uniform(-v_max, v_max) * 0.1;
      }
    int g = 0;
    for (int i = 0; i < N; ++i) {
      pbest_eval[i] = evaluate(&X[i * D]);
      std::copy_n(&X[i * D], D, &pbest[i * D]);
      if (pbest_eval[i].fitness < pbest_eval[g].fitness) g = i;
    }
    for (int it = 0; it < p.iterations; ++it) {
      if (term.should_stop_now(static_cast<std::uint64_t>(restart) * p.iterations + it)) {
        stopped = true;
        break;
      }
      for (int i = 0; i < N; ++i) {
        for (int d = 0; d < D; ++d) {
          const std::size_t j = std::size_t(i) * D + d;
          const double r1 = rng.uniform(), r2 = rng.uniform();
          double v = p.inertia * V[j] + p.c1 * r1 * (pbest[j] - X[j]) +
                     p.c2 * r2 * (pbest[std::size_t(g) * D + d] - X[j]);  // (1)
          v = std::clamp(v, -v_max, v_max);
          V[j] = v;
          X[j] = std::clamp(X[j] + v, 0.0, hi[d % 2]);  // (2)
        }
        const Evaluation e = evaluate(&X[i * D]);
        if (e.fitness < pbest_eval[i].fitness) {
          pbest_eval[i] = e;
          std::copy_n(&X[i * D], D, &pbest[i * D]);
        }
      }
      for (int i = 0; i < N; ++i)
        if (pbest_eval[i].fitness < pbest_eval[g].fitness) g = i;
    }
    if (pbest_eval[g].fitness < best_overall_eval.fitness) {
      best_overall_eval = pbest_eval[g];
      best_overall.assign(&pbest[std::size_t(g) * D], &pbest[std::size_t(g) * D] + D);
    }
  }
  r.stats.expansions = evaluations;
  if (best_overall.empty() || best_overall_eval.collisions > 0) {
    r.status = stopped && best_overall.empty() ? PlanStatus::Timeout : PlanStatus::NoPath;
    finish();
    return r;
  }
  // Drop waypoints that the previous kept point sees past (shortcutting never lengthens).
  const auto pts = polyline(best_overall.data());
  r.path.push_back(pts.front());
  for (std::size_t i = 1; i < pts.size(); ++i) {
    if (i + 1 < pts.size() && line_of_sight(m, r.path.back(), pts[i + 1])) continue;
    r.path.push_back(pts[i]);
  }
  r.status = PlanStatus::Exact;
  finish();
  return r;
}

}  // namespace swarmmap::planning

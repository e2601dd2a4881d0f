#include "planning/particle_swarm_path.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <queue>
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
  double length;
};

constexpr double kStallGain = 1e-3;  // cells

constexpr int kDx[8] = {1, -1, 0, 0, 1, -1, 1, -1};
constexpr int kDy[8] = {0, 0, 1, -1, 1, 1, -1, -1};

double octile(Cell a, Cell b) {
  const int dx = std::abs(a.x - b.x), dy = std::abs(a.y - b.y);
  return std::max(dx, dy) - std::min(dx, dy) + std::numbers::sqrt2 * std::min(dx, dy);
}

// Greedy best-first search (open list ordered by h alone, ties to the later push), 8-connected
// without corner cutting, the moves line_of_sight() accepts. Returns start .. goal, or empty
// when the goal is not in the start's component. Adds its expansions to *expansions.
std::vector<Cell> greedy_path(const GridMap& m, Cell start, Cell goal, std::uint64_t* expansions) {
  const std::uint8_t* P = m.free_cells();
  const int W = m.stride();
  constexpr std::uint32_t kNone = 0xffffffffu;
  std::vector<std::uint32_t> parent(m.padded_size(), kNone);
  struct Entry {
    double h;
    std::uint32_t order;
    std::uint32_t cell;
    bool operator<(const Entry& o) const {  // priority_queue pops the largest
      return h != o.h ? h > o.h : order < o.order;
    }
  };
  std::priority_queue<Entry> open;
  std::uint32_t order = 0;
  const std::uint32_t s = m.index(start), g = m.index(goal);
  parent[s] = s;
  open.push({octile(start, goal), order++, s});
  bool found = s == g;
  while (!open.empty() && !found) {
    const std::uint32_t c = open.top().cell;
    open.pop();
    ++*expansions;
    for (int k = 0; k < 8; ++k) {
      const std::uint32_t n = c + kDx[k] + kDy[k] * W;
      if (!P[n] || parent[n] != kNone) continue;
      if (kDx[k] != 0 && kDy[k] != 0 && !(P[c + kDx[k]] && P[c + kDy[k] * W])) continue;
      parent[n] = c;
      if (n == g) {
        found = true;
        break;
      }
      open.push({octile(m.cell(n), goal), order++, n});
    }
  }
  std::vector<Cell> path;
  if (!found) return path;
  for (std::uint32_t c = g;; c = parent[c]) {
    path.push_back(m.cell(c));
    if (c == s) break;
  }
  std::reverse(path.begin(), path.end());
  return path;
}

// The grid path's turning points: from each kept point, the farthest later cell it sees.
// Consecutive cells of a path without corner cutting always see each other, so this succeeds.
std::vector<Cell> string_pull(const GridMap& m, const std::vector<Cell>& path) {
  std::vector<Cell> out{path.front()};
  std::size_t j = 1;
  while (j < path.size()) {
    while (j + 1 < path.size() && line_of_sight(m, out.back(), path[j + 1])) ++j;
    out.push_back(path[j]);
    ++j;
  }
  return out;
}

}  // namespace

PlanResult particle_swarm_path(const GridMap& m, const PlanQuery& q, const ParticleSwarmParams& p,
                               Termination term) {
  if (p.particles < 1 || p.iterations < 1 || p.waypoints < 1 || p.restarts < 1)
    throw Error("pso: particles, iterations, waypoints and restarts must be >= 1");
  if (!(p.inertia >= 0) || !(p.c1 >= 0) || !(p.c2 >= 0) || !(p.v_max_fraction > 0))
    throw Error("pso: need w, c1, c2 >= 0 and v_max_fraction > 0");
  if (!(p.seed_spread >= 0) || p.stall_iterations < 1)
    throw Error("pso: need seed_spread >= 0 and stall_iterations >= 1");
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
  std::uint64_t evaluations = 0;

  // The seed's waypoints (FeasibleSeed), or none (Uniform).
  std::vector<double> seed_x;
  if (p.init == PsoInit::FeasibleSeed) {
    const std::vector<Cell> grid_path = greedy_path(m, start, q.goal, &evaluations);
    if (grid_path.empty()) {
      r.status = PlanStatus::NoPath;
      r.stats.expansions = evaluations;
      finish();
      return r;
    }
    std::vector<Cell> pts = string_pull(m, grid_path);
    if (pts.size() == 2) {  // the goal is in sight: nothing shorter exists
      r.path = pts;
      r.status = PlanStatus::Exact;
      r.stats.expansions = evaluations;
      finish();
      return r;
    }
    // Split the longest segment whose halves are both clear until there are K interior points.
    while (pts.size() < static_cast<std::size_t>(p.waypoints) + 2) {
      std::size_t best = 0;
      double best_len = 0;
      Cell best_mid{};
      for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
        const Cell a = pts[i], b = pts[i + 1];
        const Cell mid{(a.x + b.x) / 2, (a.y + b.y) / 2};
        const double len = std::hypot(double(b.x - a.x), double(b.y - a.y));
        if (len <= best_len || mid == a || mid == b) continue;
        if (!line_of_sight(m, a, mid) || !line_of_sight(m, mid, b)) continue;
        best = i + 1, best_len = len, best_mid = mid;
      }
      if (best == 0) break;
      pts.insert(pts.begin() + static_cast<std::ptrdiff_t>(best), best_mid);
    }
    for (std::size_t i = 1; i + 1 < pts.size(); ++i) {
      seed_x.push_back(pts[i].x);
      seed_x.push_back(pts[i].y);
    }
  }
  const int K = seed_x.empty() ? p.waypoints : static_cast<int>(seed_x.size() / 2);
  const int D = 2 * K, N = p.particles;
  const double hi[2] = {double(m.width() - 1), double(m.height() - 1)};
  const double v_max = p.v_max_fraction * std::max(m.width(), m.height());
  const double penalty =
      p.collision_penalty < 0 ? double(m.width() + m.height()) : p.collision_penalty;

  std::vector<Cell> pts;
  auto polyline = [&](const double* x) {
    pts.assign(1, start);
    for (int k = 0; k < K; ++k) {
      const Cell c{int(std::lround(x[2 * k])), int(std::lround(x[2 * k + 1]))};
      if (!(c == pts.back())) pts.push_back(c);
    }
    if (!(q.goal == pts.back())) pts.push_back(q.goal);
  };
  // The best collision-free particle position seen by any swarm, kept apart from the swarms'
  // own bests (which the penalty may let collide).
  std::vector<double> best_free;
  double best_free_len = std::numeric_limits<double>::infinity();
  auto evaluate = [&](const double* x) {
    ++evaluations;
    polyline(x);
    int hits = 0;
    for (std::size_t i = 1; i < pts.size(); ++i)
      hits += blocked_cells_on_segment(m, pts[i - 1], pts[i]);
    const double len = polyline_length(pts);
    if (hits == 0 && len < best_free_len) {
      best_free_len = len;
      best_free.assign(x, x + D);
    }
    return Evaluation{len + penalty * hits, hits, len};
  };

  bool stopped = false;
  std::vector<double> X(std::size_t(N) * D), V(std::size_t(N) * D), pbest(std::size_t(N) * D);
  std::vector<Evaluation> pbest_eval(N);
  for (int restart = 0; restart < p.restarts && !stopped; ++restart) {
    Rng rng = Rng::stream(p.seed, "planning/pso/" + std::to_string(restart));
    for (int i = 0; i < N; ++i)
      for (int d = 0; d < D; ++d) {
        const std::size_t j = std::size_t(i) * D + d;
        if (seed_x.empty()) {
          X[j] = rng.uniform(0, hi[d % 2]);
          V[j] = rng.uniform(-v_max, v_max) * 0.1;
        } else {
          const double off = i == 0 ? 0.0 : rng.uniform(-p.seed_spread, p.seed_spread);
          X[j] = std::clamp(seed_x[d] + off, 0.0, hi[d % 2]);
          V[j] = rng.uniform(-p.seed_spread, p.seed_spread) * 0.5;
        }
      }
    int g = 0;
    for (int i = 0; i < N; ++i) {
      pbest_eval[i] = evaluate(&X[std::size_t(i) * D]);
      std::copy_n(&X[std::size_t(i) * D], D, &pbest[std::size_t(i) * D]);
      if (pbest_eval[i].fitness < pbest_eval[g].fitness) g = i;
    }
    int since_better = 0;
    for (int it = 0; it < p.iterations && since_better < p.stall_iterations; ++it) {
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
        const Evaluation e = evaluate(&X[std::size_t(i) * D]);
        if (e.fitness < pbest_eval[i].fitness) {
          pbest_eval[i] = e;
          std::copy_n(&X[std::size_t(i) * D], D, &pbest[std::size_t(i) * D]);
        }
      }
      const double before = pbest_eval[g].fitness;
      for (int i = 0; i < N; ++i)
        if (pbest_eval[i].fitness < pbest_eval[g].fitness) g = i;
      // Gains below kStallGain cells (rounding-level waypoint jitter) do not count as progress.
      since_better = pbest_eval[g].fitness < before - kStallGain ? 0 : since_better + 1;
    }
  }
  r.stats.expansions = evaluations;
  if (best_free.empty()) {
    r.status = stopped ? PlanStatus::Timeout : PlanStatus::NoPath;
    finish();
    return r;
  }
  // Drop waypoints that the previous kept point sees past (shortcutting never lengthens).
  polyline(best_free.data());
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

#include "planning/ant_colony_path.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <vector>

#include "core/error.hpp"
#include "core/rng.hpp"
#include "planning/search_common.hpp"

namespace swarmmap::planning {
namespace {
constexpr int kDx[8] = {1, -1, 0, 0, 1, -1, 1, -1};
constexpr int kDy[8] = {0, 0, 1, -1, 1, 1, -1, -1};
}  // namespace

PlanResult ant_colony_path(const GridMap& m, const PlanQuery& q, const AntColonyParams& p,
                           Termination term) {
  if (p.ants < 1 || p.iterations < 1) throw Error("aco: ants and iterations must be >= 1");
  if (!(p.rho > 0 && p.rho <= 1)) throw Error("aco: rho must be in (0, 1]");
  if (!(p.tau_min > 0 && p.tau_max >= p.tau_min)) throw Error("aco: need 0 < tau_min <= tau_max");
  if (!(p.deposit > 0) || !(p.alpha >= 0) || !(p.beta >= 0))
    throw Error("aco: deposit must be > 0, alpha and beta >= 0");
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
  const bool eight = q.connectivity == Connectivity::Eight;
  const int moves = eight ? 8 : 4;
  const std::uint8_t* P = m.free_cells();
  const int W = m.stride();
  const Cell goal = q.goal;
  auto h = [&](Cell c) {
    const int dx = std::abs(c.x - goal.x), dy = std::abs(c.y - goal.y);
    if (!eight) return double(dx + dy);
    const int mn = std::min(dx, dy), mx = std::max(dx, dy);
    return (mx - mn) + std::numbers::sqrt2 * mn;
  };

  std::vector<double> tau(m.padded_size() * 8, p.tau_max);
  std::vector<std::uint32_t> visited(m.padded_size(), 0);
  std::uint32_t walk_id = 0;
  Rng rng = Rng::stream(p.seed, "planning/aco");

  std::vector<Cell> best;
  double best_len = std::numeric_limits<double>::infinity();
  std::vector<Cell> walk, iter_best;
  std::vector<int> walk_dirs, best_dirs, iter_best_dirs;
  std::uint64_t steps = 0;
  const std::size_t max_steps = 2 * m.padded_size();  // each cell entered and left once

  auto deposit_on = [&](const std::vector<Cell>& path, const std::vector<int>& dirs, double len) {
    for (std::size_t i = 0; i + 1 < path.size(); ++i) {
      double& t = tau[m.index(path[i]) * 8 + dirs[i]];
      t = std::min(p.tau_max, t + p.deposit / len);
    }
  };

  for (int it = 0; it < p.iterations; ++it) {
    if (term.should_stop_now(static_cast<std::uint64_t>(it))) {
      if (best.empty()) {
        r.status = PlanStatus::Timeout;
        r.stats.expansions = steps;
        finish();
        return r;
      }
      break;
    }
    double iter_len = std::numeric_limits<double>::infinity();
    iter_best.clear();
    for (int a = 0; a < p.ants; ++a) {
      ++walk_id;
      walk.assign(1, start);
      walk_dirs.clear();
      Cell c = start;
      visited[m.index(c)] = walk_id;
      double len = 0;
      bool reached = false;
      for (std::size_t taken = 0; taken < max_steps; ++taken) {
        const std::uint32_t ci = m.index(c);
        double weight[8];
        double total = 0;
        const double hc = h(c);
        for (int k = 0; k < moves; ++k) {
          weight[k] = 0;
          const std::uint32_t n = ci + kDx[k] + kDy[k] * W;
          if (!P[n] || visited[n] == walk_id) continue;
          const bool diag = kDx[k] != 0 && kDy[k] != 0;
          if (diag && !q.corner_cutting && !(P[ci + kDx[k]] && P[ci + kDy[k] * W])) continue;
          const double step = diag ? std::numbers::sqrt2 : 1.0;
          const double detour = std::max(0.0, step + h({c.x + kDx[k], c.y + kDy[k]}) - hc);
          weight[k] = std::pow(tau[ci * 8 + k], p.alpha) * std::pow(1.0 / (1.0 + detour), p.beta);
          total += weight[k];
        }
        if (total <= 0) {
          // Dead end: step back (the cell stays visited, so the ant never returns to it) and
          // choose again from the previous cell. An ant is thus a randomised depth-first walk:
          // it reaches any reachable goal, where an ant that died here left long routes through
          // clutter unsolved. Only an ant back at the start with no move left dies.
          if (walk.size() <= 1) break;
          const int back = walk_dirs.back();
          len -= (kDx[back] != 0 && kDy[back] != 0) ? std::numbers::sqrt2 : 1.0;
          walk.pop_back();
          walk_dirs.pop_back();
          c = walk.back();
          ++steps;
          continue;
        }
        double pick = rng.uniform() * total;
        int k = 0;
        for (; k < moves - 1; ++k) {
          if (weight[k] > 0 && pick < weight[k]) break;
          pick -= weight[k];
        }
        while (weight[k] <= 0) --k;  // rounding at the end of the wheel
        const bool diag = kDx[k] != 0 && kDy[k] != 0;
        len += diag ? std::numbers::sqrt2 : 1.0;
        c = {c.x + kDx[k], c.y + kDy[k]};
        walk.push_back(c);
        walk_dirs.push_back(k);
        visited[m.index(c)] = walk_id;
        ++steps;
        if (c == goal) {
          reached = true;
          break;
        }
      }
      if (reached && len < iter_len) {
        iter_len = len;
        iter_best = walk;
        iter_best_dirs = walk_dirs;
      }
    }
    for (double& t : tau) t = std::max(p.tau_min, (1 - p.rho) * t);
    if (!iter_best.empty()) {
      if (iter_len < best_len) {
        best_len = iter_len;
        best = iter_best;
        best_dirs = iter_best_dirs;
      }
      deposit_on(iter_best, iter_best_dirs, iter_len);
    }
    if (!best.empty()) deposit_on(best, best_dirs, best_len);
  }
  r.stats.expansions = steps;
  if (best.empty()) {
    r.status = PlanStatus::NoPath;
  } else {
    r.status = PlanStatus::Exact;
    r.path = best;
  }
  finish();
  return r;
}

}  // namespace swarmmap::planning

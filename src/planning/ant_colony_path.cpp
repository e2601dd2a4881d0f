#include "planning/ant_colony_path.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <vector>

#include "core/error.hpp"
#include "core/rng.hpp"
#include "planning/search_common.hpp"

namespace swarmmap::planning {
namespace {
constexpr int kDx[8] = {1, -1, 0, 0, 1, -1, 1, -1};
constexpr int kDy[8] = {0, 0, 1, -1, 1, 1, -1, -1};
constexpr std::uint32_t kUntouched = 0xffffffffu;

// x^e, by multiplication for the usual small integer exponents (std::pow is most of an ant's
// step otherwise).
inline double pow_int_or_real(double x, double e) {
  if (e == 0) return 1.0;
  if (e == 1) return x;
  if (e == 2) return x * x;
  if (e == 3) return x * x * x;
  if (e == 4) return (x * x) * (x * x);
  return std::pow(x, e);
}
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

  // Pheromone with lazy evaporation: a cell's 8 edge values are brought up to date when an ant
  // reads or a path deposits on them, by (1 - rho)^(iterations since their last update) with the
  // floor tau_min. That equals evaporating every edge every iteration (the floor commutes with
  // the decay: max(tau_min, (1 - rho) max(tau_min, t)) = max(tau_min, (1 - rho)^2 t)), without
  // sweeping 8 doubles per cell of the map each iteration, which cost more than the ants.
  const std::size_t cells = m.padded_size();
  auto tau = std::make_unique_for_overwrite<double[]>(cells * 8);
  std::vector<std::uint32_t> tau_iteration(cells, kUntouched);
  std::vector<double> decay(static_cast<std::size_t>(p.iterations) + 1, 1.0);
  for (std::size_t k = 1; k < decay.size(); ++k) decay[k] = decay[k - 1] * (1 - p.rho);
  std::uint32_t now = 0;  // current iteration
  auto refresh = [&](std::uint32_t ci) -> double* {
    double* t = &tau[std::size_t(ci) * 8];
    const std::uint32_t last = tau_iteration[ci];
    if (last == kUntouched) {
      // First touch: tau_max at iteration 0, evaporated since.
      const double v = std::max(p.tau_min, p.tau_max * decay[now]);
      for (int k = 0; k < 8; ++k) t[k] = v;
    } else if (last != now) {
      const double f = decay[now - last];
      for (int k = 0; k < 8; ++k) t[k] = std::max(p.tau_min, t[k] * f);
    }
    tau_iteration[ci] = now;
    return t;
  };
  std::vector<std::uint32_t> visited(cells, 0);
  std::vector<std::uint32_t> position(cells, 0);  // index in the current walk, valid if visited
  std::uint32_t walk_id = 0;
  Rng rng = Rng::stream(p.seed, "planning/aco");

  std::vector<Cell> best;
  double best_len = std::numeric_limits<double>::infinity();
  std::vector<Cell> walk, iter_best, shortened;
  std::vector<int> walk_dirs, best_dirs, iter_best_dirs, shortened_dirs;
  std::uint64_t steps = 0;
  const std::size_t max_steps = 2 * cells;  // each cell entered and left once

  auto move_ok = [&](std::uint32_t ci, int k) {
    const std::uint32_t n = ci + kDx[k] + kDy[k] * W;
    if (!P[n]) return false;
    const bool diag = kDx[k] != 0 && kDy[k] != 0;
    return !diag || q.corner_cutting || (P[ci + kDx[k]] && P[ci + kDy[k] * W]);
  };
  auto step_len = [](int k) { return (kDx[k] != 0 && kDy[k] != 0) ? std::numbers::sqrt2 : 1.0; };

  // Cuts the walk's detours: from each kept cell, the next kept cell is the latest cell of the
  // walk among its neighbours (a legal move). A randomised depth-first walk often comes back
  // beside a cell it passed long before; the cut path keeps only moves of the walk's own graph,
  // so it is still free and connected, and never longer.
  auto shorten = [&]() {
    shortened.assign(1, walk.front());
    shortened_dirs.clear();
    std::size_t i = 0;
    double len = 0;
    while (i + 1 < walk.size()) {
      const std::uint32_t ci = m.index(walk[i]);
      std::size_t next = i + 1;
      int dir = walk_dirs[i];
      for (int k = 0; k < moves; ++k) {
        const std::uint32_t n = ci + kDx[k] + kDy[k] * W;
        if (visited[n] != walk_id || position[n] <= next || !move_ok(ci, k)) continue;
        next = position[n];
        dir = k;
      }
      i = next;
      shortened.push_back(walk[i]);
      shortened_dirs.push_back(dir);
      len += step_len(dir);
    }
    return len;
  };

  auto deposit_on = [&](const std::vector<Cell>& path, const std::vector<int>& dirs, double len) {
    for (std::size_t i = 0; i + 1 < path.size(); ++i) {
      double& t = refresh(m.index(path[i]))[dirs[i]];
      t = std::min(p.tau_max, t + p.deposit / len);
    }
  };

  for (int it = 0; it < p.iterations; ++it) {
    now = static_cast<std::uint32_t>(it);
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
      position[m.index(c)] = 0;
      bool reached = false;
      for (std::size_t taken = 0; taken < max_steps; ++taken) {
        const std::uint32_t ci = m.index(c);
        double weight[8];
        double total = 0;
        const double hc = h(c);
        const double* t = nullptr;
        for (int k = 0; k < moves; ++k) {
          weight[k] = 0;
          const std::uint32_t n = ci + kDx[k] + kDy[k] * W;
          if (visited[n] == walk_id || !move_ok(ci, k)) continue;
          if (!t) t = refresh(ci);
          const double detour = std::max(0.0, step_len(k) + h({c.x + kDx[k], c.y + kDy[k]}) - hc);
          weight[k] =
              pow_int_or_real(t[k], p.alpha) * pow_int_or_real(1.0 / (1.0 + detour), p.beta);
          total += weight[k];
        }
        if (total <= 0) {
          // Dead end: step back (the cell stays visited, so the ant never returns to it) and
          // choose again from the previous cell. An ant is thus a randomised depth-first walk:
          // it reaches any reachable goal, where an ant that died here left long routes through
          // clutter unsolved. Only an ant back at the start with no move left dies.
          if (walk.size() <= 1) break;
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
        c = {c.x + kDx[k], c.y + kDy[k]};
        visited[m.index(c)] = walk_id;
        position[m.index(c)] = static_cast<std::uint32_t>(walk.size());
        walk.push_back(c);
        walk_dirs.push_back(k);
        ++steps;
        if (c == goal) {
          reached = true;
          break;
        }
      }
      if (!reached) continue;
      // Back-tracked cells stay visited with stale positions; only cells on the final walk are
      // candidates of the cut, so mark the walk afresh.
      ++walk_id;
      for (std::size_t i = 0; i < walk.size(); ++i) {
        visited[m.index(walk[i])] = walk_id;
        position[m.index(walk[i])] = static_cast<std::uint32_t>(i);
      }
      const double len = shorten();
      if (len < iter_len) {
        iter_len = len;
        iter_best.swap(shortened);
        iter_best_dirs.swap(shortened_dirs);
      }
    }
    if (!iter_best.empty()) {
      if (iter_len < best_len) {
        best_len = iter_len;
        best = iter_best;
        best_dirs = iter_best_dirs;
      }
    }
    // Evaporation happens between iterations: deposits land on the next iteration's values.
    now = static_cast<std::uint32_t>(it + 1);
    if (!iter_best.empty()) deposit_on(iter_best, iter_best_dirs, iter_len);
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

#include "planning/graph_search.hpp"

#include <chrono>
#include <cstdlib>
#include <numbers>

#include "planning/search_common.hpp"

namespace swarmmap::planning {

PlanResult GraphSearch::solve(const PlanQuery& q, Heuristic h, Termination term) {
  const auto t0 = std::chrono::steady_clock::now();
  term.start();
  Cell start;
  PlanResult r;
  if (auto early = check_query(*map_, q, &start)) {
    r = *early;
  } else {
    const bool eight = q.connectivity == Connectivity::Eight;
    const bool heur = h == Heuristic::Matching;
    const bool w = map_->weighted();
    if (eight) {
      if (heur) r = w ? run<true, true, true>(q, start, term) : run<true, true, false>(q, start, term);
      else r = w ? run<true, false, true>(q, start, term) : run<true, false, false>(q, start, term);
    } else {
      if (heur) r = w ? run<false, true, true>(q, start, term) : run<false, true, false>(q, start, term);
      else r = w ? run<false, false, true>(q, start, term) : run<false, false, false>(q, start, term);
    }
  }
  set_lengths(*map_, &r);
  r.stats.time_us =
      std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

template <bool kEight, bool kHeuristic, bool kWeighted>
PlanResult GraphSearch::run(const PlanQuery& q, Cell start, Termination& term) {
  const GridMap& m = *map_;
  const std::uint8_t* P = m.free_cells();
  const float* F = kWeighted ? m.cost_factors().data() : nullptr;
  const int W = m.stride();
  const std::uint32_t s = m.index(start), t = m.index(q.goal);
  // Goal in padded coordinates, so neighbour coordinates need no conversion.
  const int gx = q.goal.x + 1, gy = q.goal.y + 1;
  const bool cut = q.corner_cutting;

  auto h = [&](int x, int y) -> double {
    if constexpr (!kHeuristic) {
      (void)x, (void)y;
      return 0.0;
    } else {
      const int dx = std::abs(x - gx), dy = std::abs(y - gy);
      if constexpr (kEight) {
        const int mn = dx < dy ? dx : dy, mx = dx < dy ? dy : dx;
        return (mx - mn) + std::numbers::sqrt2 * mn;
      } else {
        return dx + dy;
      }
    }
  };

  SearchBuffers& b = buffers_;
  b.begin(m.padded_size());
  double* g = b.g.data();
  std::uint32_t* parent = b.parent.data();
  g[s] = 0;
  parent[s] = s;
  b.mark_seen(s);
  b.open.push({h(start.x + 1, start.y + 1), 0.0, s});

  PlanResult r;
  r.start_used = start;
  std::uint64_t expansions = 0;
  while (!b.open.empty()) {
    const OpenEntry e = b.open.pop();
    const std::uint32_t c = e.cell;
    if (b.closed(c)) continue;
    b.mark_closed(c);
    if (c == t) {
      r.status = PlanStatus::Exact;
      r.path = trace_path(m, b, t);
      r.stats.expansions = expansions;
      return r;
    }
    if (term.should_stop(expansions)) {
      r.status = PlanStatus::Timeout;
      r.stats.expansions = expansions;
      return r;
    }
    ++expansions;
    const int cy = static_cast<int>(c) / W, cx = static_cast<int>(c) - cy * W;
    const double gc = e.g;
    auto relax = [&](std::uint32_t n, int nx, int ny, double step) {
      if (b.closed(n)) return;
      double ng;
      if constexpr (kWeighted) ng = gc + step * F[n];
      else ng = gc + step;
      if (!b.seen(n) || ng < g[n]) {
        g[n] = ng;
        parent[n] = c;
        b.mark_seen(n);
        b.open.push({ng + h(nx, ny), ng, n});
      }
    };
    const bool e_ = P[c + 1], w_ = P[c - 1], n_ = P[c + W], s_ = P[c - W];
    if (e_) relax(c + 1, cx + 1, cy, 1.0);
    if (w_) relax(c - 1, cx - 1, cy, 1.0);
    if (n_) relax(c + W, cx, cy + 1, 1.0);
    if (s_) relax(c - W, cx, cy - 1, 1.0);
    if constexpr (kEight) {
      constexpr double d = std::numbers::sqrt2;
      if (P[c + 1 + W] && (cut || (e_ && n_))) relax(c + 1 + W, cx + 1, cy + 1, d);
      if (P[c - 1 + W] && (cut || (w_ && n_))) relax(c - 1 + W, cx - 1, cy + 1, d);
      if (P[c + 1 - W] && (cut || (e_ && s_))) relax(c + 1 - W, cx + 1, cy - 1, d);
      if (P[c - 1 - W] && (cut || (w_ && s_))) relax(c - 1 - W, cx - 1, cy - 1, d);
    }
  }
  // Goal blocked or in another component: the thesis returns the route that got closest.
  r.status = PlanStatus::Approximate;
  r.path = trace_path(m, b, closest_closed_cell(m, b, q.goal));
  r.stats.expansions = expansions;
  return r;
}

}  // namespace swarmmap::planning

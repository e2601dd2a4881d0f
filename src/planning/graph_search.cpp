#include "planning/graph_search.hpp"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <limits>
#include <numbers>

#include "planning/search_common.hpp"

namespace swarmmap::planning {

PlanResult GraphSearch::solve(const PlanQuery& q, Heuristic h, Termination term) {
  const auto t0 =
      q.timed ? std::chrono::steady_clock::now() : std::chrono::steady_clock::time_point{};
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
      if (heur)
        r = w ? run<true, true, true>(q, start, term) : run_astar<true>(q, start, term);
      else
        r = w ? run<true, false, true>(q, start, term) : run<true, false, false>(q, start, term);
    } else {
      if (heur)
        r = w ? run<false, true, true>(q, start, term) : run_astar<false>(q, start, term);
      else
        r = w ? run<false, false, true>(q, start, term) : run_unit_cost_dijkstra(q, start, term);
    }
  }
  if (r.stats.length_cells == 0) set_lengths(*map_, &r);  // else set from the move counts
  if (q.timed)
    r.stats.time_us =
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

void GraphSearch::prepare() {
  buffers_.reserve(map_->padded_size());
  if (counts_.size() < map_->padded_size()) counts_.resize(map_->padded_size(), CountState{});
  if (astar_pos_.size() < map_->padded_size()) astar_pos_.resize(map_->padded_size());
  size_fifo();
}

void GraphSearch::size_fifo() {
  const GridMap& m = *map_;
  if (fifo_stamp_.size() != m.padded_size() || fifo_generation_ == 0xFFFFFFFFu) {
    fifo_stamp_.assign(m.padded_size(), 0);
    fifo_parent_.resize(m.padded_size());
    fifo_.resize(m.padded_size());
    fifo_generation_ = 0;
  }
}

PlanResult GraphSearch::run_unit_cost_dijkstra(const PlanQuery& q, Cell start, Termination& term) {
  const GridMap& m = *map_;
  const std::uint8_t* P = m.free_cells();
  const int W = m.stride();
  const std::uint32_t s = m.index(start), t = m.index(q.goal);
  size_fifo();
  const std::uint32_t gen = ++fifo_generation_;
  std::uint32_t* reached = fifo_stamp_.data();
  std::uint32_t* parent = fifo_parent_.data();
  std::uint32_t* fifo = fifo_.data();
  std::size_t head = 0, tail = 0;
  // With unit costs a cell's distance is final when it is first reached.
  reached[s] = gen;
  parent[s] = s;
  fifo[tail++] = s;
  auto trace = [&](std::uint32_t target) {
    std::vector<Cell> path;
    for (std::uint32_t i = target;; i = parent[i]) {
      path.push_back(m.cell(i));
      if (parent[i] == i) break;
    }
    std::reverse(path.begin(), path.end());
    return path;
  };
  PlanResult r;
  r.start_used = start;
  std::uint64_t expansions = 0;
  while (head < tail) {
    const std::uint32_t c = fifo[head++];
    if (c == t) {
      r.status = PlanStatus::Exact;
      r.path = trace(t);
      r.stats.expansions = expansions;
      return r;
    }
    if (term.should_stop(expansions)) {
      r.status = PlanStatus::Timeout;
      r.stats.expansions = expansions;
      return r;
    }
    ++expansions;
    for (const int d : {1, -1, W, -W}) {
      const std::uint32_t n = c + d;
      if (!P[n] || reached[n] == gen) continue;
      reached[n] = gen;
      parent[n] = c;
      fifo[tail++] = n;
    }
  }
  // The FIFO lists reached cells by nondecreasing distance, so the first closest one found
  // is also the nearest to the start among the closest (the tie rule of closest_closed_cell).
  std::uint32_t best = s;
  long long best_d2 = -1;
  for (std::size_t i = 0; i < tail; ++i) {
    const Cell c = m.cell(fifo[i]);
    const long long dx = c.x - q.goal.x, dy = c.y - q.goal.y, d2 = dx * dx + dy * dy;
    if (best_d2 < 0 || d2 < best_d2) best = fifo[i], best_d2 = d2;
  }
  r.status = PlanStatus::Approximate;
  r.path = trace(best);
  r.stats.expansions = expansions;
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

  // h as exact (straight, diagonal) counts, so f = g + h compares exactly (search_buffers.hpp).
  auto h_counts = [&](int x, int y, std::uint32_t* hs, std::uint32_t* hd) {
    if constexpr (!kHeuristic) {
      (void)x, (void)y;
      *hs = 0, *hd = 0;
    } else {
      const int dx = std::abs(x - gx), dy = std::abs(y - gy);
      if constexpr (kEight) {
        const int mn = dx < dy ? dx : dy, mx = dx < dy ? dy : dx;
        *hs = static_cast<std::uint32_t>(mx - mn), *hd = static_cast<std::uint32_t>(mn);
      } else {
        *hs = static_cast<std::uint32_t>(dx + dy), *hd = 0;
      }
    }
  };
  auto value = [](std::uint32_t straight, std::uint32_t diagonal) {
    return double(straight) + std::numbers::sqrt2 * double(diagonal);
  };

  SearchBuffers& b = buffers_;
  b.begin(m.padded_size());
  CellState* st = b.state.data();
  st[s].g = 0;
  st[s].parent = s;
  st[s].straight = st[s].diagonal = 0;
  b.mark_seen(s);
  {
    std::uint32_t hs, hd;
    h_counts(start.x + 1, start.y + 1, &hs, &hd);
    b.open.push({value(hs, hd), 0.0f, s});
  }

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
      if constexpr (!kWeighted) {
        // The length from the exact move counts, without a pass over the path.
        r.stats.length_cells = value(st[t].straight, st[t].diagonal);
        r.stats.length_m = r.stats.length_cells * m.cell_size_m();
      }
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
    const double gc = st[c].g;
    const std::uint32_t cs = st[c].straight, cd = st[c].diagonal;
    auto relax = [&](std::uint32_t n, int nx, int ny, bool diag) {
      if (b.closed(n)) return;
      CellState& sn = st[n];
      if constexpr (kWeighted) {
        const double ng = gc + (diag ? std::numbers::sqrt2 : 1.0) * F[n];
        if (!b.seen(n) || ng < sn.g) {
          sn.g = ng;
          sn.parent = c;
          b.mark_seen(n);
          std::uint32_t hs, hd;
          h_counts(nx, ny, &hs, &hd);
          b.open.push({ng + value(hs, hd), static_cast<float>(ng), n});
        }
      } else {
        const std::uint32_t ns = cs + (diag ? 0 : 1), nd = cd + (diag ? 1 : 0);
        const double ng = value(ns, nd);
        if (!b.seen(n) || ng < sn.g) {
          sn.g = ng;
          sn.parent = c;
          sn.straight = ns;
          sn.diagonal = nd;
          b.mark_seen(n);
          std::uint32_t hs, hd;
          h_counts(nx, ny, &hs, &hd);
          b.open.push({value(ns + hs, nd + hd), static_cast<float>(ng), n}, e.f);
        }
      }
    };
    const bool e_ = P[c + 1], w_ = P[c - 1], n_ = P[c + W], s_ = P[c - W];
    if (e_) relax(c + 1, cx + 1, cy, false);
    if (w_) relax(c - 1, cx - 1, cy, false);
    if (n_) relax(c + W, cx, cy + 1, false);
    if (s_) relax(c - W, cx, cy - 1, false);
    if constexpr (kEight) {
      if (P[c + 1 + W] && (cut || (e_ && n_))) relax(c + 1 + W, cx + 1, cy + 1, true);
      if (P[c - 1 + W] && (cut || (w_ && n_))) relax(c - 1 + W, cx - 1, cy + 1, true);
      if (P[c + 1 - W] && (cut || (e_ && s_))) relax(c + 1 - W, cx + 1, cy - 1, true);
      if (P[c - 1 - W] && (cut || (w_ && s_))) relax(c - 1 - W, cx - 1, cy - 1, true);
    }
  }
  // Goal blocked or in another component: the thesis returns the route that got closest.
  r.status = PlanStatus::Approximate;
  r.path = trace_path(m, b, closest_closed_cell(m, b, q.goal));
  r.stats.expansions = expansions;
  return r;
}

template <bool kEight>
PlanResult GraphSearch::run_astar(const PlanQuery& q, Cell start, Termination& term) {
  const GridMap& m = *map_;
  const std::uint8_t* P = m.free_cells();
  const int W = m.stride();
  const std::uint32_t s = m.index(start), t = m.index(q.goal);
  const int gx = q.goal.x + 1, gy = q.goal.y + 1;
  const bool cut = q.corner_cutting;
  // Stamps as SearchBuffers's: grown only, reset when they would wrap.
  if (counts_stamp_ >= 0xFFFFFFF0u) {
    counts_.assign(std::max(m.padded_size(), counts_.size()), CountState{});
    counts_stamp_ = 0;
  } else if (counts_.size() < m.padded_size()) {
    counts_.resize(m.padded_size(), CountState{});
  }
  counts_stamp_ += 2;
  const std::uint32_t seen = counts_stamp_, closed = counts_stamp_ + 1;
  CountState* st = counts_.data();
  if (astar_pos_.size() < m.padded_size()) astar_pos_.resize(m.padded_size());
  IndexedOpenList& open = astar_open_;
  open.begin(astar_pos_.data());
  auto value = [](std::uint32_t straight, std::uint32_t diagonal) {
    return double(straight) + std::numbers::sqrt2 * double(diagonal);
  };
  auto h_counts = [&](int x, int y, std::uint32_t* hs, std::uint32_t* hd) {
    const int dx = std::abs(x - gx), dy = std::abs(y - gy);
    if constexpr (kEight) {
      const int mn = dx < dy ? dx : dy, mx = dx < dy ? dy : dx;
      *hs = static_cast<std::uint32_t>(mx - mn), *hd = static_cast<std::uint32_t>(mn);
    } else {
      *hs = static_cast<std::uint32_t>(dx + dy), *hd = 0;
    }
  };
  auto trace = [&](std::uint32_t target) {
    std::vector<Cell> path;
    path.resize(static_cast<std::size_t>(st[target].straight + st[target].diagonal) + 1);
    std::size_t k = path.size();
    for (std::uint32_t i = target;; i = st[i].parent) {
      path[--k] = m.cell(i);
      if (st[i].parent == i) break;
    }
    return path;
  };
  st[s] = {seen, s, 0, 0};
  {
    std::uint32_t hs, hd;
    h_counts(start.x + 1, start.y + 1, &hs, &hd);
    open.push({value(hs, hd), 0.0f, s}, -1.0);
  }
  PlanResult r;
  r.start_used = start;
  std::uint64_t expansions = 0;
  while (!open.empty()) {
    const OpenEntry e = open.pop();
    const std::uint32_t c = e.cell;
    if (st[c].stamp == closed) continue;  // only a duplicate pushed onto the stack
    st[c].stamp = closed;
    if (c == t) {
      r.status = PlanStatus::Exact;
      r.path = trace(t);
      r.stats.length_cells = value(st[t].straight, st[t].diagonal);
      r.stats.length_m = r.stats.length_cells * m.cell_size_m();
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
    const std::uint32_t cs = st[c].straight, cd = st[c].diagonal;
    // Forced inline: left as a call, it cost a call per neighbour (8 per expansion).
    auto relax = [&](std::uint32_t n, int nx, int ny, std::uint32_t ns, std::uint32_t nd)
        __attribute__((always_inline)) {
      CountState& sn = st[n];
      if (sn.stamp == closed) return;
      const double ng = value(ns, nd);
      const bool was_open = sn.stamp == seen;
      if (was_open && !(ng < value(sn.straight, sn.diagonal))) return;
      sn = {seen, c, ns, nd};
      std::uint32_t hs, hd;
      h_counts(nx, ny, &hs, &hd);
      const OpenEntry ne{value(ns + hs, nd + hd), static_cast<float>(ng), n};
      // An open cell is in the heap, or on the stack with f = e.f, where consistency forbids a
      // cheaper path (it would have f < e.f); such a path is pushed again all the same.
      if (was_open && open.in_heap(n))
        open.improve(ne, e.f);
      else
        open.push(ne, e.f);
    };
    const bool e_ = P[c + 1], w_ = P[c - 1], n_ = P[c + W], s_ = P[c - W];
    if (e_) relax(c + 1, cx + 1, cy, cs + 1, cd);
    if (w_) relax(c - 1, cx - 1, cy, cs + 1, cd);
    if (n_) relax(c + W, cx, cy + 1, cs + 1, cd);
    if (s_) relax(c - W, cx, cy - 1, cs + 1, cd);
    if constexpr (kEight) {
      if (P[c + 1 + W] && (cut || (e_ && n_))) relax(c + 1 + W, cx + 1, cy + 1, cs, cd + 1);
      if (P[c - 1 + W] && (cut || (w_ && n_))) relax(c - 1 + W, cx - 1, cy + 1, cs, cd + 1);
      if (P[c + 1 - W] && (cut || (e_ && s_))) relax(c + 1 - W, cx + 1, cy - 1, cs, cd + 1);
      if (P[c - 1 - W] && (cut || (w_ && s_))) relax(c - 1 - W, cx - 1, cy - 1, cs, cd + 1);
    }
  }
  // Goal blocked or in another component: the closed cell closest to it (ties to the smaller g,
  // as closest_closed_cell).
  std::uint32_t best = s;
  long long best_d2 = std::numeric_limits<long long>::max();
  double best_g = std::numeric_limits<double>::infinity();
  for (int y = 0; y < m.height(); ++y)
    for (int x = 0; x < m.width(); ++x) {
      const std::uint32_t i = m.index({x, y});
      if (st[i].stamp != closed) continue;
      const long long dx = x - q.goal.x, dy = y - q.goal.y, d2 = dx * dx + dy * dy;
      const double g = value(st[i].straight, st[i].diagonal);
      if (d2 < best_d2 || (d2 == best_d2 && g < best_g)) best = i, best_d2 = d2, best_g = g;
    }
  r.status = PlanStatus::Approximate;
  r.path = trace(best);
  r.stats.expansions = expansions;
  return r;
}

}  // namespace swarmmap::planning

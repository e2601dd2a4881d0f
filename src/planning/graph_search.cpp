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

namespace {

// The 8 moves of the unweighted A*, in the order it relaxes them (the order of the tied stack
// and of heap ties, so it must not change): E, W, N, S, NE, NW, SE, SW. Bit k of a neighbourhood
// byte is "the cell in direction k of c is free", bit k of a move mask "relax the move k".
constexpr int kMoveDx[8] = {1, -1, 0, 0, 1, -1, 1, -1};
constexpr int kMoveDy[8] = {0, 0, 1, -1, 1, 1, -1, -1};
constexpr std::uint32_t kStartArrival = 8;  ///< CountState::arrival of the start

constexpr int move_of(int dx, int dy) {
  for (int k = 0; k < 8; ++k)
    if (kMoveDx[k] == dx && kMoveDy[k] == dy) return k;
  return -1;
}

// kSuccessors[cut][arrival][neighbourhood]: the moves of a cell c worth relaxing when c was
// reached by the move `arrival` from its parent p (8: c is the start). A move to a neighbour n
// of c that is also a neighbour of p, reachable from p by a legal move, is left out: p was
// expanded before c and relaxed n then (or an ancestor of p gave n a cost at least as low,
// by the same argument one level up), so g(n) <= g(p) + cost(p, n) < g(p) + cost(p, c) +
// cost(c, n) (adjacent cells never lie on one line with p, so the inequality is strict by at
// least 2 - sqrt2 in every case, far above rounding), and relaxing n from c would change
// nothing. So the search does exactly what it did with all 8 relaxations (same order of pushes,
// same expansions and paths), with about half as many. This is the "natural neighbour" rule of
// jump point search used only where it is a no-op; A* still expands every cell it did.
struct SuccessorTable {
  std::uint8_t mask[2][9][256];
};

constexpr SuccessorTable make_successor_table() {
  SuccessorTable t{};
  for (int cut = 0; cut < 2; ++cut)
    for (int a = 0; a <= 8; ++a)
      for (int nb = 0; nb < 256; ++nb) {
        auto free_at = [&](int dx, int dy) {  // relative to c; c itself is free
          if (dx == 0 && dy == 0) return true;
          return ((nb >> move_of(dx, dy)) & 1) != 0;
        };
        std::uint8_t m = 0;
        for (int k = 0; k < 8; ++k) {
          const int kx = kMoveDx[k], ky = kMoveDy[k];
          if (!free_at(kx, ky)) continue;
          if (k >= 4 && !cut && !(free_at(kx, 0) && free_at(0, ky))) continue;  // corner
          if (a < 8) {
            // n - p = (arrival) + (k); p = c - (arrival)
            const int ax = kMoveDx[a], ay = kMoveDy[a];
            const int vx = ax + kx, vy = ay + ky;
            if (vx == 0 && vy == 0) continue;  // n is p (closed)
            if (vx >= -1 && vx <= 1 && vy >= -1 && vy <= 1) {
              // Is p -> n a legal move? n is free (above); a diagonal one also needs p's two
              // side cells, p + (vx, 0) and p + (0, vy), i.e. c + (vx - ax, -ay) and
              // c + (-ax, vy - ay), both within c's neighbourhood.
              const bool legal =
                  vx == 0 || vy == 0 || cut || (free_at(vx - ax, -ay) && free_at(-ax, vy - ay));
              if (legal) continue;
            }
          }
          m = static_cast<std::uint8_t>(m | (1u << k));
        }
        t.mask[cut][a][nb] = m;
      }
  return t;
}

constexpr SuccessorTable kSuccessors = make_successor_table();

}  // namespace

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
  // Padded index offset of each move (kMoveDx/kMoveDy order); 4-connected uses the first four.
  const int off[8] = {1, -1, W, -W, 1 + W, -1 + W, 1 - W, -1 - W};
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
  // Back from the target by the arrival moves, coordinates and index together (no division).
  auto trace = [&](std::uint32_t target) {
    std::vector<Cell> path;
    path.resize(static_cast<std::size_t>(st[target].straight + st[target].diagonal) + 1);
    std::size_t k = path.size();
    Cell cell = m.cell(target);
    for (std::uint32_t i = target;;) {
      path[--k] = cell;
      const std::uint32_t a = st[i].arrival;
      if (a == kStartArrival) break;
      i -= static_cast<std::uint32_t>(off[a]);
      cell = {cell.x - kMoveDx[a], cell.y - kMoveDy[a]};
    }
    return path;
  };
  st[s] = {seen, 0, 0, kStartArrival};
  {
    std::uint32_t hs, hd;
    h_counts(start.x + 1, start.y + 1, &hs, &hd);
    open.push({value(hs, hd), 0.0f, s}, -1.0);
  }
  PlanResult r;
  r.start_used = start;
  std::uint64_t expansions = 0;
  // The last tied successor of an expansion is the stack's top, expanded next: it is held here
  // instead of being pushed and popped (the earlier tied ones go onto the stack, so the order is
  // the stack's, exactly).
  OpenEntry next{};
  bool have_next = false;
  while (have_next || !open.empty()) {
    const OpenEntry e = have_next ? next : open.pop();
    have_next = false;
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
    auto relax = [&](int k, std::uint32_t ns, std::uint32_t nd) __attribute__((always_inline)) {
      const std::uint32_t n = c + static_cast<std::uint32_t>(off[k]);
      CountState& sn = st[n];
      if (sn.stamp == closed) return;
      const double ng = value(ns, nd);
      const bool was_open = sn.stamp == seen;
      if (was_open && !(ng < value(sn.straight, sn.diagonal))) return;
      sn = {seen, ns, nd, static_cast<std::uint32_t>(k)};
      std::uint32_t hs, hd;
      h_counts(cx + kMoveDx[k], cy + kMoveDy[k], &hs, &hd);
      const OpenEntry ne{value(ns + hs, nd + hd), static_cast<float>(ng), n};
      // An open cell is in the heap, or on the stack with f = e.f, where consistency forbids a
      // cheaper path (it would have f < e.f); such a path is pushed again all the same.
      const bool in_heap = was_open && open.in_heap(n);
      if (ne.f == e.f) {
        if (in_heap) open.take_out(n);
        if (have_next) open.push_tied(next);
        open.mark_outside(n);
        next = ne, have_next = true;
      } else if (in_heap) {
        open.improve(ne, e.f);
      } else {
        open.push(ne);
      }
    };
    if constexpr (kEight) {
      const unsigned nb = unsigned(P[c + 1]) | unsigned(P[c - 1]) << 1 | unsigned(P[c + W]) << 2 |
                          unsigned(P[c - W]) << 3 | unsigned(P[c + 1 + W]) << 4 |
                          unsigned(P[c - 1 + W]) << 5 | unsigned(P[c + 1 - W]) << 6 |
                          unsigned(P[c - 1 - W]) << 7;
      const unsigned moves = kSuccessors.mask[cut ? 1 : 0][st[c].arrival][nb];
      if (moves & 1u) relax(0, cs + 1, cd);
      if (moves & 2u) relax(1, cs + 1, cd);
      if (moves & 4u) relax(2, cs + 1, cd);
      if (moves & 8u) relax(3, cs + 1, cd);
      if (moves & 16u) relax(4, cs, cd + 1);
      if (moves & 32u) relax(5, cs, cd + 1);
      if (moves & 64u) relax(6, cs, cd + 1);
      if (moves & 128u) relax(7, cs, cd + 1);
    } else {
      if (P[c + 1]) relax(0, cs + 1, cd);
      if (P[c - 1]) relax(1, cs + 1, cd);
      if (P[c + W]) relax(2, cs + 1, cd);
      if (P[c - W]) relax(3, cs + 1, cd);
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

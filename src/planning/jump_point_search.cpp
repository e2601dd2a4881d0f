#include "planning/jump_point_search.hpp"

#include <chrono>
#include <cstdlib>
#include <numbers>

#include "planning/search_common.hpp"

namespace swarmmap::planning {
namespace {
constexpr std::uint32_t kNone = 0;  // padded index 0 is a border cell, never a jump point
int sign(int v) { return (v > 0) - (v < 0); }
}  // namespace

// Straight jump from c in direction d (+-1 or +-stride); `side` is the perpendicular offset.
std::uint32_t JumpPointSearch::jump_straight(std::uint32_t c, int d, int side) const {
  const std::uint8_t* P = map_->free_cells();
  for (;;) {
    c += d;
    if (!P[c]) return kNone;
    if (c == goal_) return c;
    if ((P[c + side] && !P[c - d + side]) || (P[c - side] && !P[c - d - side])) return c;
  }
}

std::uint32_t JumpPointSearch::jump_diagonal(std::uint32_t c, int dx, int dy_w) const {
  const std::uint8_t* P = map_->free_cells();
  const int W = map_->stride();
  for (;;) {
    if (!(P[c + dx] && P[c + dy_w] && P[c + dx + dy_w])) return kNone;
    c += dx + dy_w;
    if (c == goal_) return c;
    if (jump_straight(c, dx, W) != kNone || jump_straight(c, dy_w, 1) != kNone) return c;
  }
}

PlanResult JumpPointSearch::solve(const PlanQuery& query, Termination term) {
  const auto t0 = std::chrono::steady_clock::now();
  term.start();
  PlanQuery q = query;
  q.connectivity = Connectivity::Eight;
  q.corner_cutting = false;
  Cell start;
  PlanResult r;
  auto finish = [&]() {
    set_lengths(*map_, &r);
    r.stats.time_us =
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
    return r;
  };
  if (auto early = check_query(*map_, q, &start)) {
    r = *early;
    return finish();
  }
  const GridMap& m = *map_;
  const std::uint8_t* P = m.free_cells();
  const int W = m.stride();
  const std::uint32_t s = m.index(start);
  goal_ = m.index(q.goal);
  const int gx = q.goal.x + 1, gy = q.goal.y + 1;
  // Octile distances as exact (straight, diagonal) counts (search_buffers.hpp).
  auto counts = [](int dx, int dy, std::uint32_t* cs, std::uint32_t* cd) {
    dx = std::abs(dx), dy = std::abs(dy);
    const int mn = dx < dy ? dx : dy, mx = dx < dy ? dy : dx;
    *cs = static_cast<std::uint32_t>(mx - mn), *cd = static_cast<std::uint32_t>(mn);
  };
  auto value = [](std::uint32_t cs, std::uint32_t cd) {
    return double(cs) + std::numbers::sqrt2 * double(cd);
  };

  SearchBuffers& b = buffers_;
  b.begin(m.padded_size());
  CellState* st = b.state.data();
  st[s] = CellState{0.0, s, st[s].stamp, 0, 0};
  b.mark_seen(s);
  {
    std::uint32_t hs, hd;
    counts(start.x + 1 - gx, start.y + 1 - gy, &hs, &hd);
    b.open.push({value(hs, hd), 0.0f, s});
  }
  r.start_used = start;
  std::uint64_t expansions = 0;

  bool found = false;
  while (!b.open.empty()) {
    const OpenEntry e = b.open.pop();
    const std::uint32_t c = e.cell;
    if (b.closed(c)) continue;
    b.mark_closed(c);
    if (c == goal_) {
      found = true;
      break;
    }
    if (term.should_stop(expansions)) {
      r.status = PlanStatus::Timeout;
      r.stats.expansions = expansions;
      return finish();
    }
    ++expansions;
    const int cy = static_cast<int>(c) / W, cx = static_cast<int>(c) - cy * W;
    const std::uint32_t c_s = st[c].straight, c_d = st[c].diagonal;
    auto add = [&](std::uint32_t j) {
      if (j == kNone || b.closed(j)) return;
      const int jy = static_cast<int>(j) / W, jx = static_cast<int>(j) - jy * W;
      std::uint32_t ds, dd, hs, hd;
      counts(jx - cx, jy - cy, &ds, &dd);
      const std::uint32_t ns = c_s + ds, nd = c_d + dd;
      const double ng = value(ns, nd);
      if (!b.seen(j) || ng < st[j].g) {
        st[j].g = ng;
        st[j].parent = c;
        st[j].straight = ns;
        st[j].diagonal = nd;
        b.mark_seen(j);
        counts(jx - gx, jy - gy, &hs, &hd);
        b.open.push({value(ns + hs, nd + hd), static_cast<float>(ng), j});
      }
    };
    auto straight = [&](int d, int side) { add(jump_straight(c, d, side)); };
    auto diagonal = [&](int dx, int dy) { add(jump_diagonal(c, dx, dy * W)); };
    if (c == s) {
      straight(1, W), straight(-1, W), straight(W, 1), straight(-W, 1);
      diagonal(1, 1), diagonal(-1, 1), diagonal(1, -1), diagonal(-1, -1);
      continue;
    }
    const std::uint32_t p = st[c].parent;
    const int py = static_cast<int>(p) / W, px = static_cast<int>(p) - py * W;
    const int dx = sign(cx - px), dy = sign(cy - py);
    if (dx != 0 && dy != 0) {
      straight(dx, W);
      straight(dy * W, 1);
      diagonal(dx, dy);
    } else if (dx != 0) {
      straight(dx, W);
      if (P[c + W] && !P[c - dx + W]) straight(W, 1), diagonal(dx, 1);
      if (P[c - W] && !P[c - dx - W]) straight(-W, 1), diagonal(dx, -1);
    } else {
      straight(dy * W, 1);
      if (P[c + 1] && !P[c + 1 - dy * W]) straight(1, W), diagonal(1, dy);
      if (P[c - 1] && !P[c - 1 - dy * W]) straight(-1, W), diagonal(-1, dy);
    }
  }

  if (!found) {
    // JPS closes only jump points, so the closest reachable cell comes from a full A* run.
    r = fallback_.solve(q, Heuristic::Matching, term);
    r.stats.expansions += expansions;
    return finish();
  }
  // Jump points to cells: every segment between jump points is straight or diagonal.
  const std::vector<Cell> jumps = trace_path(m, b, goal_);
  r.status = PlanStatus::Exact;
  r.path.push_back(jumps.front());
  for (std::size_t i = 1; i < jumps.size(); ++i) {
    Cell c = jumps[i - 1];
    const int sx = sign(jumps[i].x - c.x), sy = sign(jumps[i].y - c.y);
    while (!(c == jumps[i])) {
      if (c.x != jumps[i].x) c.x += sx;
      if (c.y != jumps[i].y) c.y += sy;
      r.path.push_back(c);
    }
  }
  r.stats.expansions = expansions;
  return finish();
}

}  // namespace swarmmap::planning

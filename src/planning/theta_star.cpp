#include "planning/theta_star.hpp"

#include <chrono>
#include <cmath>
#include <numbers>

#include "planning/line_of_sight.hpp"
#include "planning/search_common.hpp"

namespace swarmmap::planning {

PlanResult ThetaStar::solve(const PlanQuery& query, Termination term) {
  const auto t0 =
      query.timed ? std::chrono::steady_clock::now() : std::chrono::steady_clock::time_point{};
  term.start();
  PlanResult r;
  Cell start;
  auto finish = [&]() {
    set_lengths(*map_, &r);
    if (query.timed)
      r.stats.time_us =
          std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
  };
  if (auto early = check_query(*map_, query, &start)) {
    r = *early;
    finish();
    return r;
  }
  const GridMap& m = *map_;
  const std::uint8_t* P = m.free_cells();
  const int W = m.stride();
  const std::uint32_t s = m.index(start), t = m.index(query.goal);
  const Cell goal = query.goal;
  auto h = [&](Cell c) { return std::hypot(double(c.x - goal.x), double(c.y - goal.y)); };
  auto dist = [](Cell a, Cell b) { return std::hypot(double(a.x - b.x), double(a.y - b.y)); };

  SearchBuffers& b = buffers_;
  b.begin(m.padded_size());
  b.state[s].g = 0;
  b.state[s].parent = s;
  b.mark_seen(s);
  b.open.push({h(start), 0.0, s});
  r.start_used = start;
  std::uint64_t expansions = 0;
  static constexpr int kDx[8] = {1, -1, 0, 0, 1, -1, 1, -1};
  static constexpr int kDy[8] = {0, 0, 1, -1, 1, 1, -1, -1};
  while (!b.open.empty()) {
    const OpenEntry e = b.open.pop();
    const std::uint32_t c = e.cell;
    if (b.closed(c)) continue;
    b.mark_closed(c);
    if (c == t) {
      r.status = PlanStatus::Exact;
      r.path = trace_path(m, b, t);
      r.stats.expansions = expansions;
      finish();
      return r;
    }
    if (term.should_stop(expansions)) {
      r.status = PlanStatus::Timeout;
      r.stats.expansions = expansions;
      finish();
      return r;
    }
    ++expansions;
    const Cell cc = m.cell(c);
    const std::uint32_t pc = b.state[c].parent;
    const Cell pcell = m.cell(pc);
    for (int k = 0; k < 8; ++k) {
      const std::uint32_t n = c + kDx[k] + kDy[k] * W;
      if (!P[n] || b.closed(n)) continue;
      if (kDx[k] != 0 && kDy[k] != 0 && !(P[c + kDx[k]] && P[c + kDy[k] * W])) continue;
      const Cell nc{cc.x + kDx[k], cc.y + kDy[k]};
      std::uint32_t par = c;
      double ng = e.g + ((kDx[k] != 0 && kDy[k] != 0) ? std::numbers::sqrt2 : 1.0);
      if (pc != c && line_of_sight(m, pcell, nc)) {
        par = pc;
        ng = b.state[pc].g + dist(pcell, nc);
      }
      if (!b.seen(n) || ng < b.state[n].g) {
        b.state[n].g = ng;
        b.state[n].parent = par;
        b.mark_seen(n);
        b.open.push({ng + h(nc), static_cast<float>(ng), n});
      }
    }
  }
  r.status = PlanStatus::Approximate;
  r.path = trace_path(m, b, closest_closed_cell(m, b, goal));
  r.stats.expansions = expansions;
  finish();
  return r;
}

}  // namespace swarmmap::planning

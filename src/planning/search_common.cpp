#include "planning/search_common.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace swarmmap::planning {

const char* to_string(PlanStatus s) {
  switch (s) {
    case PlanStatus::Exact:
      return "exact";
    case PlanStatus::Approximate:
      return "approximate";
    case PlanStatus::Timeout:
      return "timeout";
    case PlanStatus::InvalidStart:
      return "invalid_start";
    case PlanStatus::InvalidGoal:
      return "invalid_goal";
    case PlanStatus::NoPath:
      return "no_path";
  }
  return "unknown";
}

double polyline_length(const std::vector<Cell>& path) {
  double len = 0;
  for (std::size_t i = 1; i < path.size(); ++i) {
    const int dx = std::abs(path[i].x - path[i - 1].x), dy = std::abs(path[i].y - path[i - 1].y);
    // Exact constants for unit and diagonal steps so sums match the Moving AI optima bit for bit.
    if (dx + dy == 1)
      len += 1.0;
    else if (dx == 1 && dy == 1)
      len += std::numbers::sqrt2;
    else
      len += std::hypot(double(dx), double(dy));
  }
  return len;
}

std::optional<PlanResult> check_query(const GridMap& map, const PlanQuery& q, Cell* start_used) {
  PlanResult r;
  Cell s = q.start;
  r.start_used = s;
  if (!map.in_bounds(s)) {
    r.status = PlanStatus::InvalidStart;
    return r;
  }
  if (q.thesis_start_shift) {
    while (map.in_bounds(s) && !map.passable(s)) s = {s.x + 1, s.y + 1};
  }
  r.start_used = s;
  if (!map.passable(s)) {
    r.status = PlanStatus::InvalidStart;
    return r;
  }
  if (!map.in_bounds(q.goal)) {
    r.status = PlanStatus::InvalidGoal;
    return r;
  }
  *start_used = s;
  if (s == q.goal) {
    r.status = PlanStatus::Exact;
    r.path = {s};
    return r;
  }
  return std::nullopt;
}

std::vector<Cell> trace_path(const GridMap& map, const SearchBuffers& b, std::uint32_t target) {
  std::vector<Cell> path;
  std::uint32_t i = target;
  for (;;) {
    path.push_back(map.cell(i));
    const std::uint32_t p = b.state[i].parent;
    if (p == i) break;
    i = p;
  }
  std::reverse(path.begin(), path.end());
  return path;
}

std::uint32_t closest_closed_cell(const GridMap& map, const SearchBuffers& b, Cell goal) {
  std::uint32_t best = 0;
  long long best_d2 = std::numeric_limits<long long>::max();
  double best_g = std::numeric_limits<double>::infinity();
  for (int y = 0; y < map.height(); ++y)
    for (int x = 0; x < map.width(); ++x) {
      const std::uint32_t i = map.index({x, y});
      if (!b.closed(i)) continue;
      const long long dx = x - goal.x, dy = y - goal.y;
      const long long d2 = dx * dx + dy * dy;
      if (d2 < best_d2 || (d2 == best_d2 && b.state[i].g < best_g)) {
        best = i;
        best_d2 = d2;
        best_g = b.state[i].g;
      }
    }
  return best;
}

void set_lengths(const GridMap& map, PlanResult* r) {
  r->stats.length_cells = polyline_length(r->path);
  r->stats.length_m = r->stats.length_cells * map.cell_size_m();
}

}  // namespace swarmmap::planning

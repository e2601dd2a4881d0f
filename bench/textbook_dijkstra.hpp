// The baseline for planning_baseline_bench: Dijkstra as the thesis's Python code and many
// textbooks write it (FACTS.md 1.6): a heap of (distance, cell, partial path) where every push
// copies the whole partial path, a dense "visited" matrix, 4 axis moves. Kept in bench/ only,
// to measure what the flat-array search in src/planning gains; never used by the system.
#pragma once

#include <cmath>
#include <cstdint>
#include <queue>
#include <vector>

#include "core/grid.hpp"

namespace swarmmap::bench {

struct TextbookCell {
  int x, y;
};

/// Path from s to t (empty when unreachable) on a 0/1 grid, 4-connected, unit steps.
inline std::vector<TextbookCell> textbook_dijkstra(const Grid<std::uint8_t>& grid, TextbookCell s,
                                                   TextbookCell t) {
  struct Item {
    double d;
    TextbookCell c;
    std::vector<TextbookCell> path;
    bool operator>(const Item& o) const { return d > o.d; }
  };
  Grid<double> dist(grid.width(), grid.height(), INFINITY);
  Grid<std::uint8_t> visited(grid.width(), grid.height(), 0);
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> heap;
  dist(s.x, s.y) = 0;
  heap.push({0.0, s, {s}});
  const int dx[4] = {1, -1, 0, 0}, dy[4] = {0, 0, 1, -1};
  while (!heap.empty()) {
    Item it = heap.top();
    heap.pop();
    if (it.c.x == t.x && it.c.y == t.y) return it.path;
    if (visited(it.c.x, it.c.y)) continue;
    visited(it.c.x, it.c.y) = 1;
    for (int k = 0; k < 4; ++k) {
      const int nx = it.c.x + dx[k], ny = it.c.y + dy[k];
      if (!grid.in_bounds(nx, ny) || grid(nx, ny) || visited(nx, ny)) continue;
      const double nd = it.d + std::hypot(double(dx[k]), double(dy[k]));
      if (nd < dist(nx, ny)) {
        dist(nx, ny) = nd;
        std::vector<TextbookCell> p = it.path;  // the copy at every push
        p.push_back({nx, ny});
        heap.push({nd, {nx, ny}, std::move(p)});
      }
    }
  }
  return {};
}

}  // namespace swarmmap::bench

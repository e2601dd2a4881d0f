#include "planning/benchmark_maps.hpp"

#include <algorithm>
#include <numeric>

#include "core/error.hpp"
#include "core/rng.hpp"
#include "planning/cost_field.hpp"
#include "planning/grid_map.hpp"

namespace swarmmap::planning {
namespace {

int draw(Rng& rng, int lo, int hi) {  // uniform in lo .. hi (inclusive)
  return lo + static_cast<int>(rng.below(static_cast<std::uint64_t>(hi - lo + 1)));
}

int find(std::vector<int>& up, int i) {
  while (up[i] != i) i = up[i] = up[up[i]];
  return i;
}

}  // namespace

Grid<std::uint8_t> room_map(const RoomMapParams& p, std::uint64_t seed) {
  if (p.width < 3 || p.height < 3) throw Error("room map: width and height must be >= 3");
  if (p.room < 4) throw Error("room map: room must be >= 4 cells");
  if (p.max_door < 1 || p.max_door > p.room - 3)
    throw Error("room map: max_door must be in 1 .. room - 3");
  if (!(p.door_probability >= 0 && p.door_probability <= 1))
    throw Error("room map: door_probability must be in [0, 1]");
  Grid<std::uint8_t> g(p.width, p.height, 0);
  // Walls on every multiple of the pitch and on the last row and column.
  for (int y = 0; y < p.height; ++y)
    for (int x = 0; x < p.width; ++x)
      if (x % p.room == 0 || y % p.room == 0 || x == p.width - 1 || y == p.height - 1) g(x, y) = 1;
  // Room k along an axis spans lo(k) .. hi(k) (inclusive), between walls.
  auto lo = [&](int k) { return k * p.room + 1; };
  auto hi = [&](int k, int side) { return std::min((k + 1) * p.room, side - 1) - 1; };
  auto count = [&](int side) {
    int n = 0;
    while (lo(n) <= hi(n, side)) ++n;
    return n;
  };
  const int nx = count(p.width), ny = count(p.height);
  struct Wall {
    int a, b;       // rooms (i + j * nx) on either side
    bool vertical;  // a wall at x = const between rooms i and i + 1
    int i, j;       // the room on its lower side
  };
  std::vector<Wall> walls;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      if (i + 1 < nx) walls.push_back({i + j * nx, i + 1 + j * nx, true, i, j});
      if (j + 1 < ny) walls.push_back({i + j * nx, i + (j + 1) * nx, false, i, j});
    }
  Rng rng = Rng::stream(seed, "planning/room_map");
  for (std::size_t k = walls.size(); k > 1; --k)  // Fisher-Yates
    std::swap(walls[k - 1], walls[rng.below(k)]);
  std::vector<int> up(static_cast<std::size_t>(nx * ny));
  std::iota(up.begin(), up.end(), 0);
  for (const Wall& w : walls) {
    const int ra = find(up, w.a), rb = find(up, w.b);
    const bool tree = ra != rb;  // Kruskal on shuffled walls: a random spanning tree
    if (tree) up[ra] = rb;
    const double u = rng.uniform();  // drawn for every wall, so the sequence is fixed
    if (!tree && u >= p.door_probability) continue;
    // The door runs along the wall, within the span of the room on its lower side.
    const int a0 = w.vertical ? lo(w.j) : lo(w.i);
    const int a1 = w.vertical ? hi(w.j, p.height) : hi(w.i, p.width);
    const int width = std::min(draw(rng, 1, p.max_door), a1 - a0 + 1);
    const int from = draw(rng, a0, a1 - width + 1);
    const int at = (w.vertical ? w.i : w.j) * p.room + p.room;  // the wall's line
    for (int t = from; t < from + width; ++t) (w.vertical ? g(at, t) : g(t, at)) = 0;
  }
  return g;
}

Grid<std::uint8_t> open_map(const OpenMapParams& p, std::uint64_t seed) {
  if (p.width < 3 || p.height < 3) throw Error("open map: width and height must be >= 3");
  if (!(p.coverage >= 0 && p.coverage <= 0.5))
    throw Error("open map: coverage must be in [0, 0.5]");
  if (p.min_block < 1 || p.max_block < p.min_block)
    throw Error("open map: block sides need 1 <= min_block <= max_block");
  if (!(p.pillar_share >= 0 && p.pillar_share <= 1))
    throw Error("open map: pillar_share must be in [0, 1]");
  Grid<std::uint8_t> g(p.width, p.height, 0);
  Rng rng = Rng::stream(seed, "planning/open_map");
  const double cells = static_cast<double>(g.size());
  std::size_t blocked = 0;
  const double block_target = p.coverage * (1 - p.pillar_share) * cells;
  while (static_cast<double>(blocked) < block_target) {
    const int w = std::min(draw(rng, p.min_block, p.max_block), p.width);
    const int h = std::min(draw(rng, p.min_block, p.max_block), p.height);
    const int x0 = draw(rng, 0, p.width - w), y0 = draw(rng, 0, p.height - h);
    for (int y = y0; y < y0 + h; ++y)
      for (int x = x0; x < x0 + w; ++x)
        if (!g(x, y)) g(x, y) = 1, ++blocked;
  }
  while (static_cast<double>(blocked) < p.coverage * cells) {
    const int x = draw(rng, 0, p.width - 1), y = draw(rng, 0, p.height - 1);
    if (!g(x, y)) g(x, y) = 1, ++blocked;
  }
  return g;
}

std::vector<BenchQuery> bench_queries(const Grid<std::uint8_t>& grid, int starts,
                                      int goals_per_start, std::uint64_t seed) {
  const GridMap map(grid);
  CostField field(map);
  Rng rng = Rng::stream(seed, "planning/bench_queries");
  std::vector<BenchQuery> out;
  std::vector<std::uint32_t> reached;
  for (int s = 0; s < starts; ++s) {
    Cell start{};
    // A start in a pocket of one cell has no goal: draw again (bounded, for a grid without any
    // two connected free cells).
    for (int attempt = 0;; ++attempt) {
      if (attempt == 10000) throw Error("bench queries: no two connected free cells found");
      start = {static_cast<int>(rng.below(static_cast<std::uint64_t>(grid.width()))),
               static_cast<int>(rng.below(static_cast<std::uint64_t>(grid.height())))};
      if (grid(start.x, start.y) || !field.compute(start)) continue;
      if (field.reached_count() >= 2) break;
    }
    reached.clear();
    const std::uint32_t s_index = map.index(start);
    for (int y = 0; y < grid.height(); ++y)
      for (int x = 0; x < grid.width(); ++x) {
        const std::uint32_t i = map.index({x, y});
        if (i != s_index && field.reached(i)) reached.push_back(i);
      }
    for (int k = 0; k < goals_per_start; ++k) {
      const std::uint32_t i = reached[rng.below(reached.size())];
      out.push_back({start, map.cell(i), field.cost(i)});
    }
  }
  return out;
}

}  // namespace swarmmap::planning

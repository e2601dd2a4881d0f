#include "eval/map_score.hpp"

#include <fmt/format.h>

#include <cmath>
#include <vector>

#include "core/error.hpp"
#include "world/rasterize.hpp"

namespace swarmmap::eval {

using mapping::CellState;

MapTruth make_map_truth(const world::World& world, double cell_m, Vec2 start_world) {
  return make_map_truth(world, cell_m, std::vector<Vec2>{start_world});
}

namespace {
MapTruth make_truth(const world::World& world, double cell_m, const std::vector<Vec2>& starts_world,
                    const Vec2* anchor) {
  if (starts_world.empty()) throw Error("map scoring: no start to flood-fill from");
  if (!(cell_m > 0) || !std::isfinite(cell_m))
    throw Error(fmt::format("map scoring: cell size must be > 0, got {}", cell_m));
  MapTruth t;
  t.occupied = anchor ? world::rasterize(world, cell_m, *anchor) : world::rasterize(world, cell_m);
  const Grid<std::uint8_t>& occ = t.occupied.occupied;
  const int w = occ.width(), h = occ.height();
  t.reachable = Grid<std::uint8_t>(w, h, 0);
  std::vector<int> stack;
  for (const Vec2& start_world : starts_world) {
    const int sx = static_cast<int>(std::floor((start_world.x - t.occupied.origin.x) / cell_m));
    const int sy = static_cast<int>(std::floor((start_world.y - t.occupied.origin.y) / cell_m));
    if (!occ.in_bounds(sx, sy))
      throw Error(fmt::format("map scoring: start ({}, {}) lies outside the world's raster",
                              start_world.x, start_world.y));
    if (occ(sx, sy))
      throw Error(fmt::format("map scoring: start ({}, {}) lies in an occupied cell", start_world.x,
                              start_world.y));
    if (t.reachable(sx, sy)) continue;  // two starts in one cell, or already reached
    t.reachable(sx, sy) = 1;
    stack.push_back(sy * w + sx);
  }
  while (!stack.empty()) {
    const int i = stack.back();
    stack.pop_back();
    ++t.reachable_cells;
    const int x = i % w, y = i / w;
    const int nx[4] = {x + 1, x - 1, x, x};
    const int ny[4] = {y, y, y + 1, y - 1};
    for (int k = 0; k < 4; ++k) {
      if (!occ.in_bounds(nx[k], ny[k]) || occ(nx[k], ny[k]) || t.reachable(nx[k], ny[k])) continue;
      t.reachable(nx[k], ny[k]) = 1;
      stack.push_back(ny[k] * w + nx[k]);
    }
  }
  t.surface = Grid<std::uint8_t>(w, h, 0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      if (!occ(x, y)) continue;
      bool seen = false;
      for (int dy = -1; dy <= 1 && !seen; ++dy)
        for (int dx = -1; dx <= 1 && !seen; ++dx)
          seen = t.reachable.in_bounds(x + dx, y + dy) && t.reachable(x + dx, y + dy);
      t.surface(x, y) = seen;
      t.surface_cells += seen;
    }
  // Mixed cells: occupied ones that a surface crosses (part obstacle, part floor), found on a
  // raster kSub times finer on the same lattice: some but not all of a cell's kSub^2 sub-cells
  // overlap an obstacle. A bitmap world at its own resolution has none (its cells are exact).
  t.mixed = Grid<std::uint8_t>(w, h, 0);
  const bool exact =
      world.source_grid && std::abs(world.source_grid->resolution_m - cell_m) <= 1e-9 * cell_m;
  if (!exact) {
    constexpr int kSub = 4;
    const world::SourceGrid fine = world::rasterize(world, cell_m / kSub, t.occupied.origin);
    const int ox =
        static_cast<int>(std::lround((fine.origin.x - t.occupied.origin.x) / fine.resolution_m));
    const int oy =
        static_cast<int>(std::lround((fine.origin.y - t.occupied.origin.y) / fine.resolution_m));
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        if (!occ(x, y)) continue;
        int n = 0;
        for (int sy = 0; sy < kSub; ++sy)
          for (int sx = 0; sx < kSub; ++sx) {
            const int fx = x * kSub + sx - ox, fy = y * kSub + sy - oy;
            n += fine.occupied.in_bounds(fx, fy) && fine.occupied(fx, fy) != 0;
          }
        t.mixed(x, y) = n < kSub * kSub ? 2 : 0;  // 2: mixed, not yet known to face a solid
      }
    // Only a face of an obstacle thicker than a cell is lenient: the mixed cell must touch a
    // wholly occupied cell (8-neighbours). A wall thinner than a cell is all mixed cells, and a
    // map that erased it must still count false free.
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        if (t.mixed(x, y) != 2) continue;
        bool solid = false;
        for (int dy = -1; dy <= 1 && !solid; ++dy)
          for (int dx = -1; dx <= 1 && !solid; ++dx)
            solid = occ.in_bounds(x + dx, y + dy) && occ(x + dx, y + dy) &&
                    t.mixed(x + dx, y + dy) == 0;
        t.mixed(x, y) = solid ? 1 : 3;  // 3: mixed but strict, cleared below
        t.mixed_cells += solid;
      }
    for (auto& c : t.mixed.cells()) c = c == 1 ? 1 : 0;
  }
  return t;
}
}  // namespace

MapTruth make_map_truth(const world::World& world, double cell_m,
                        const std::vector<Vec2>& starts_world) {
  return make_truth(world, cell_m, starts_world, nullptr);
}

MapTruth make_map_truth(const world::World& world, double cell_m,
                        const std::vector<Vec2>& starts_world, Vec2 lattice_anchor) {
  return make_truth(world, cell_m, starts_world, &lattice_anchor);
}

CellAgreement compare_cell(const MapTruth& truth, const mapping::CellStateGrid& map,
                           const Pose2& map_to_world, int x, int y) {
  const double c = truth.occupied.resolution_m;
  const Vec2 world_c{truth.occupied.origin.x + (x + 0.5) * c,
                     truth.occupied.origin.y + (y + 0.5) * c};
  const Vec2 p = map_to_world.inverse_transform(world_c);
  const CellState m = map.at(map.geometry.cell_x(p.x), map.geometry.cell_y(p.y));
  if (m == CellState::Unknown) return CellAgreement::Unknown;
  const bool wall = truth.occupied.occupied(x, y) != 0;
  // A cell a surface crosses is both floor and obstacle: either answer is right.
  if (wall && truth.mixed.in_bounds(x, y) && truth.mixed(x, y))
    return m == CellState::Occupied ? CellAgreement::CorrectOccupied : CellAgreement::CorrectFree;
  if (m == CellState::Occupied)
    return wall ? CellAgreement::CorrectOccupied : CellAgreement::FalseOccupied;
  return wall ? CellAgreement::FalseFree : CellAgreement::CorrectFree;
}

MapScore score_map(const MapTruth& truth, const mapping::CellStateGrid& map,
                   const Pose2& map_to_world) {
  MapScore s;
  const Grid<std::uint8_t>& occ = truth.occupied.occupied;
  std::int64_t surface_seen = 0;
  for (int y = 0; y < occ.height(); ++y)
    for (int x = 0; x < occ.width(); ++x) {
      switch (compare_cell(truth, map, map_to_world, x, y)) {
        case CellAgreement::Unknown:
          break;
        case CellAgreement::CorrectFree:
          ++s.known_cells;
          ++s.agreeing_cells;
          if (truth.reachable(x, y)) ++s.explored_cells;
          break;
        case CellAgreement::CorrectOccupied:
          ++s.known_cells;
          ++s.agreeing_cells;
          ++s.map_occupied_cells;
          if (truth.surface(x, y)) ++surface_seen;
          break;
        case CellAgreement::FalseFree:
          ++s.known_cells;
          ++s.false_free_cells;
          break;
        case CellAgreement::FalseOccupied:
          ++s.known_cells;
          ++s.map_occupied_cells;
          ++s.false_occupied_cells;
          break;
      }
    }
  auto ratio = [](std::int64_t a, std::int64_t b) {
    return b > 0 ? static_cast<double>(a) / b : 0.0;
  };
  s.map_accuracy = ratio(s.agreeing_cells, s.known_cells);
  s.occupied_precision = ratio(s.map_occupied_cells - s.false_occupied_cells, s.map_occupied_cells);
  s.occupied_recall = ratio(surface_seen, truth.surface_cells);
  s.explored_fraction = ratio(s.explored_cells, truth.reachable_cells);
  return s;
}

void CoverageTracker::record(double t_s, const MapScore& score) {
  if (!rows_.empty() && t_s < rows_.back().t_s)
    throw Error(fmt::format("coverage '{}': record at t = {} s after t = {} s", name_, t_s,
                            rows_.back().t_s));
  rows_.push_back({t_s, score.explored_fraction, score.map_accuracy, score.false_free_cells,
                   score.known_cells});
  if (!t50_ && score.explored_fraction >= 0.5) t50_ = t_s;
  if (!t90_ && score.explored_fraction >= 0.9) t90_ = t_s;
}

const char* CoverageTracker::csv_header() {
  return "t_s,map,explored_fraction,map_accuracy,false_free_cells,known_cells";
}

std::string CoverageTracker::csv_rows() const {
  std::string out;
  for (const CoverageRow& r : rows_)
    out += fmt::format("{:.3f},{},{:.6f},{:.6f},{},{}\n", r.t_s, name_, r.explored_fraction,
                       r.map_accuracy, r.false_free_cells, r.known_cells);
  return out;
}

nlohmann::json to_json(const MapScore& s, const CoverageTracker& coverage) {
  auto opt = [](const std::optional<double>& v) {
    return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
  };
  return {{"map_accuracy", s.map_accuracy},
          {"map_known_cells", s.known_cells},
          {"occupied_precision", s.occupied_precision},
          {"occupied_recall", s.occupied_recall},
          {"explored_fraction", s.explored_fraction},
          {"false_free_cells", s.false_free_cells},
          {"false_occupied_cells", s.false_occupied_cells},
          {"t50_s", opt(coverage.t50_s())},
          {"t90_s", opt(coverage.t90_s())}};
}

}  // namespace swarmmap::eval

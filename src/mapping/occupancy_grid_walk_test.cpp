// OccupancyGrid::insert (two segments walked side by side, one update per cell per scan)
// against a plain reference: per scan, the set of hit cells and of cells crossed by some segment
// (traverse_cells, one segment at a time), then +hit once on each hit cell and the miss once on
// each crossed cell that was not hit, clamped. Equal cell for cell over many random scans of
// random segment counts (odd and even), lengths, directions and overlaps.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <random>
#include <set>
#include <utility>

#include "mapping/grid_ray.hpp"
#include "mapping/occupancy_grid.hpp"

namespace swarmmap::mapping {
namespace {

TEST(OccupancyGridWalk, InsertEqualsReferenceOverRandomScans) {
  OccupancyGrid grid;
  std::map<std::pair<int, int>, int> ref;  // global cell -> log-odds
  const double inv = 1.0 / grid.cell_m();
  std::mt19937 rng(1216);
  std::uniform_real_distribution<double> pos(-1.5, 1.5), len(0.0, 1.3), ang(-3.2, 3.2);
  std::uniform_int_distribution<int> nseg(0, 9), nhit(0, 4);
  long long updates = 0;
  for (int scan_no = 0; scan_no < 400; ++scan_no) {
    ScanUpdate scan;
    const Vec2 origin{pos(rng), pos(rng)};
    const int n = nseg(rng);
    for (int k = 0; k < n; ++k) {
      // Fans from one origin (as cones are) and some segments from elsewhere.
      const Vec2 from = k % 3 == 2 ? Vec2{pos(rng), pos(rng)} : origin;
      scan.free.push_back({from, from + Vec2::from_angle(ang(rng)) * len(rng)});
    }
    for (int k = nhit(rng); k > 0; --k) scan.hits.push_back({pos(rng), pos(rng)});
    grid.insert(scan);
    std::set<std::pair<int, int>> hit, crossed;
    for (const Vec2& p : scan.hits) hit.insert({grid.cell_index(p.x), grid.cell_index(p.y)});
    for (const auto& sg : scan.free)
      traverse_cells({sg.from.x * inv, sg.from.y * inv}, {sg.to.x * inv, sg.to.y * inv},
                     [&](int i, int j) {
                       crossed.insert({i, j});
                     });
    for (const auto& c : hit)
      ref[c] = std::clamp(ref[c] + grid.hit_log_odds(), int{grid.min_log_odds()},
                          int{grid.max_log_odds()});
    for (const auto& c : crossed) {
      if (hit.count(c)) continue;
      ref[c] = std::clamp(ref[c] + grid.miss_log_odds(), int{grid.min_log_odds()},
                          int{grid.max_log_odds()});
      ++updates;
    }
  }
  EXPECT_GT(updates, 20000);
  // Every cell of the stored window, not only those the reference touched.
  const CellBox w = grid.window();
  int differing = 0;
  for (int y = w.y0; y < w.y1; ++y)
    for (int x = w.x0; x < w.x1; ++x) {
      const auto it = ref.find({x, y});
      differing += grid.log_odds(x, y) != (it == ref.end() ? 0 : it->second);
    }
  EXPECT_EQ(differing, 0);
}

TEST(OccupancyGridWalk, SnapshotEqualsStatePerCell) {
  // Random hits and misses give every state (contested cells too); the snapshot box reaches
  // beyond the stored window on every side.
  OccupancyGrid grid;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> pos(-1.0, 1.0), ang(-3.2, 3.2), len(0.0, 0.8);
  for (int k = 0; k < 300; ++k) {
    ScanUpdate scan;
    const Vec2 o{pos(rng), pos(rng)};
    scan.free.push_back({o, o + Vec2::from_angle(ang(rng)) * len(rng)});
    scan.hits.push_back({pos(rng), pos(rng)});
    grid.insert(scan);
  }
  const CellBox w = grid.window();
  const CellBox box{w.x0 - 5, w.y0 - 3, w.x1 + 4, w.y1 + 6};
  const CellStateGrid snap = grid.snapshot(box);
  int counts[3] = {0, 0, 0};
  for (int y = box.y0; y < box.y1; ++y)
    for (int x = box.x0; x < box.x1; ++x) {
      const CellState st = snap.cells(x - box.x0, y - box.y0);
      ASSERT_EQ(st, grid.state(x, y)) << x << "," << y;
      ++counts[static_cast<int>(st)];
    }
  EXPECT_GT(counts[static_cast<int>(CellState::Free)], 100);
  EXPECT_GT(counts[static_cast<int>(CellState::Occupied)], 100);
  int contested = 0;  // known but neither free nor occupied: read as unknown
  for (int y = w.y0; y < w.y1; ++y)
    for (int x = w.x0; x < w.x1; ++x)
      contested += grid.log_odds(x, y) != 0 && grid.state(x, y) == CellState::Unknown;
  EXPECT_GT(contested, 0);
}

}  // namespace
}  // namespace swarmmap::mapping

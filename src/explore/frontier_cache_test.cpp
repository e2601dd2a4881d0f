// The frontier explorer's cached structures against their from-scratch versions over random map
// updates: the per-cell frontier flag (is_frontier's cache, refreshed where cells changed, on
// map growth and on retirement) equals the rule recomputed from the map cell by cell, and the
// frontiers a warm explorer detects equal those of a fresh explorer on the same map (same cells
// in the same order, sizes, centroids).
#include <gtest/gtest.h>

#include <random>

#include "explore/frontier_explorer.hpp"

namespace swarmmap::explore {
namespace {

using mapping::CellState;

// A map that evolves as a robot's does: discs revealed free with walls, flickering cells, and a
// window that grows by whole cells (to the south-west too, so that cells shift).
class RandomMap {
 public:
  explicit RandomMap(unsigned seed) : rng_(seed) {
    map_.geometry = {{-1.0, -0.5}, 0.05, 40, 30};
    map_.cells = Grid<CellState>(40, 30, CellState::Unknown);
  }
  const mapping::CellStateGrid& map() const { return map_; }
  void step() {
    std::uniform_int_distribution<int> kind(0, 9);
    const int k = kind(rng_);
    if (k == 0) grow();
    const int W = map_.geometry.width, H = map_.geometry.height;
    std::uniform_int_distribution<int> ux(0, W - 1), uy(0, H - 1), ur(1, 7);
    const int cx = ux(rng_), cy = uy(rng_), r = ur(rng_);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int y = std::max(0, cy - r); y <= std::min(H - 1, cy + r); ++y)
      for (int x = std::max(0, cx - r); x <= std::min(W - 1, cx + r); ++x) {
        if ((x - cx) * (x - cx) + (y - cy) * (y - cy) > r * r) continue;
        const double v = u(rng_);
        CellState& c = map_.cells(x, y);
        if (k <= 6)
          c = v < 0.85 ? CellState::Free : (v < 0.95 ? CellState::Occupied : CellState::Unknown);
        else if (v < 0.2)
          c = static_cast<CellState>(static_cast<int>(v * 15) % 3);  // flicker
      }
  }

 private:
  void grow() {
    std::uniform_int_distribution<int> d(0, 6);
    const int l = d(rng_), b = d(rng_), rgt = d(rng_), t = d(rng_);
    const mapping::MapGeometry o = map_.geometry;
    mapping::CellStateGrid n;
    n.geometry = {{o.origin_m.x - l * o.cell_m, o.origin_m.y - b * o.cell_m},
                  o.cell_m,
                  o.width + l + rgt,
                  o.height + b + t};
    n.cells = Grid<CellState>(n.geometry.width, n.geometry.height, CellState::Unknown);
    for (int y = 0; y < o.height; ++y)
      for (int x = 0; x < o.width; ++x) n.cells(x + l, y + b) = map_.cells(x, y);
    map_ = std::move(n);
  }
  std::mt19937 rng_;
  mapping::CellStateGrid map_;
};

void expect_same_frontiers(const std::vector<Frontier>& a, const std::vector<Frontier>& b,
                           int step) {
  ASSERT_EQ(a.size(), b.size()) << "step " << step;
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].cells, b[i].cells) << "step " << step << " frontier " << i;
    EXPECT_EQ(a[i].size_cells, b[i].size_cells);
    EXPECT_EQ(a[i].centroid_m, b[i].centroid_m);
  }
}

TEST(FrontierCache, FlagsAndFrontiersEqualFromScratchOverRandomUpdates) {
  FrontierExplorerConfig c;
  c.min_frontier_length_m = 0.1;
  std::size_t frontiers_seen = 0;
  for (unsigned seed = 1; seed <= 4; ++seed) {
    RandomMap m(seed);
    FrontierExplorer warm(c);
    for (int step = 0; step < 150; ++step) {
      m.step();
      const std::vector<Frontier> got = warm.detect(m.map());
      ASSERT_EQ(warm.frontier_cache_mismatches(), 0) << "seed " << seed << " step " << step;
      FrontierExplorer fresh(c);
      expect_same_frontiers(got, fresh.detect(m.map()), step);
      frontiers_seen += got.size();
    }
    EXPECT_GT(warm.stats().map_shifts, 3);  // growth was exercised
  }
  EXPECT_GT(frontiers_seen, 1000u);
}

TEST(FrontierCache, FlagsStayRightWhileCellsRetire) {
  // Choices (each reads the map) with looks from poses on free cells: retired cells leave the
  // cache as they leave the rule.
  FrontierExplorerConfig c;
  c.min_frontier_length_m = 0.1;
  c.retire_radius_m = 0.4;
  c.retire_looks = 2;
  c.retire_look_spacing_m = 0.05;
  int retired = 0;
  for (unsigned seed = 1; seed <= 4; ++seed) {
    RandomMap m(seed + 100);
    FrontierExplorer ex(c);
    std::mt19937 rng(seed);
    double t = 0.0;
    for (int step = 0; step < 150 && !ex.done(); ++step) {
      m.step();
      const mapping::CellStateGrid& g = m.map();
      // A pose on some free cell (the explorer looks from there).
      std::uniform_int_distribution<int> ux(0, g.geometry.width - 1), uy(0, g.geometry.height - 1);
      Pose2 pose{g.geometry.center(g.geometry.width / 2, g.geometry.height / 2), 0.0};
      for (int k = 0; k < 50; ++k) {
        const int x = ux(rng), y = uy(rng);
        if (g.cells(x, y) == CellState::Free) {
          pose.position = g.geometry.center(x, y);
          break;
        }
      }
      t += 1.0;
      ex.update(g, pose, t);
      ASSERT_EQ(ex.frontier_cache_mismatches(), 0) << "seed " << seed << " step " << step;
    }
    retired += ex.stats().retired_cells;
  }
  EXPECT_GT(retired, 0);
}

}  // namespace
}  // namespace swarmmap::explore

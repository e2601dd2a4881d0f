// The incrementally updated costmap against inflate() of each window afresh, cell by cell, over
// sequences of random map changes: obstacles appearing and vanishing, windows that move and grow
// (the frame must grow: obstacles at its old edge reach into the new cells), a window that
// drops obstacles (they count as free), and the counters showing that little was recomputed.
#include "planning/incremental_costmap.hpp"

#include <gtest/gtest.h>

#include <random>

#include "core/error.hpp"

namespace swarmmap::planning {
namespace {

InflationParams robot_params() {
  InflationParams p;
  p.cell_size_m = 0.025;
  p.inscribed_radius_m = 0.078 + 0.0125;
  p.inflation_radius_m = 0.25;
  p.cost_scaling_factor = 10.0;
  return p;
}

Grid<std::uint8_t> window_of(const Grid<std::uint8_t>& truth, int tx0, int ty0, int x0, int y0,
                             int w, int h) {
  Grid<std::uint8_t> g(w, h, 0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const int u = x0 + x - tx0, v = y0 + y - ty0;
      if (truth.in_bounds(u, v)) g(x, y) = truth(u, v);
    }
  return g;
}

TEST(IncrementalCostmap, EqualsFullInflationAfterRandomUpdatesAndGrowth) {
  const InflationParams p = robot_params();
  IncrementalCostmap inc(p);
  EXPECT_EQ(inc.reach_cells(), 11);  // ceil(0.25 / 0.025) + 1
  // The truth lives on lattice cells [-300, 300)^2; the known window starts small around the
  // origin and grows (by different amounts on each side, as a robot's map does) while cells
  // flip: walls found, phantoms cleared.
  const int tx0 = -300, ty0 = -300;
  Grid<std::uint8_t> truth(600, 600, 0);
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> cell(0, 599), flip(0, 99);
  int x0 = -20, y0 = -15, x1 = 25, y1 = 30;
  for (int step = 0; step < 120; ++step) {
    // Some random changes inside and near the window, and a wall segment now and then.
    for (int k = 0; k < 30; ++k) {
      std::uniform_int_distribution<int> ux(x0 - 5, x1 + 5), uy(y0 - 5, y1 + 5);
      const int u = ux(rng) - tx0, v = uy(rng) - ty0;
      if (truth.in_bounds(u, v)) truth(u, v) = truth(u, v) ? (flip(rng) < 30 ? 0 : 1) : 1;
    }
    if (step % 7 == 0) {
      std::uniform_int_distribution<int> ux(x0, x1 - 1), uy(y0, y1 - 1);
      const int u = ux(rng) - tx0, v = uy(rng) - ty0;
      for (int d = 0; d < 25; ++d)
        if (truth.in_bounds(u + d, v)) truth(u + d, v) = 1;
    }
    // The window grows now and then (on one side, or several), and sometimes moves the other way
    // (a window that no longer holds some obstacles sees free cells there).
    switch (step % 9) {
      case 1:
        x1 += 17;
        break;
      case 3:
        y0 -= 40;
        break;
      case 5:
        x0 -= 70, y1 += 9;
        break;
      case 8:
        x0 += 30;  // shrinks: obstacles west of it drop out
        break;
      default:
        break;
    }
    x0 = std::max(x0, -300), y0 = std::max(y0, -300), x1 = std::min(x1, 300),
    y1 = std::min(y1, 300);
    const Grid<std::uint8_t> occ = window_of(truth, tx0, ty0, x0, y0, x1 - x0, y1 - y0);
    inc.update(x0, y0, occ);
    Grid<std::uint8_t> got;
    inc.window_costs(got);
    const Grid<std::uint8_t> want = inflate(occ, p);
    ASSERT_EQ(got.width(), want.width());
    ASSERT_EQ(got.height(), want.height());
    int differing = 0;
    for (int y = 0; y < want.height(); ++y)
      for (int x = 0; x < want.width(); ++x) differing += got(x, y) != want(x, y);
    ASSERT_EQ(differing, 0) << "step " << step;
  }
  EXPECT_GT(inc.stats().frame_growths, 1);
  EXPECT_GT(inc.stats().changed_cells, 1000);
}

TEST(IncrementalCostmap, ObstacleAtTheFrameEdgeInflatesIntoGrownCells) {
  const InflationParams p = robot_params();
  IncrementalCostmap inc(p);
  Grid<std::uint8_t> small(10, 10, 0);
  inc.update(0, 0, small);
  // The frame: the window grown by the margin, rounded out to whole chunks; its east edge:
  constexpr int K = IncrementalCostmap::kChunk;
  const int east = (10 + IncrementalCostmap::kGrowMargin + K - 1) / K * K;
  // A window up to the frame's east edge, with an obstacle on it: no growth yet.
  Grid<std::uint8_t> edge(east, 10, 0);
  edge(east - 1, 5) = 1;
  inc.update(0, 0, edge);
  EXPECT_EQ(inc.stats().frame_growths, 1);
  // A window past the frame grows it; the new cells east of the obstacle get its costs.
  Grid<std::uint8_t> big(200, 10, 0);
  big(east - 1, 5) = 1;
  big(150, 5) = 1;
  inc.update(0, 0, big);
  EXPECT_EQ(inc.stats().frame_growths, 2);
  Grid<std::uint8_t> got;
  inc.window_costs(got);
  EXPECT_EQ(got, inflate(big, p));
  EXPECT_EQ(got(east - 1, 5), kLethalCost);
  EXPECT_EQ(got(east, 5), kInscribedCost);
  EXPECT_GT(got(east + 4, 5), 0);
}

TEST(IncrementalCostmap, UnchangedOccupancyRecomputesNothing) {
  IncrementalCostmap inc(robot_params());
  Grid<std::uint8_t> occ(100, 80, 0);
  for (int x = 10; x < 90; ++x) occ(x, 40) = 1;
  inc.update(5, 7, occ);
  const auto recomputed = inc.stats().recomputed_cells;
  inc.update(5, 7, occ);
  EXPECT_EQ(inc.stats().recomputed_cells, recomputed);
  // One cell changes: only the chunks within its reach (2 r + 1 cells a side) are redone.
  occ(50, 40) = 0;
  inc.update(5, 7, occ);
  const auto redone = inc.stats().recomputed_cells - recomputed;
  constexpr int K = IncrementalCostmap::kChunk;
  const int span = 2 * inc.reach_cells() + 1;
  const int chunks_per_side = (span - 1 + K - 1) / K + 1;
  EXPECT_GT(redone, 0);
  EXPECT_LE(redone, chunks_per_side * chunks_per_side * K * K);
  Grid<std::uint8_t> got;
  inc.window_costs(got);
  EXPECT_EQ(got, inflate(occ, robot_params()));
}

TEST(IncrementalCostmap, RejectsBadParameters) {
  InflationParams p = robot_params();
  p.inflation_radius_m = 0.01;  // below the inscribed radius
  EXPECT_THROW(IncrementalCostmap{p}, Error);
}

}  // namespace
}  // namespace swarmmap::planning

// inflate_into's bounded transform against the exact one (F&H distance transform, then
// inflation_cost of each cell within reach): equal cell for cell on random grids of many shapes,
// densities and radii, including grids thinner than the reach, empty and full ones, and a reach
// past the bounded transform's limit (the exact path).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "planning/costmap.hpp"
#include "planning/distance_transform.hpp"
#include "planning/random_map.hpp"

namespace swarmmap::planning {
namespace {

// The costmap from the exact transform, as inflate_into computed it before the bounded one.
Grid<std::uint8_t> reference(const Grid<std::uint8_t>& occ, const InflationParams& p) {
  const Grid<double> d2 = squared_distance_to_occupied(occ);
  Grid<std::uint8_t> cost(occ.width(), occ.height(), 0);
  const double far = std::ceil(p.inflation_radius_m / p.cell_size_m) + 1;
  for (std::size_t i = 0; i < cost.size(); ++i)
    if (d2[i] <= far * far) cost[i] = inflation_cost(d2[i], p);
  return cost;
}

int differing(const Grid<std::uint8_t>& a, const Grid<std::uint8_t>& b) {
  EXPECT_EQ(a.width(), b.width());
  EXPECT_EQ(a.height(), b.height());
  int n = 0;
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) n += a[i] != b[i];
  return n;
}

TEST(CostmapBounded, EqualsExactTransformOnRandomGrids) {
  std::mt19937 rng(20261216);
  std::uniform_int_distribution<int> side(1, 90);
  std::uniform_real_distribution<double> density(0.0, 0.2);
  InflationScratch scratch;  // shared across shapes and parameters, as a warm caller keeps it
  Grid<std::uint8_t> cost;
  int nonzero = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const int w = side(rng), h = side(rng);
    const Grid<std::uint8_t> occ =
        random_map(w, h, trial % 10 == 0 ? 0.0 : density(rng), static_cast<unsigned>(trial));
    InflationParams p;
    p.cell_size_m = trial % 3 == 0 ? 0.1 : 0.025;
    p.inscribed_radius_m = 0.0485 + 0.01 * (trial % 4);
    p.inflation_radius_m = p.inscribed_radius_m + 0.05 * (trial % 7);
    p.cost_scaling_factor = 3.0 + trial % 9;
    inflate_into(occ, p, cost, scratch);
    const Grid<std::uint8_t> ref = reference(occ, p);
    ASSERT_EQ(differing(cost, ref), 0) << "trial " << trial << ": " << w << " x " << h;
    for (std::size_t i = 0; i < ref.size(); ++i) nonzero += ref[i] > 0 && ref[i] < kInscribedCost;
  }
  EXPECT_GT(nonzero, 10000);  // the decaying band was exercised, not only lethal cells
}

TEST(CostmapBounded, EmptyFullAndSingleCells) {
  InflationParams p{0.025, 0.07, 0.25, 10.0};
  InflationScratch scratch;
  Grid<std::uint8_t> cost;
  for (const std::uint8_t fill : {std::uint8_t{0}, std::uint8_t{1}}) {
    const Grid<std::uint8_t> occ(40, 3, fill);
    inflate_into(occ, p, cost, scratch);
    EXPECT_EQ(differing(cost, reference(occ, p)), 0);
    EXPECT_EQ(cost(20, 1), fill ? kLethalCost : 0);
  }
  // One obstacle at a corner of a long row: the cost decays along it to 0 at 12 cells.
  Grid<std::uint8_t> row(30, 1, 0);
  row(0, 0) = 1;
  inflate_into(row, p, cost, scratch);
  EXPECT_EQ(differing(cost, reference(row, p)), 0);
  EXPECT_EQ(cost(0, 0), kLethalCost);
  EXPECT_EQ(cost(2, 0), kInscribedCost);  // 0.05 m <= 0.07
  EXPECT_EQ(cost(10, 0), static_cast<int>(std::lround(252 * std::exp(-10 * (0.25 - 0.07)))));
  EXPECT_EQ(cost(11, 0), 0);  // 0.275 m, beyond the inflation radius
}

TEST(CostmapBounded, ReachBeyondTheBoundUsesTheExactTransform) {
  // 2 m of inflation at 1 cm cells: a reach of 201 cells.
  InflationParams p{0.01, 0.05, 2.0, 1.0};
  const Grid<std::uint8_t> occ = random_map(250, 40, 0.002, 7);
  InflationScratch scratch;
  Grid<std::uint8_t> cost;
  inflate_into(occ, p, cost, scratch);
  EXPECT_EQ(differing(cost, reference(occ, p)), 0);
}

}  // namespace
}  // namespace swarmmap::planning

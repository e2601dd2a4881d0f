// GridAxis::index must equal the division it replaces on every input, edges included, and
// edge(i) must be the double origin + i * cell.
#include "sim/grid_axis.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace swarmmap::sim {
namespace {

TEST(GridAxis, IndexEqualsTheDivisionOnRandomAndEdgeCoordinates) {
  std::mt19937_64 gen(7);
  int near_edge = 0;
  // Grids like the ray caster's: odd origins, cells that are not powers of two, up to 4096.
  for (int g = 0; g < 40; ++g) {
    const double origin = std::uniform_real_distribution<double>(-200, 50)(gen);
    const double cell = std::uniform_real_distribution<double>(0.01, 3)(gen);
    const int n = std::uniform_int_distribution<int>(1, 4096)(gen);
    const GridAxis a(origin, cell, n);
    std::uniform_real_distribution<double> in(origin - 2 * cell, origin + (n + 2) * cell);
    std::uniform_int_distribution<int> cell_no(0, n);
    for (int k = 0; k < 20000; ++k) {
      double x = in(gen);
      if (k % 2) {
        // On an edge, or a few units in the last place either side of it.
        x = origin + cell_no(gen) * cell;
        const int ulps = std::uniform_int_distribution<int>(-4, 4)(gen);
        for (int u = 0; u < std::abs(ulps); ++u)
          x = std::nextafter(x, ulps > 0 ? 1e300 : -1e300);
        ++near_edge;
      }
      const int exact = static_cast<int>(std::clamp((x - origin) / cell, 0.0, n - 1.0));
      ASSERT_EQ(a.index(x), exact) << "origin " << origin << " cell " << cell << " n " << n
                                   << " x " << x;
      ASSERT_EQ(a.index_exact(x), exact);
    }
    for (int i = 0; i <= n; ++i) ASSERT_EQ(a.edge(i), origin + i * cell);
  }
  EXPECT_EQ(near_edge, 40 * 10000);
}

TEST(GridAxis, OutsideTheGridClampsLikeTheDivision) {
  const GridAxis a(-1.25, 0.25, 16);
  EXPECT_EQ(a.index(-1e9), 0);
  EXPECT_EQ(a.index(1e9), 15);
  EXPECT_EQ(a.index(-1.25), 0);
  EXPECT_EQ(a.index(2.75), 15);  // the far corner is in the last cell
  EXPECT_EQ(a.index(-1.0), 1);   // an edge belongs to the cell above it
  EXPECT_EQ(a.index(0.1), 5);
  EXPECT_EQ(a.index(std::numeric_limits<double>::infinity()), 15);
  EXPECT_EQ(a.index(-std::numeric_limits<double>::infinity()), 0);
}

}  // namespace
}  // namespace swarmmap::sim

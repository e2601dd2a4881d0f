#include "mapping/grid_ray.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <utility>
#include <vector>

#include "core/rng.hpp"

namespace swarmmap::mapping {
namespace {

using Cells = std::vector<std::pair<int, int>>;

Cells walk(Vec2 a, Vec2 b) {
  Cells c;
  traverse_cells(a, b, [&](int i, int j) { c.emplace_back(i, j); });
  return c;
}

// Hand computation: from (0.5, 0.5) to (3.5, 2.2) the line crosses x = 1 at y = 0.78, y = 1 at
// x = 1.38, x = 2 at y = 1.35, x = 3 at y = 1.92 and y = 2 at x = 3.15.
TEST(GridRay, ExactCellsOfAShallowRayByHand) {
  const Cells expect{{0, 0}, {1, 0}, {1, 1}, {2, 1}, {3, 1}, {3, 2}};
  EXPECT_EQ(walk({0.5, 0.5}, {3.5, 2.2}), expect);
}

// From (2.5, 0.5) to (-1.5, -0.7): x = 2, 1 at t = 0.125, 0.375; y = 0 at t = 0.417; x = 0, -1
// at t = 0.625, 0.875. Negative cells use floor: x in [-1, 0) is cell -1.
TEST(GridRay, ExactCellsOfARayIntoNegativeCellsByHand) {
  const Cells expect{{2, 0}, {1, 0}, {0, 0}, {0, -1}, {-1, -1}, {-2, -1}};
  EXPECT_EQ(walk({2.5, 0.5}, {-1.5, -0.7}), expect);
}

TEST(GridRay, AxisAlignedAndZeroLengthRays) {
  EXPECT_EQ(walk({0.5, 0.5}, {0.5, 3.9}), (Cells{{0, 0}, {0, 1}, {0, 2}, {0, 3}}));
  EXPECT_EQ(walk({3.2, 7.5}, {0.1, 7.5}), (Cells{{3, 7}, {2, 7}, {1, 7}, {0, 7}}));
  EXPECT_EQ(walk({1.25, 1.75}, {1.75, 1.25}), (Cells{{1, 1}}));
}

// A segment meets the square [i, i+1) x [j, j+1) with positive length (Liang-Barsky clipping).
bool crosses(Vec2 a, Vec2 b, int i, int j) {
  double t0 = 0, t1 = 1;
  const double d[2] = {b.x - a.x, b.y - a.y}, p[2] = {a.x, a.y};
  const double lo[2] = {double(i), double(j)};
  for (int k = 0; k < 2; ++k) {
    if (d[k] == 0) {
      if (p[k] < lo[k] || p[k] >= lo[k] + 1) return false;
      continue;
    }
    double ta = (lo[k] - p[k]) / d[k], tb = (lo[k] + 1 - p[k]) / d[k];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  return t1 - t0 > -1e-4;  // the walk rounds the ends to 1/65536 of a cell
}

// Random segments: the walk has |di| + |dj| + 1 cells, each a 4-neighbour of the one before, each
// crossed by the segment, and every cell of 2,000 points sampled along the segment is in it.
TEST(GridRay, RandomSegmentsVisitExactlyTheCellsTheyCross) {
  Rng rng(11);
  for (int n = 0; n < 500; ++n) {
    const Vec2 a{rng.uniform(-20, 20), rng.uniform(-20, 20)};
    const Vec2 b{rng.uniform(-20, 20), rng.uniform(-20, 20)};
    const Cells c = walk(a, b);
    const int di = std::abs(int(std::floor(b.x)) - int(std::floor(a.x)));
    const int dj = std::abs(int(std::floor(b.y)) - int(std::floor(a.y)));
    ASSERT_EQ(static_cast<int>(c.size()), di + dj + 1);
    EXPECT_EQ(c.front(), std::make_pair(int(std::floor(a.x)), int(std::floor(a.y))));
    EXPECT_EQ(c.back(), std::make_pair(int(std::floor(b.x)), int(std::floor(b.y))));
    for (std::size_t k = 0; k < c.size(); ++k) {
      EXPECT_TRUE(crosses(a, b, c[k].first, c[k].second)) << n << " cell " << k;
      if (k > 0) {
        EXPECT_EQ(std::abs(c[k].first - c[k - 1].first) + std::abs(c[k].second - c[k - 1].second),
                  1);
      }
    }
    const std::set<std::pair<int, int>> visited(c.begin(), c.end());
    for (int s = 1; s < 2000; ++s) {
      const Vec2 p = a + (b - a) * (s / 2000.0);
      EXPECT_TRUE(visited.count({int(std::floor(p.x)), int(std::floor(p.y))})) << n << " " << s;
    }
  }
}

// traverse_cells_until visits the cells of traverse_cells in the same order and stops at the
// first for which the visitor says so: 200 random segments, stopped at their k-th cell.
TEST(GridRay, TraverseUntilStopsAtTheFirstCellAskedAndVisitsTheSameCellsBefore) {
  Rng rng(3);
  for (int n = 0; n < 200; ++n) {
    const Vec2 a{rng.uniform(-20, 20), rng.uniform(-20, 20)};
    const Vec2 b{rng.uniform(-20, 20), rng.uniform(-20, 20)};
    std::vector<std::pair<int, int>> all, until;
    traverse_cells(a, b, [&](int i, int j) { all.emplace_back(i, j); });
    const std::size_t k = static_cast<std::size_t>(rng.below(all.size() + 1));  // k = size: none
    const bool stopped = traverse_cells_until(a, b, [&](int i, int j) {
      until.emplace_back(i, j);
      return until.size() == k + 1;
    });
    EXPECT_EQ(stopped, k < all.size());
    const std::vector<std::pair<int, int>> expect(all.begin(),
                                                  all.begin() + std::min(k + 1, all.size()));
    EXPECT_EQ(until, expect);
  }
}

}  // namespace
}  // namespace swarmmap::mapping

#include "core/rng.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace swarmmap {
namespace {

TEST(Rng, SameSeedSameStream) {
  Rng a = Rng::stream(42, "robot/0/ds_0"), b = Rng::stream(42, "robot/0/ds_0");
  for (int i = 0; i < 100; ++i) EXPECT_EQ(a.next_u64(), b.next_u64());
  Rng c = Rng::stream(42, "robot/0/ds_1");
  EXPECT_NE(Rng::stream(42, "robot/0/ds_0").next_u64(), c.next_u64());
}

TEST(Rng, NormalMomentsWithinStatisticalBounds) {
  Rng r(7);
  const int n = 200000;
  double s = 0, s2 = 0;
  for (int i = 0; i < n; ++i) {
    const double x = r.normal();
    s += x;
    s2 += x * x;
  }
  const double mean = s / n, var = s2 / n - mean * mean;
  // 5-sigma bounds: sd(mean) = 1/sqrt(n) = 0.00224; sd(var) ~ sqrt(2/n) = 0.00316.
  EXPECT_NEAR(mean, 0.0, 5 * 0.00224);
  EXPECT_NEAR(var, 1.0, 5 * 0.00316);
}

TEST(Rng, BelowIsInRangeAndUniform) {
  Rng r(3);
  int counts[6] = {};
  for (int i = 0; i < 60000; ++i) {
    const auto v = r.below(6);
    ASSERT_LT(v, 6u);
    ++counts[v];
  }
  for (int c : counts) EXPECT_NEAR(c, 10000, 500);  // ~5 sigma
}

}  // namespace
}  // namespace swarmmap

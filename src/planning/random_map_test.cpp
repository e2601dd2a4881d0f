#include "planning/random_map.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"

namespace swarmmap::planning {
namespace {

TEST(RandomMap, DeterministicBySeedWithTheRequestedDensity) {
  const auto a = random_map(100, 80, 0.2, 11), b = random_map(100, 80, 0.2, 11);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, random_map(100, 80, 0.2, 12));
  int blocked = 0;
  for (std::size_t i = 0; i < a.size(); ++i) blocked += a[i];
  // 8000 Bernoulli(0.2) cells: mean 1600, sd 35.8; 5 sd either side.
  EXPECT_NEAR(blocked, 1600, 180);
  const auto empty = random_map(20, 20, 0.0, 1), full = random_map(20, 20, 1.0, 1);
  for (std::size_t i = 0; i < empty.size(); ++i) {
    EXPECT_EQ(empty[i], 0);
    EXPECT_EQ(full[i], 1);
  }
  EXPECT_THROW(random_map(0, 5, 0.1, 1), Error);
  EXPECT_THROW(random_map(5, 5, 1.5, 1), Error);
}

}  // namespace
}  // namespace swarmmap::planning

#include "sim/lookup_table.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace swarmmap::sim {
namespace {

// The example table of the Webots manual (thesis figure 28).
const std::vector<LookupRow> kWebotsExample = {
    {0.0, 1000, 0}, {0.1, 1000, 0.1}, {0.2, 400, 0.1}, {0.3, 50, 0.1}, {0.37, 30, 0}};

TEST(LookupTable, InterpolatesValueAndNoiseLinearly) {
  EXPECT_DOUBLE_EQ(lookup_value(kWebotsExample, 0.15), 700.0);
  EXPECT_DOUBLE_EQ(lookup_value(kWebotsExample, 0.25), 225.0);
  EXPECT_NEAR(lookup_value(kWebotsExample, 0.335), 40.0, 1e-9);
  EXPECT_DOUBLE_EQ(lookup_noise(kWebotsExample, 0.05), 0.05);
  EXPECT_NEAR(lookup_noise(kWebotsExample, 0.335), 0.05, 1e-12);
}

TEST(LookupTable, ClampsBeyondFirstAndLastRows) {
  const std::vector<LookupRow> t = {{0.02, 2, 0.01}, {2.0, 200, 0.03}};
  EXPECT_DOUBLE_EQ(lookup_value(t, 0.0), 2.0);
  EXPECT_DOUBLE_EQ(lookup_value(t, 5.0), 200.0);
  EXPECT_DOUBLE_EQ(lookup_noise(t, 0.0), 0.01);
  EXPECT_DOUBLE_EQ(lookup_noise(t, 5.0), 0.03);
}

TEST(LookupTable, ThesisTableIsCentimetres) {
  const std::vector<LookupRow> t = {{0, 0, 0}, {2, 200, 0}};
  EXPECT_DOUBLE_EQ(lookup_value(t, 0.6867), 68.67);
  EXPECT_DOUBLE_EQ(*lookup_distance(t, 68.67), 0.6867);
}

TEST(LookupTable, InverseFindsTheFirstMonotonicSegment) {
  // Decreasing table: 700 lies in the segment 0.1-0.2 (1000 -> 400).
  EXPECT_NEAR(*lookup_distance(kWebotsExample, 700), 0.15, 1e-12);
  EXPECT_NEAR(*lookup_distance(kWebotsExample, 40), 0.335, 1e-12);
  // 1000 is on the flat first segment: its first distance.
  EXPECT_DOUBLE_EQ(*lookup_distance(kWebotsExample, 1000), 0.0);
  // Out of range values clamp to the row with the nearest value.
  EXPECT_DOUBLE_EQ(*lookup_distance(kWebotsExample, 5), 0.37);
  EXPECT_DOUBLE_EQ(*lookup_distance(kWebotsExample, 2000), 0.0);
  EXPECT_FALSE(lookup_distance({}, 1.0).has_value());
}

TEST(LookupTable, InverseRoundTripsOnEveryMonotonicSegment) {
  // From 0.11 m: at 0.1 m and below the value 1000 is ambiguous (flat first segment).
  for (int cm = 11; cm <= 37; ++cm) {
    const double d = cm / 100.0;
    const double v = lookup_value(kWebotsExample, d);
    EXPECT_NEAR(*lookup_distance(kWebotsExample, v), d, 1e-9) << "d = " << d;
  }
}

}  // namespace
}  // namespace swarmmap::sim

// to_chars_fixed6 (core/fixed_decimal.hpp) against std::to_chars itself: exact values, ties,
// signs, the fast path's edges and millions of random doubles of the magnitudes a run writes.
#include "core/fixed_decimal.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

#include "core/rng.hpp"

namespace swarmmap {
namespace {

std::string fast(double v) {
  char buf[400];
  return {buf, to_chars_fixed6(buf, buf + sizeof buf, v)};
}
std::string reference(double v) {
  char buf[400];
  return {buf, std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, 6).ptr};
}

TEST(FixedDecimal, WritesKnownValues) {
  EXPECT_EQ(fast(0.0), "0.000000");
  EXPECT_EQ(fast(-0.0), "-0.000000");
  EXPECT_EQ(fast(1.5), "1.500000");
  EXPECT_EQ(fast(-2.318670), "-2.318670");
  EXPECT_EQ(fast(3599.97), "3599.970000");
  EXPECT_EQ(fast(-1e-9), "-0.000000");
  EXPECT_EQ(fast(1e-300), "0.000000");
  EXPECT_EQ(fast(5e-7), "0.000000");    // the double 5e-7 is a little below half a millionth
  EXPECT_EQ(fast(1.5e-6), "0.000002");  // 1.5e-6 is a little above
}

TEST(FixedDecimal, TiesGoToEvenOnTheExactValue) {
  // 1/128 = 0.0078125 exactly: half-way between 0.007812 and 0.007813.
  EXPECT_EQ(fast(1.0 / 128), "0.007812");
  EXPECT_EQ(fast(3.0 / 128), "0.023438");  // 0.0234375
  EXPECT_EQ(fast(-5.0 / 128), "-0.039062");
  for (int k = 7; k <= 30; ++k)
    for (std::int64_t j = 1; j < 4000; j += 2) {
      const double v = std::ldexp(static_cast<double>(j), -k);
      ASSERT_EQ(fast(v), reference(v)) << j << " / 2^" << k;
      ASSERT_EQ(fast(-v), reference(-v)) << "-" << j << " / 2^" << k;
    }
}

TEST(FixedDecimal, MatchesToCharsAtTheEdgesAndOutsideTheFastPath) {
  const double inf = std::numeric_limits<double>::infinity();
  for (double v :
       {1e9, -1e9, std::nextafter(1e9, 0.0), std::nextafter(-1e9, 0.0), 999999999.9999995, 4.9e-324,
        -4.9e-324, std::numeric_limits<double>::min(), 1e300, -1e300, inf, -inf,
        std::numeric_limits<double>::quiet_NaN(), 0.0000005, 0.0000015, 0.0000025, 123456.0000005})
    EXPECT_EQ(fast(v), reference(v)) << reference(v);
}

TEST(FixedDecimal, MatchesToCharsOnRandomDoubles) {
  Rng rng = Rng::stream(1, "fixed_decimal_test");
  for (int i = 0; i < 2'000'000; ++i) {
    // Magnitudes 1e-8 .. 1e9 on a log scale, and raw bit patterns below 1e9 in magnitude.
    double v = std::pow(10.0, rng.uniform(-8.0, 9.0)) * (rng.uniform() < 0.5 ? -1 : 1);
    if (i % 4 == 3) {
      v = std::bit_cast<double>(rng.next_u64());
      if (!(std::abs(v) < 2e9)) v = std::fmod(v, 2e9);
      if (std::isnan(v)) v = 0.5;
    }
    ASSERT_EQ(fast(v), reference(v)) << reference(v);
  }
}

}  // namespace
}  // namespace swarmmap

// DiscSpans against a direct count of the cells of a disc (the per-row square root it replaces).
#include "explore/disc_spans.hpp"

#include <gtest/gtest.h>

#include <random>

namespace swarmmap::explore {
namespace {

TEST(DiscSpans, CountsEqualTheDirectCountAtEveryPlaceAndRadius) {
  const int W = 37, H = 29;
  std::mt19937 rng(3);
  Grid<std::uint8_t> cells(W, H, 0);
  for (std::size_t i = 0; i < cells.size(); ++i) cells[i] = rng() % 3 == 0;
  Grid<std::int32_t> prefix(W + 1, H, 0);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) prefix(x + 1, y) = prefix(x, y) + cells(x, y);
  DiscSpans spans;
  for (const double rc : {0.0, 1.0, 2.5, 7.3, 12.0, 40.0})
    for (int cy = -3; cy < H + 3; cy += 2)
      for (int cx = -3; cx < W + 3; cx += 3) {
        int want = 0;
        for (int y = 0; y < H; ++y)
          for (int x = 0; x < W; ++x) {
            const int dy = y - cy, dx = x - cx;
            if (std::abs(dy) > static_cast<int>(std::floor(rc))) continue;
            const int hw =
                static_cast<int>(std::floor(std::sqrt(std::max(0.0, rc * rc - dy * dy))));
            if (std::abs(dx) <= hw) want += cells(x, y);
          }
        ASSERT_EQ(spans.count(prefix, cx, cy, rc), want) << rc << " " << cx << "," << cy;
      }
  // A radius of 7.3 cells: 2 * 7 + 1 rows, the middle one 15 cells wide.
  const std::vector<int>& hw = spans.half_widths(7.3);
  ASSERT_EQ(hw.size(), 15u);
  EXPECT_EQ(hw[7], 7);
  EXPECT_EQ(hw[0], static_cast<int>(std::floor(std::sqrt(7.3 * 7.3 - 49))));
}

}  // namespace
}  // namespace swarmmap::explore

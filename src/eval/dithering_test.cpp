// Issue 14 item 14: the dithering definition (eval/dithering.hpp) on hand-made node series.
#include "eval/dithering.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"

namespace swarmmap::eval {
namespace {

TEST(Dithering, SixNodesInOnePlaceStartAnEpisodeAndTheFirstNodeOutsideEndsIt) {
  DitheringDetector d;  // 6 nodes within 0.05 m
  // Nodes every 8 s at (1, 2), wobbling by up to 4.9 cm.
  const Vec2 at{1.0, 2.0};
  const Vec2 wobble[] = {{0, 0}, {0.03, 0}, {0, -0.049}, {0.02, 0.02}, {-0.035, 0.035}};
  for (int i = 0; i < 5; ++i) {
    EXPECT_FALSE(d.node(10.0 + 8 * i, at + wobble[i])) << i;
    EXPECT_EQ(d.dithering_s(), 0.0);
  }
  const auto start = d.node(50.0, at);  // the sixth
  ASSERT_TRUE(start);
  EXPECT_EQ(start->kind, DitheringChange::Kind::Started);
  EXPECT_EQ(start->nodes, 6);
  EXPECT_EQ(start->start_s, 10.0);
  EXPECT_EQ(start->where.x, 1.0);
  EXPECT_DOUBLE_EQ(d.dithering_s(), 40.0);
  EXPECT_FALSE(d.node(58.0, at));
  EXPECT_DOUBLE_EQ(d.dithering_s(), 48.0);  // open: up to its last node
  EXPECT_EQ(d.episodes(), 1);
  const auto end = d.node(70.0, at + Vec2{0.051, 0});  // outside the disc
  ASSERT_TRUE(end);
  EXPECT_EQ(end->kind, DitheringChange::Kind::Ended);
  EXPECT_EQ(end->nodes, 7);
  EXPECT_EQ(end->last_s, 58.0);
  EXPECT_DOUBLE_EQ(d.dithering_s(), 48.0);  // the node that left does not count
  EXPECT_EQ(d.episodes(), 1);
  EXPECT_FALSE(d.open());
}

TEST(Dithering, FiveNodesInOnePlaceOrNodesMovingOnAreNotDithering) {
  DitheringDetector d;
  for (int i = 0; i < 5; ++i) EXPECT_FALSE(d.node(i, {0, 0}));
  EXPECT_FALSE(d.node(5, {0.2, 0}));  // five, then away: no episode to end
  // Short segments of 3 cm each: every node is within 5 cm of the one before, but the robot
  // moves on, so no run of six stays within 5 cm of its first.
  for (int i = 1; i < 40; ++i) EXPECT_FALSE(d.node(5 + i, {0.2 + 0.03 * i, 0})) << i;
  EXPECT_EQ(d.dithering_s(), 0.0);
  EXPECT_EQ(d.episodes(), 0);
}

TEST(Dithering, BadFiguresAreErrors) {
  EXPECT_THROW(DitheringDetector({1, 0.05}), Error);
  EXPECT_THROW(DitheringDetector({6, 0.0}), Error);
}

}  // namespace
}  // namespace swarmmap::eval

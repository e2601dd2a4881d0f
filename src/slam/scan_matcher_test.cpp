// Scan matching on a synthetic scan of a synthetic room: the searches and the refinement
// recover a known pose offset; branch and bound finds the exhaustive search's optimum.
#include "slam/scan_matcher.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <vector>

#include "slam/synthetic_room.hpp"

namespace swarmmap::slam {
namespace {

using synthetic::Segment;

// An 8 m x 6 m room with an L-shaped inner wall and a pillar: no symmetry a match could slip on.
std::vector<Segment> room() {
  std::vector<Segment> w{{{2, 4}, {5, 4}}, {{5, 4}, {5, 2.5}}, {{1, 1}, {1.5, 2}}};
  synthetic::add_box(w, {0, 0}, {8, 6});
  synthetic::add_box(w, {6, 1}, {6.4, 1.4});
  return w;
}

// 360 beams over 360 degrees from pose, returns in the scan frame.
std::vector<Vec2> scan_from(const Pose2& pose) {
  std::vector<Vec2> pts;
  for (int i = 0; i < 360; ++i) {
    const double b = deg2rad(i);
    const double r = synthetic::cast(room(), pose, b, 1e9);
    if (r < 20) pts.push_back(Vec2::from_angle(b) * r);
  }
  return pts;
}

LikelihoodGrid room_grid() {
  LikelihoodGrid g(0.05, 0.05);
  for (const auto& s : room()) {
    const int n = static_cast<int>(std::ceil((s.b - s.a).norm() / 0.01));
    for (int i = 0; i <= n; ++i) g.add_return(s.a + (s.b - s.a) * (double(i) / n));
  }
  return g;
}

TEST(ScanMatcher, AngularStepMovesTheFarthestReturnByOneCell) {
  const double step = angular_step(0.05, 10.0);
  EXPECT_NEAR(2 * 10.0 * std::sin(step / 2), 0.05, 1e-9);
}

TEST(ScanMatcher, CorrelativeAndRefinementRecoverAKnownOffset) {
  const LikelihoodGrid grid = room_grid();
  const Pose2 truth(3.3, 2.1, 0.4);
  const auto pts = scan_from(truth);
  ASSERT_GT(pts.size(), 300u);
  const Pose2 guess(truth.x() - 0.22, truth.y() + 0.17, truth.yaw + deg2rad(6));
  EXPECT_LT(score_at(grid, pts, guess), 0.3);

  const MatchResult m = match_correlative(grid, pts, guess, {0.3, deg2rad(10)});
  ASSERT_TRUE(m.found);
  EXPECT_LT((m.pose.position - truth.position).norm(), 0.05);  // within a cell
  EXPECT_LT(std::abs(angle_diff(m.pose.yaw, truth.yaw)), deg2rad(0.5));
  EXPECT_GT(m.score, 0.8);

  const RefineResult r = refine(grid, pts, m.pose);
  EXPECT_LT((r.pose.position - truth.position).norm(), 0.01);
  EXPECT_LT(std::abs(angle_diff(r.pose.yaw, truth.yaw)), deg2rad(0.2));
  EXPECT_GE(r.score, 0.85);  // bilinear between cell centres flattens the ridge a little
}

TEST(ScanMatcher, BranchAndBoundFindsTheExhaustiveOptimumOverAWideWindow) {
  const LikelihoodGrid grid = room_grid();
  const PrecomputedGrids pyramid(grid, 5);
  const Pose2 truth(6.8, 4.6, -2.5);
  const auto pts = scan_from(truth);
  const Pose2 guess(truth.x() + 0.9, truth.y() - 0.7, truth.yaw - deg2rad(12));
  const SearchWindow w{1.2, deg2rad(15)};
  const MatchResult bb = match_branch_and_bound(pyramid, pts, guess, w, 0.5);
  const MatchResult ex = match_correlative(grid, pts, guess, w);
  ASSERT_TRUE(bb.found);
  EXPECT_NEAR(bb.score, ex.score, 1e-12);
  EXPECT_LT((bb.pose.position - truth.position).norm(), 0.05);
  EXPECT_LT(std::abs(angle_diff(bb.pose.yaw, truth.yaw)), deg2rad(0.5));
  // Above every reachable score: nothing is found.
  EXPECT_FALSE(match_branch_and_bound(pyramid, pts, guess, w, 0.999).found);
}

TEST(ScanMatcher, PyramidBoundsNeverUnderestimate) {
  const LikelihoodGrid grid = room_grid();
  const PrecomputedGrids p(grid, 4);
  for (int y = -7; y < grid.height(); y += 3)
    for (int x = -7; x < grid.width(); x += 3)
      for (int l = 0; l < 4; ++l) {
        int m = 0;
        for (int yy = y; yy < y + (1 << l); ++yy)
          for (int xx = x; xx < x + (1 << l); ++xx)
            if (grid.cells().in_bounds(xx, yy)) m = std::max<int>(m, grid.cells()(xx, yy));
        ASSERT_EQ(p.at(l, x, y), m) << x << "," << y << " level " << l;
      }
}

}  // namespace
}  // namespace swarmmap::slam

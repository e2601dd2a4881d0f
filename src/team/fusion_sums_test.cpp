#include "team/fusion_sums.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "core/rng.hpp"
#include "team/fusion.hpp"

namespace swarmmap::team {
namespace {

using mapping::CellBox;
using mapping::GridInFrame;
using mapping::OccupancyGrid;
using mapping::ScanUpdate;

// `beams` random beams of up to 1.5 m from random points of a 3 x 3 m square into the grid.
void add_beams(OccupancyGrid& g, Rng& rng, int beams) {
  ScanUpdate s;
  for (int i = 0; i < beams; ++i) {
    const Vec2 from{rng.uniform(0.0, 3.0), rng.uniform(0.0, 3.0)};
    const Vec2 to = from + Vec2{rng.uniform(-1.5, 1.5), rng.uniform(-1.5, 1.5)};
    s.free.push_back({from, to});
    s.hits.push_back(to);
  }
  g.insert(s);
}

// Every cell of the sums' box and one cell around it against fuse_log_odds from scratch.
int differing(const FusionSums& sums, const std::vector<GridInFrame>& grids) {
  const OccupancyGrid f = fuse_log_odds(grids, {});
  const CellBox b = sums.box().united(f.window());
  int n = 0;
  for (int y = b.y0 - 1; y < b.y1 + 1; ++y)
    for (int x = b.x0 - 1; x < b.x1 + 1; ++x) n += sums.log_odds(x, y) != f.log_odds(x, y);
  return n;
}

// Three robots, two rotated and off the lattice: after every round of new readings
// (some robots only, some rounds none) the kept sums are fuse_log_odds over the same grids, and
// a round that changed nothing resamples nothing.
TEST(FusionSums, KeptSumsAreTheFusionFromScratchRoundAfterRound) {
  Rng rng(5);
  std::vector<OccupancyGrid> g(3);
  // Robot 0's first reading spans the square; the others' windows (so the fusion box) grow
  // with their readings, and the sums are kept through that.
  {
    ScanUpdate s;
    s.free.push_back({{-1.6, -1.6}, {4.6, 4.6}});
    s.free.push_back({{-1.6, 4.6}, {4.6, -1.6}});
    g[0].insert(s);
  }
  const std::vector<Pose2> frames{Pose2{}, Pose2{{0.41, -0.27}, 0.3}, Pose2{{-0.5, 0.6}, -1.2}};
  const std::vector<int> ids{0, 3, 7};
  auto in = [&] {
    std::vector<GridInFrame> v;
    for (std::size_t i = 0; i < g.size(); ++i) v.push_back({&g[i], g[i].window(), frames[i]});
    return v;
  };
  FusionSums sums;
  sums.update(in(), ids, {});
  EXPECT_TRUE(sums.full());
  EXPECT_EQ(differing(sums, in()), 0);
  int incremental = 0;
  for (int round = 0; round < 20; ++round) {
    for (std::size_t i = 0; i < g.size(); ++i)
      if ((round + static_cast<int>(i)) % 3 != 0) add_beams(g[i], rng, 3);
    const CellBox touched = sums.update(in(), ids, {});
    incremental += !sums.full();
    EXPECT_EQ(differing(sums, in()), 0) << "round " << round;
    if (!sums.full()) {
      EXPECT_FALSE(touched.empty());
    }
  }
  EXPECT_GT(incremental, 10);
  const CellBox none = sums.update(in(), ids, {});
  EXPECT_FALSE(sums.full());
  EXPECT_TRUE(none.empty());
  // Another frame for one robot (an alignment moved it): from scratch, and still the same.
  std::vector<GridInFrame> moved = in();
  moved[1].to_common = Pose2{{0.45, -0.27}, 0.3};
  sums.update(moved, ids, {});
  EXPECT_TRUE(sums.full());
  EXPECT_EQ(differing(sums, moved), 0);
  // One robot fewer (dropped): from scratch too.
  moved.pop_back();
  sums.update(moved, {0, 3}, {});
  EXPECT_TRUE(sums.full());
  EXPECT_EQ(differing(sums, moved), 0);
}

TEST(FusionSums, IdsMustMatchTheGrids) {
  OccupancyGrid a;
  FusionSums sums;
  EXPECT_THROW(sums.update({{&a, a.window(), Pose2{}}}, {}, {}), Error);
}

}  // namespace
}  // namespace swarmmap::team

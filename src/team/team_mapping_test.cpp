// The team map layer over DSCT (team/team_mapping.hpp): members' grids reach the master, the
// fused grid reaches the members, and a new master keeps the fused map when the old one dies.
#include "team/team_mapping.hpp"

#include <gtest/gtest.h>

#include "team/grid_compare_test_util.hpp"

#include <memory>

#include "core/rng.hpp"
#include "mapping/grid_merge.hpp"
#include "team/fusion.hpp"
#include "team/loopback_network.hpp"

namespace swarmmap::team {
namespace {

using mapping::OccupancyGrid;

// Three robots 1.5 m apart along x (known start offsets), each mapping a fan of 20 beams of
// 0.8 m in its own frame, over a lossless loopback network, 0.1 s steps.
struct Team {
  static constexpr int kRobots = 3;
  LoopbackNetwork net{kRobots, Rng(3)};
  std::vector<Vec2> offsets{{0.0, 0.0}, {1.5, 0.0}, {3.0, 0.0}};
  std::vector<OccupancyGrid> grids;
  std::vector<std::unique_ptr<TeamMapping>> robots;
  std::vector<bool> alive = std::vector<bool>(kRobots, true);
  double t = 0.0;

  Team() {
    for (int i = 0; i < kRobots; ++i) {
      grids.emplace_back();
      mapping::ScanUpdate s;
      for (int k = 0; k < 20; ++k) {
        const Vec2 to{0.8, -0.5 + 0.05 * k};
        s.free.push_back({{0.0, 0.0}, to});
        s.hits.push_back(to);
      }
      grids.back().insert(s);
      robots.push_back(
          std::make_unique<TeamMapping>(net.endpoint(i), i, offsets, TeamMappingConfig{}, 0.0));
    }
  }
  void run_until(double end_s) {
    while (t < end_s - 1e-9) {
      t += 0.1;
      net.advance(t);
      for (int i = 0; i < kRobots; ++i)
        if (alive[i]) robots[i]->step(t, grids[i]);
    }
  }
  void kill(int i) {
    alive[i] = false;
    net.set_alive(i, false);
  }
};

TEST(TeamMapping, MembersGridsAreFusedAndTheFusedGridReachesEveryMember) {
  Team team;
  team.run_until(10.0);
  ASSERT_EQ(team.robots[0]->node().role(), Role::Master);
  const OccupancyGrid* fused = team.robots[0]->fused();
  ASSERT_NE(fused, nullptr);
  // What the master holds is exactly the fusion of the three grids at their start offsets.
  std::vector<mapping::GridInFrame> all;
  for (int i = 0; i < Team::kRobots; ++i)
    all.push_back(
        {&team.grids[i], team.grids[i].window(), Pose2(team.offsets[i].x, team.offsets[i].y, 0.0)});
  const OccupancyGrid expected = fuse_log_odds(all, {});
  EXPECT_EQ(differing_cells(*fused, expected), 0);
  EXPECT_EQ(fused->known_cells(), 3 * team.grids[0].known_cells());  // the fans do not overlap
  for (int i = 1; i < Team::kRobots; ++i) {
    const OccupancyGrid* replica = team.robots[i]->fused();
    ASSERT_NE(replica, nullptr) << i;
    EXPECT_EQ(differing_cells(*replica, *fused), 0) << i;
  }
  EXPECT_EQ(team.robots[0]->stats().inherited_known_cells, -1);
}

TEST(TeamMapping, ANewMasterKeepsTheFusedMapOfTheOneThatDied) {
  Team team;
  team.run_until(10.0);
  const std::int64_t known = team.robots[0]->fused()->known_cells();
  team.kill(0);
  team.run_until(20.0);
  ASSERT_EQ(team.robots[1]->node().role(), Role::Master);
  double elected_s = -1.0;
  for (const DsctEvent& e : team.robots[1]->take_events())
    if (e.kind == DsctEvent::Kind::BecameMaster && e.time_s > 10.0) elected_s = e.time_s;
  ASSERT_GT(elected_s, 10.0);
  EXPECT_LE(elected_s - 10.0, 3 * DsctConfig{}.timeout_s());
  EXPECT_EQ(team.robots[1]->stats().inherited_known_cells, known);
  // Robot 0's fan stays in the fused map though robot 0 is gone (inherited), nothing is lost,
  // and robot 2 follows the new master and holds its fused grid.
  const OccupancyGrid* fused = team.robots[1]->fused();
  ASSERT_NE(fused, nullptr);
  EXPECT_EQ(fused->known_cells(), known);
  const int x = fused->cell_index(0.4), y = fused->cell_index(0.0);
  EXPECT_LT(fused->log_odds(x, y), 0);  // free: on robot 0's beams, seen by robot 0 only
  EXPECT_EQ(team.robots[2]->node().master(), 1);
  ASSERT_NE(team.robots[2]->fused(), nullptr);
  EXPECT_EQ(differing_cells(*team.robots[2]->fused(), *fused), 0);
}

}  // namespace
}  // namespace swarmmap::team

// MLIF in the team map layer (TeamMappingConfig::mlif, team/mlif.hpp): a dropped member's cells
// fade from the fused grid over age_out_s, and a teammate's body mapped as a wall (seen while
// the teammate's reported position covered it, never hit again after it left) is cleared, while
// the walls stay. Three robots 1.5 m apart along x, each with a fan of 20 beams of 0.8 m, on a
// lossless loopback network, 0.1 s steps.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "core/rng.hpp"
#include "team/loopback_network.hpp"
#include "team/team_mapping.hpp"

namespace swarmmap::team {
namespace {

using mapping::OccupancyGrid;

struct Team {
  static constexpr int kRobots = 3;
  LoopbackNetwork net{kRobots, Rng(3)};
  std::vector<Vec2> offsets{{0.0, 0.0}, {1.5, 0.0}, {3.0, 0.0}};
  std::vector<OccupancyGrid> grids;
  std::vector<Vec2> positions = std::vector<Vec2>(kRobots, Vec2{0.0, 0.0});  // own frames
  std::vector<std::unique_ptr<TeamMapping>> robots;
  std::vector<bool> alive = std::vector<bool>(kRobots, true);
  double t = 0.0;

  explicit Team(double age_out_s) {
    TeamMappingConfig c;
    c.mlif = true;
    c.mlif_config.age_out_s = age_out_s;
    c.mlif_config.min_speck_cells = 1;  // no speck layer here
    for (int i = 0; i < kRobots; ++i) {
      grids.emplace_back();
      mapping::ScanUpdate s;
      for (int k = 0; k < 20; ++k) {
        const Vec2 to{0.8, -0.5 + 0.05 * k};
        if (std::abs(to.y) < 0.07) continue;  // a gap straight ahead
        s.free.push_back({{0.0, 0.0}, to});
        s.hits.push_back(to);
      }
      grids.back().insert(s);
      robots.push_back(std::make_unique<TeamMapping>(net.endpoint(i), i, offsets, c, 0.0));
    }
  }
  void run_until(double end_s) {
    while (t < end_s - 1e-9) {
      t += 0.1;
      net.advance(t);
      for (int i = 0; i < kRobots; ++i)
        if (alive[i]) robots[i]->step(t, grids[i], positions[i]);
    }
  }
};

TEST(TeamMappingMlif, ADroppedMembersCellsFadeOverTheAgeOutTime) {
  Team team(10.0);
  team.run_until(5.0);
  const OccupancyGrid* fused = team.robots[0]->fused();
  ASSERT_NE(fused, nullptr);
  const std::int64_t fan = team.grids[0].known_cells();
  ASSERT_EQ(fused->known_cells(), 3 * fan);
  // A free cell on robot 2's beams, seen by robot 2 only.
  const int x = fused->cell_index(3.4), y = fused->cell_index(0.2);
  const int l0 = fused->log_odds(x, y);
  ASSERT_LT(l0, 0);
  team.alive[2] = false;
  team.net.set_alive(2, false);
  double dropped_s = -1;
  while (dropped_s < 0 && team.t < 10.0) {
    team.run_until(team.t + 0.1);
    for (const DsctEvent& e : team.robots[0]->take_events())
      if (e.kind == DsctEvent::Kind::MemberDropped && e.other == 2) dropped_s = e.time_s;
  }
  ASSERT_GT(dropped_s, 5.0);
  // Halfway through the age-out: about half the evidence (fusions every 1 s since the drop).
  team.run_until(dropped_s + 5.0);
  const int mid = team.robots[0]->fused()->log_odds(x, y);
  EXPECT_LT(mid, 0);
  EXPECT_GE(mid, std::lround(l0 * 0.6));
  EXPECT_LE(mid, std::lround(l0 * 0.4));
  EXPECT_EQ(team.robots[0]->fused()->known_cells(), 3 * fan);  // still known, fading
  // After it: unknown, and only robots 0 and 1's fans are left.
  team.run_until(dropped_s + 11.5);
  EXPECT_EQ(team.robots[0]->fused()->log_odds(x, y), 0);
  EXPECT_EQ(team.robots[0]->fused()->known_cells(), 2 * fan);
  EXPECT_GT(team.robots[0]->stats().mlif_aged_cells, 0);
}

TEST(TeamMappingMlif, ATeammatesBodyMappedAsAWallIsClearedOnceItMovesOnAndWallsStay) {
  Team team(30.0);
  team.run_until(4.0);
  // Robot 1 drives to 0.8 m ahead of robot 0 (common frame (0.8, 0): its own (-0.7, 0)), and
  // robot 0's ring sees its body there: three hits in the gap of its fan.
  team.positions[1] = {-0.7, 0.0};
  team.run_until(6.0);
  mapping::ScanUpdate body;
  for (const double y : {-0.025, 0.0, 0.025}) body.hits.push_back({0.8, y});
  for (int k = 0; k < 3; ++k) team.grids[0].insert(body);
  team.run_until(8.0);
  const OccupancyGrid* fused = team.robots[0]->fused();
  const int bx = fused->cell_index(0.8), by = fused->cell_index(0.0);
  const int wy = fused->cell_index(0.3);                          // a wall cell of robot 0's fan
  EXPECT_EQ(fused->state(bx, by), mapping::CellState::Occupied);  // under the body: kept so far
  // Robot 1 goes back to its start; once its positions at the body are older than the trail,
  // the cell that appeared under it and was not hit again is cleared; the walls stay.
  team.positions[1] = {0.0, 0.0};
  team.run_until(14.0);
  fused = team.robots[0]->fused();
  EXPECT_EQ(fused->state(bx, by), mapping::CellState::Unknown);
  EXPECT_EQ(fused->state(bx, wy), mapping::CellState::Occupied);
  EXPECT_EQ(team.grids[0].state(bx, by), mapping::CellState::Occupied);  // its own grid keeps it
  EXPECT_GT(team.robots[0]->stats().mlif_body_cells, 0);
  EXPECT_GT(team.robots[1]->stats().pose_reports_sent, 0);
  // Every member holds the filtered grid.
  ASSERT_NE(team.robots[2]->fused(), nullptr);
  EXPECT_EQ(team.robots[2]->fused()->state(bx, by), mapping::CellState::Unknown);
}

}  // namespace
}  // namespace swarmmap::team

// The exploration layer over DSCT (team/frontier_coordination.hpp): members report, the master
// allocates and broadcasts, and robots fall back to exploring alone when the master is lost,
// until the new master allocates again.
#include "team/frontier_coordination.hpp"

#include <gtest/gtest.h>

#include <memory>

#include "core/rng.hpp"
#include "team/loopback_network.hpp"

namespace swarmmap::team {
namespace {

// Three robots 1.5 m apart along x over a lossless loopback network, 0.1 s steps, each with an
// empty grid and reporting two frontiers of its own: one 1 m ahead (+y) and one shared with its
// neighbour's (the same place, x = 0.75 between robots 0 and 1).
struct Team {
  static constexpr int kRobots = 3;
  LoopbackNetwork net{kRobots, Rng(5)};
  std::vector<Vec2> offsets{{0.0, 0.0}, {1.5, 0.0}, {3.0, 0.0}};
  mapping::OccupancyGrid grid;
  std::vector<std::unique_ptr<TeamMapping>> maps;
  std::vector<std::unique_ptr<FrontierCoordinator>> coord;
  std::vector<bool> alive = std::vector<bool>(kRobots, true);
  double t = 0.0;

  Team() {
    for (int i = 0; i < kRobots; ++i) {
      maps.push_back(
          std::make_unique<TeamMapping>(net.endpoint(i), i, offsets, TeamMappingConfig{}, 0.0));
      coord.push_back(std::make_unique<FrontierCoordinator>(i, FrontierCoordinationConfig{}));
    }
  }
  RobotFrontiers report(int i) const {
    RobotFrontiers r;
    r.position_m = offsets[i];
    r.candidates.push_back({offsets[i] + Vec2{0.0, 1.0}, 1.0, 1.0});
    if (i < 2) r.candidates.push_back({{0.75, -1.0}, 0.5, 1.25});
    return r;
  }
  void run_until(double end_s) {
    while (t < end_s - 1e-9) {
      t += 0.1;
      net.advance(t);
      for (int i = 0; i < kRobots; ++i)
        if (alive[i]) {
          maps[i]->step(t, grid);
          coord[i]->step(t, *maps[i], report(i));
        }
    }
  }
  void kill(int i) {
    alive[i] = false;
    net.set_alive(i, false);
  }
};

TEST(FrontierCoordination, TheMasterAssignsEveryRobotItsOwnFrontierOverTheRadio) {
  Team team;
  team.run_until(5.0);
  ASSERT_EQ(team.maps[0]->node().role(), Role::Master);
  for (int i = 0; i < Team::kRobots; ++i) {
    SCOPED_TRACE(i);
    EXPECT_TRUE(team.coord[i]->coordinated());
    // Its first target is the frontier 1 m ahead of it (the nearest, not discounted by others).
    ASSERT_FALSE(team.coord[i]->own_targets().empty());
    const Vec2 first = team.coord[i]->own_targets().front();
    EXPECT_NEAR(first.x, team.offsets[i].x, 1e-3);
    EXPECT_NEAR(first.y, 1.0, 1e-3);
  }
  // Every target once: 3 ahead + the shared one = 4 targets. Each robot knows where each
  // teammate is heading: its first target (robot 1: robots 0's and 2's, 1 m ahead of them).
  std::size_t total = 0;
  for (int i = 0; i < Team::kRobots; ++i) total += team.coord[i]->own_targets().size();
  EXPECT_EQ(total, 4u);
  const std::vector<Vec2>& others = team.coord[1]->others_targets();
  ASSERT_EQ(others.size(), 2u);
  for (const Vec2& p : others) EXPECT_NEAR(p.y, 1.0, 1e-3);
  EXPECT_NEAR(others[0].x + others[1].x, 3.0, 1e-3);
  EXPECT_GT(team.coord[1]->stats().reports_sent, 0);
  EXPECT_GT(team.coord[0]->stats().reports_received, 0);
  EXPECT_GT(team.coord[2]->stats().assignments_received, 0);
}

TEST(FrontierCoordination, WithoutAMasterRobotsExploreAloneUntilTheNewMasterAllocates) {
  Team team;
  team.run_until(10.0);
  ASSERT_TRUE(team.coord[1]->coordinated());
  team.kill(0);
  // The assignment of master 0 goes stale (3 s) or the master is lost (1.5 s timeout): the
  // robots explore alone in between. Step until robot 1 is master and allocates.
  bool alone2 = false;
  double alone_at = -1.0, again_at = -1.0;
  while (team.t < 20.0 - 1e-9) {
    team.run_until(team.t + 0.1);
    if (!team.coord[2]->coordinated()) {
      alone2 = true;
      if (alone_at < 0) alone_at = team.t;
      EXPECT_TRUE(team.coord[2]->own_targets().empty());
      EXPECT_TRUE(team.coord[2]->others_targets().empty());
    } else if (alone2 && again_at < 0) {
      again_at = team.t;
    }
  }
  EXPECT_TRUE(alone2);
  ASSERT_EQ(team.maps[1]->node().role(), Role::Master);
  // Robot 2 explored alone for a while, then follows master 1's assignment.
  ASSERT_GT(alone_at, 10.0);
  ASSERT_GT(again_at, alone_at);
  EXPECT_LT(again_at, 10.0 + 3 * DsctConfig{}.timeout_s() + 1.0);
  EXPECT_TRUE(team.coord[2]->coordinated());
  EXPECT_EQ(team.coord[2]->stats().fallbacks, 1);
  // Robot 0 is gone and its report with it: its frontier (0, 1) is nobody's target now; 1 and 2
  // share the other three (robot 2 sees its own and robot 1's first).
  EXPECT_EQ(team.coord[1]->own_targets().size() + team.coord[2]->own_targets().size(), 3u);
  std::vector<Vec2> all = team.coord[2]->own_targets();
  for (const Vec2& p : team.coord[2]->others_targets()) all.push_back(p);
  EXPECT_EQ(all.size(), team.coord[2]->own_targets().size() + 1);
  for (const Vec2& p : all) EXPECT_GT((p - Vec2{0.0, 1.0}).norm(), 0.5);
  const std::vector<CoordinationEvent> ev = team.coord[2]->take_events();
  ASSERT_GE(ev.size(), 3u);
  EXPECT_EQ(ev[0].kind, CoordinationEvent::Kind::Coordinated);
  EXPECT_EQ(ev[0].master, 0);
  EXPECT_EQ(ev[1].kind, CoordinationEvent::Kind::Alone);
  EXPECT_EQ(ev[2].kind, CoordinationEvent::Kind::Coordinated);
  EXPECT_EQ(ev[2].master, 1);
}

TEST(FrontierCoordination, ReportsRoundTripTheWireInMillimetres) {
  RobotFrontiers r{3, {1.2344, -0.5}, {{{2.0, 3.0005}, 0.12345, 4.567}, {{0, 0}, 99.0, 1e6}}};
  const FrontierReport w = to_wire(r, 12);
  ASSERT_EQ(w.candidates.size(), 2u);
  EXPECT_EQ(w.x_mm, 1234);
  EXPECT_EQ(w.candidates[0].y_mm, 3001);  // 3000.5 rounds away from zero
  EXPECT_EQ(w.candidates[0].gain_cm2, 1235);
  EXPECT_EQ(w.candidates[0].cost_cm, 457);
  EXPECT_EQ(w.candidates[1].gain_cm2, 65535);  // saturates
  EXPECT_EQ(w.candidates[1].cost_cm, 65535);
  const RobotFrontiers back = from_wire(w, 3);
  EXPECT_DOUBLE_EQ(back.position_m.x, 1.234);
  EXPECT_DOUBLE_EQ(back.candidates[0].gain_m2, 0.1235);
  EXPECT_EQ(to_wire(r, 1).candidates.size(), 1u);
}

}  // namespace
}  // namespace swarmmap::team

#include <fstream>
#include <sstream>

#include "core/config.hpp"
#include "core/error.hpp"

namespace swarmmap::team {
namespace {

TEST(FrontierCoordination, EveryKeyIsInTheDocsAndIsReadStrictly) {
  std::ifstream in(std::string(SWARMMAP_ROOT) + "/docs/team.md");
  ASSERT_TRUE(in.good());
  std::stringstream text;
  text << in.rdbuf();
  const std::string doc = text.str();
  std::istringstream rows(
      coordination_config_table().markdown(FrontierCoordinationConfig{}, "team.coordination."));
  std::string row;
  int n = 0;
  while (std::getline(rows, row))
    if (++n > 2) {
      EXPECT_NE(doc.find(row), std::string::npos) << row;
    }
  EXPECT_EQ(n, 12);  // header, rule, 10 keys
  auto ok = ConfigNode::parse("c: {enabled: false, targets_per_robot: 2, beta: 0.5}\n", "t.yaml");
  const FrontierCoordinationConfig c = coordination_config_table().read_map(ok.at("c"));
  EXPECT_FALSE(c.enabled);
  EXPECT_EQ(c.allocation.targets_per_robot, 2);
  EXPECT_EQ(c.allocation.beta, 0.5);
  EXPECT_EQ(c.period_s, 1.0);
  for (const char* bad :
       {"c: {target_per_robot: 2}\n", "c: {targets_per_robot: 0}\n", "c: {period_s: -1}\n",
        "c: {enabled: 3}\n", "c: {rule: nearest}\n", "c: {keep_factor: 0.5}\n"}) {
    auto b = ConfigNode::parse(bad, "t.yaml");
    EXPECT_THROW(coordination_config_table().read_map(b.at("c")), Error) << bad;
  }
}

}  // namespace
}  // namespace swarmmap::team

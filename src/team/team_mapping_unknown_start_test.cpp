// The team map layer with unknown start poses (TeamMappingConfig::unknown_start_poses): the
// master places each member's grid in its own frame by map alignment before fusing it, retries
// a rejected alignment as the member's map grows, and reports every attempt as a MergeEvent.
// The grids are two robots' maps of thesis map 1 (mapping/map1_robot_grids.hpp), each in its own
// frame; only the test knows the start poses.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/angle.hpp"
#include "core/rng.hpp"
#include "mapping/map1_robot_grids.hpp"
#include "team/loopback_network.hpp"
#include "team/team_mapping.hpp"

namespace swarmmap::team {
namespace {

using mapping::OccupancyGrid;

TEST(TeamMappingUnknownStart, TheMasterAlignsAMemberOnceItsMapOverlapsAndThenFusesIt) {
  const mapping::testing::Map1 m;
  const Pose2 start_a(-2.31867, -2.11749, deg2rad(90));
  const Pose2 start_b(1.8, 1.2, deg2rad(-120));
  const Pose2 truth = start_a.inverse().compose(start_b);
  const OccupancyGrid a = mapping::testing::robot_grid(
      m, start_a, [](Vec2 p) { return p.x < 0.3; }, 2.0, 150, 1);
  // Robot 1 first knows only the east end (nothing robot 0 saw), later the whole east half.
  const OccupancyGrid b_early = mapping::testing::robot_grid(
      m, start_b, [](Vec2 p) { return p.x > 1.2; }, 0.8, 40, 101);
  const OccupancyGrid b_late = mapping::testing::robot_grid(
      m, start_b, [](Vec2 p) { return p.x > -0.5; }, 2.0, 150, 101);

  LoopbackNetwork net(2, Rng(5));
  TeamMappingConfig cfg;
  cfg.unknown_start_poses = true;
  cfg.align_retry_s = 5.0;
  // Wrong offsets on purpose: with unknown start poses they must not be used.
  const std::vector<Vec2> offsets{{0.0, 0.0}, {7.0, -3.0}};
  TeamMapping r0(net.endpoint(0), 0, offsets, cfg, 0.0);
  TeamMapping r1(net.endpoint(1), 1, offsets, cfg, 0.0);
  std::vector<MergeEvent> events;
  double t = 0.0;
  auto run_until = [&](double end_s, const OccupancyGrid& b) {
    while (t < end_s - 1e-9) {
      t += 0.1;
      net.advance(t);
      r0.step(t, a);
      r1.step(t, b);
      for (MergeEvent& e : r0.take_merge_events()) events.push_back(e);
    }
  };
  run_until(12.0, b_early);
  ASSERT_EQ(r0.node().role(), Role::Master);
  ASSERT_FALSE(events.empty());
  for (const MergeEvent& e : events) {
    EXPECT_FALSE(e.accepted) << e.t_s;
    EXPECT_EQ(e.robot, 1);
    EXPECT_FALSE(e.reason.empty());
  }
  // Attempts at least align_retry_s apart.
  for (std::size_t i = 1; i < events.size(); ++i)
    EXPECT_GE(events[i].t_s - events[i - 1].t_s, cfg.align_retry_s - 1e-9);
  EXPECT_TRUE(r0.alignments().empty());
  // Not merged: the fused grid is the master's own.
  ASSERT_NE(r0.fused(), nullptr);
  EXPECT_EQ(r0.fused()->known_cells(), a.known_cells());
  const std::size_t rejected = events.size();

  run_until(30.0, b_late);
  ASSERT_GT(events.size(), rejected);
  const MergeEvent& last = events.back();
  std::printf("team merge: %zu rejected, then omega %.4f error %.4f m %.3f deg\n", rejected,
              last.omega, (last.transform.position - truth.position).norm(),
              std::abs(rad2deg(wrap_angle(last.transform.yaw - truth.yaw))));
  EXPECT_TRUE(last.accepted) << last.reason;
  EXPECT_GE(last.omega, cfg.alignment.min_omega);
  EXPECT_LE((last.transform.position - truth.position).norm(), 0.05);
  EXPECT_LE(std::abs(rad2deg(wrap_angle(last.transform.yaw - truth.yaw))), 2.0);
  ASSERT_EQ(r0.alignments().count(1), 1u);
  // Accepted once: no more attempts.
  run_until(40.0, b_late);
  EXPECT_TRUE(events.back().accepted);
  EXPECT_EQ(r0.stats().alignments_accepted, 1);
  // The fused grid now holds both maps: more than either alone, less than their sum (overlap).
  const std::int64_t known = r0.fused()->known_cells();
  EXPECT_GT(known, a.known_cells());
  EXPECT_GT(known, b_late.known_cells());
  EXPECT_LT(known, a.known_cells() + b_late.known_cells());
}

TEST(TeamMappingUnknownStart, ANewMasterAlignsTheFusedGridItInheritsToItsOwnFrame) {
  const mapping::testing::Map1 m;
  const Pose2 start_a(-2.31867, -2.11749, deg2rad(90));
  const Pose2 start_b(1.8, 1.2, deg2rad(-120));
  const OccupancyGrid a = mapping::testing::robot_grid(
      m, start_a, [](Vec2 p) { return p.x < 0.3; }, 2.0, 150, 1);
  const OccupancyGrid b = mapping::testing::robot_grid(
      m, start_b, [](Vec2 p) { return p.x > -0.5; }, 2.0, 150, 101);
  LoopbackNetwork net(2, Rng(5));
  TeamMappingConfig cfg;
  cfg.unknown_start_poses = true;
  const std::vector<Vec2> offsets{{0.0, 0.0}, {0.0, 0.0}};
  TeamMapping r0(net.endpoint(0), 0, offsets, cfg, 0.0);
  TeamMapping r1(net.endpoint(1), 1, offsets, cfg, 0.0);
  double t = 0.0;
  bool alive0 = true;
  auto run_until = [&](double end_s) {
    while (t < end_s - 1e-9) {
      t += 0.1;
      net.advance(t);
      if (alive0) r0.step(t, a);
      r1.step(t, b);
    }
  };
  run_until(10.0);
  ASSERT_EQ(r0.alignments().count(1), 1u);
  const std::int64_t fused_known = r0.fused()->known_cells();
  alive0 = false;
  net.set_alive(0, false);
  run_until(25.0);
  ASSERT_EQ(r1.node().role(), Role::Master);
  std::vector<MergeEvent> inherited;
  for (const MergeEvent& e : r1.take_merge_events())
    if (e.inherited) inherited.push_back(e);
  ASSERT_EQ(inherited.size(), 1u);
  const MergeEvent& e = inherited.front();
  // The old master's frame (robot 0's start) in the new master's (robot 1's start).
  const Pose2 truth = start_b.inverse().compose(start_a);
  std::printf("inherited: omega %.4f error %.4f m %.3f deg\n", e.omega,
              (e.transform.position - truth.position).norm(),
              std::abs(rad2deg(wrap_angle(e.transform.yaw - truth.yaw))));
  EXPECT_TRUE(e.accepted) << e.reason;
  EXPECT_EQ(e.robot, 0);
  EXPECT_LE((e.transform.position - truth.position).norm(), 0.05);
  EXPECT_LE(std::abs(rad2deg(wrap_angle(e.transform.yaw - truth.yaw))), 2.0);
  // The new master's fused grid (its frame) keeps what the old one knew: resampling into a
  // frame turned by 150 deg moves cells by up to a cell, so the count is close, not equal.
  ASSERT_NE(r1.fused(), nullptr);
  const double kept = static_cast<double>(r1.fused()->known_cells()) / fused_known;
  std::printf("inherited: %lld known cells before, %lld after\n",
              static_cast<long long>(fused_known),
              static_cast<long long>(r1.fused()->known_cells()));
  EXPECT_GT(kept, 0.97);
  EXPECT_LT(kept, 1.03);
}

// Changes `g` cell by cell into `target` (the same config).
void become(OccupancyGrid& g, const OccupancyGrid& target) {
  const mapping::CellBox box = g.window().united(target.window());
  Grid<std::int16_t> diff(box.x1 - box.x0, box.y1 - box.y0, 0);
  bool changed = false;
  for (int y = box.y0; y < box.y1; ++y)
    for (int x = box.x0; x < box.x1; ++x) {
      const int d = target.log_odds(x, y) - g.log_odds(x, y);
      diff(x - box.x0, y - box.y0) = static_cast<std::int16_t>(d);
      changed = changed || d != 0;
    }
  if (changed) g.add_log_odds(box.x0, box.y0, diff);
}

// align_confirmations: a member is merged only once successive attempts pass and agree. Robot 1
// sends grids that each pass the aligner on their own but place it 0.5 m apart from one attempt
// to the next (as a look-alike match does while the maps grow): with one confirmation the first
// is merged, with two none is; a member whose grid places it the same way twice is merged at its
// second passing attempt.
TEST(TeamMappingUnknownStart, AMemberIsMergedOnlyWhenSuccessiveAttemptsAgree) {
  const mapping::testing::Map1 m;
  const Pose2 start_a(-2.31867, -2.11749, deg2rad(90));
  const Pose2 start_b(1.8, 1.2, deg2rad(-120));
  const Pose2 start_b2(1.8, 0.7, deg2rad(-120));  // 0.5 m south: a different placement
  const OccupancyGrid a = mapping::testing::robot_grid(
      m, start_a, [](Vec2 p) { return p.x < 0.3; }, 2.0, 150, 1);
  const OccupancyGrid b = mapping::testing::robot_grid(
      m, start_b, [](Vec2 p) { return p.x > -0.5; }, 2.0, 150, 101);
  const OccupancyGrid b2 = mapping::testing::robot_grid(
      m, start_b2, [](Vec2 p) { return p.x > -0.5; }, 2.0, 150, 101);
  for (const bool alternate : {true, false})
    for (const int confirmations : {1, 2}) {
      if (!alternate && confirmations == 1) continue;  // the first test's case
      LoopbackNetwork net(2, Rng(5));
      TeamMappingConfig cfg;
      cfg.unknown_start_poses = true;
      cfg.align_retry_s = 3.0;
      cfg.align_confirmations = confirmations;
      const std::vector<Vec2> offsets{{0.0, 0.0}, {0.0, 0.0}};
      TeamMapping r0(net.endpoint(0), 0, offsets, cfg, 0.0);
      TeamMapping r1(net.endpoint(1), 1, offsets, cfg, 0.0);
      std::vector<MergeEvent> events;
      // After each attempt robot 1's grid turns into the other one (cell by cell, so that its
      // deltas carry the change to the master before the next attempt).
      OccupancyGrid own(b.config());
      become(own, b);
      bool second = false;
      for (double t = 0.1; t < 14.0; t += 0.1) {
        net.advance(t);
        r0.step(t, a);
        r1.step(t, own);
        for (MergeEvent& e : r0.take_merge_events()) {
          events.push_back(e);
          if (alternate) become(own, (second = !second) ? b2 : b);
        }
      }
      int accepted = 0, unconfirmed = 0;
      for (const MergeEvent& e : events) {
        accepted += e.accepted;
        unconfirmed += e.reason.rfind("unconfirmed", 0) == 0;
      }
      std::printf("alternate %d confirmations %d: %zu attempts, %d accepted, %d unconfirmed\n",
                  alternate ? 1 : 0, confirmations, events.size(), accepted, unconfirmed);
      if (confirmations == 1) {
        ASSERT_EQ(events.size(), 1u);  // the first passing attempt is merged, right or not
        EXPECT_TRUE(events.front().accepted);
      } else if (alternate) {
        ASSERT_GE(events.size(), 3u);
        EXPECT_EQ(accepted, 0);
        EXPECT_EQ(unconfirmed, static_cast<int>(events.size()));
        EXPECT_TRUE(r0.alignments().empty());
      } else {
        ASSERT_EQ(accepted, 1);
        EXPECT_TRUE(events.back().accepted);
        EXPECT_EQ(unconfirmed, static_cast<int>(events.size()) - 1);
        EXPECT_EQ(r0.alignments().count(1), 1u);
      }
    }
}

}  // namespace
}  // namespace swarmmap::team

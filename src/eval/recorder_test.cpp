#include "eval/recorder.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "eval/thesis_error.hpp"

namespace swarmmap::eval {
namespace {

TEST(ThesisError, MatchesAHandComputation) {
  // Arena 5 m centred on 0: corner (-2.5, -2.5). GPS (0.5, -1.5) -> (3.0, 1.0) from the corner,
  // norm sqrt(10) = 3.162278. Estimate (0.6, -1.4) -> (3.1, 1.1), norm sqrt(10.82) = 3.289377.
  // Error = |3.289377 - 3.162278| / 3.162278 * 100 = 4.01923 %.
  const auto e = thesis_error_pct({3.1, 1.1}, {3.0, 1.0});
  ASSERT_TRUE(e);
  EXPECT_NEAR(*e, (std::sqrt(10.82) - std::sqrt(10.0)) / std::sqrt(10.0) * 100.0, 1e-12);
  EXPECT_NEAR(*e, 4.01923, 1e-5);
  // It is a ratio of distances from the corner: a different point on the same circle scores 0.
  EXPECT_NEAR(*thesis_error_pct({1.0, 3.0}, {3.0, 1.0}), 0.0, 1e-12);
  EXPECT_FALSE(thesis_error_pct({1, 1}, {0, 0}));
}

world::World square_world() {
  world::World w;
  w.arena = world::Arena{{0, 0}, 5.0, 5.0};
  w.sections.push_back({"1", {{-2.5, -2.5}, {0, -2.5}, {0, 0}, {-2.5, 0}}});
  w.sections.push_back({"2", {{0, -2.5}, {2.5, -2.5}, {2.5, 0}, {0, 0}}});
  w.sections.push_back({"3", {{0, 0}, {2.5, 0}, {2.5, 2.5}, {0, 2.5}}});
  return w;
}

TEST(Recorder, RpeIsEmptyWhenThePathIsShorterThanOneSegment) {
  const world::World w = square_world();
  Recorder rec(w, {"r0"}, {});
  // 0.5 m of true path (< kRpeSegmentM): no segment, no RPE (null in metrics.json).
  for (int k = 0; k <= 50; ++k)
    rec.record_step(0, k, k * 0.01, Pose2(-1.0 + 0.01 * k, -1.0, 0), Pose2(0.02 * k, 0, 0), {});
  const RobotMetrics r = rec.metrics(0.5).robots[0];
  EXPECT_FALSE(r.rpe_m_per_m);
  EXPECT_TRUE(to_json(rec.metrics(0.5))["robots"][0]["rpe_m_per_m"].is_null());
}

TEST(Recorder, NodeAndRunMetricsOnAKnownPath) {
  const world::World w = square_world();
  Recorder rec(w, {"r0"}, {});
  // Start at (-1, -1) with the estimate frame there (offset = first GPS); drive east 2 m in
  // 200 steps while the estimate overshoots by 1 % in x.
  rec.set_start_offset(0, {-1.0, -1.0});
  for (int k = 0; k <= 200; ++k) {
    const double x = 0.01 * k;
    rec.record_step(0, k, k * 0.01, Pose2(-1.0 + x, -1.0, 0), Pose2(1.01 * x, 0, 0),
                    Vec2{-1.0 + x, -1.0});
  }
  rec.record_node(0, 2.0, 1, Pose2(1.0, -1.0, 0), Pose2(2.02, 0, 0), Vec2{1.0, -1.0}, "turn");
  rec.record_collision(0, 2.0, "wall", {1.1, -1.0});
  rec.record_collision(0, 2.5, "wall", {1.1, -1.0});  // same episode (< 1 s)
  rec.record_collision(0, 4.0, "wall", {1.1, -1.0});
  const RunMetrics m = rec.metrics(2.0);
  ASSERT_EQ(m.robots.size(), 1u);
  const RobotMetrics& r = m.robots[0];
  EXPECT_NEAR(r.distance_m, 2.0, 1e-9);
  EXPECT_EQ(r.nodes, 1);
  EXPECT_EQ(r.collisions, 2);
  EXPECT_EQ(r.collision_contacts, 3);
  ASSERT_EQ(r.sections_entered.size(), 2u);
  EXPECT_EQ(r.sections_entered[0].section, "1");
  EXPECT_EQ(r.sections_entered[0].first_entry_s, 0.0);
  EXPECT_EQ(r.sections_entered[1].section, "2");
  // Step 100 puts the robot on x = 0, the shared edge, which counts as inside section 2.
  EXPECT_NEAR(r.sections_entered[1].first_entry_s, 1.0, 1e-12);
  // Node: estimate (1.02, -1) vs GPS (1, -1): from the corner (3.52, 1.5) vs (3.5, 1.5).
  const NodeMetrics& n = r.node_series[0];
  const double expect_pct =
      (std::hypot(3.52, 1.5) - std::hypot(3.5, 1.5)) / std::hypot(3.5, 1.5) * 100.0;
  EXPECT_NEAR(*n.thesis_error_pct, expect_pct, 1e-9);
  EXPECT_NEAR(r.thesis_error_pct_max, expect_pct, 1e-9);
  EXPECT_NEAR(n.position_error_m, 0.02, 1e-12);
  EXPECT_NEAR(n.drift_pct, 1.0, 1e-9);  // 0.02 m after 2 m
  EXPECT_NEAR(r.position_error_m_max, 0.02, 1e-12);
  EXPECT_NEAR(r.position_error_m_final, 0.02, 1e-12);
  EXPECT_NEAR(r.drift_pct, 1.0, 1e-9);
  // ATE: errors 0.0001 k for k = 0..200: RMSE = 0.0001 sqrt(sum k^2 / 201).
  double s = 0;
  for (int k = 0; k <= 200; ++k) s += 1e-8 * k * k;
  EXPECT_NEAR(r.ate_rmse_m, std::sqrt(s / 201), 1e-12);
  // One trajectory sample every 10 steps: steps 0, 10, ..., 200.
  EXPECT_EQ(rec.trajectory().size(), 21u);
  EXPECT_NEAR(rec.trajectory().back().estimate.x(), 1.02, 1e-12);
  // RPE over 1 m segments of the kept samples: every segment's estimated motion is 1.01 times
  // the true one along the same line, so 0.01 m of error per metre and no heading error.
  ASSERT_TRUE(r.rpe_m_per_m && r.rpe_rad_per_m);
  EXPECT_NEAR(*r.rpe_m_per_m, 0.01, 1e-9);
  EXPECT_NEAR(*r.rpe_rad_per_m, 0.0, 1e-12);
  // Events: two section entries, one node, three contacts; taken once.
  EXPECT_EQ(rec.take_new_events().size(), 6u);
  EXPECT_TRUE(rec.take_new_events().empty());
  // JSON keys of docs/metrics.md.
  const auto j = to_json(m);
  for (const char* key : {"sim_time_s", "wall_time_s", "real_time_factor"})
    EXPECT_TRUE(j.contains(key)) << key;
  for (const char* key :
       {"distance_m", "nodes", "collisions", "sections_entered", "thesis_error_pct_max",
        "position_error_m_max", "position_error_m_final", "drift_pct", "ate_rmse_m"})
    EXPECT_TRUE(j["robots"][0].contains(key)) << key;
  EXPECT_EQ(j["robots"][0]["sections_entered"][1]["section"], "2");
}

TEST(Recorder, RejectsBadConfig) {
  const world::World w = square_world();
  RecorderConfig bad;
  bad.trajectory_every_steps = 0;
  EXPECT_THROW(Recorder(w, {"r0"}, bad), Error);
}

}  // namespace
}  // namespace swarmmap::eval

namespace swarmmap::eval {
namespace {

// A robot driving east at 0.3 m/s (steps of 10 ms) that touches something at t = 1 s and then
// moves on at `after_m_s`; metrics at t = 3 s.
RobotMetrics touch_then(double after_m_s, double contact_s = 1.0) {
  static const world::World w = square_world();
  Recorder rec(w, {"r0"}, {});
  double x = -1.5;
  for (int k = 0; k <= 300; ++k) {
    const double t = k * 0.01;
    rec.record_step(0, k, t, Pose2(x, 0, 0), Pose2(0, 0, 0), {});
    if (k == static_cast<int>(contact_s * 100)) rec.record_collision(0, t + 0.01, "wall", {x, 0});
    x += (t < contact_s ? 0.3 : after_m_s) * 0.01;
  }
  return rec.metrics(3.0).robots[0];
}

TEST(RecorderContacts, ABodyThatStopsAtTheContactCrashesOneThatSlidesOnGrazes) {
  const RobotMetrics stop = touch_then(0.0);  // progress stops: a crash
  EXPECT_EQ(stop.collisions, 1);
  EXPECT_EQ(stop.crashes, 1);
  EXPECT_EQ(stop.grazes, 0);
  const RobotMetrics slide = touch_then(0.2);  // keeps 2/3 of its speed: a graze
  EXPECT_EQ(slide.collisions, 1);
  EXPECT_EQ(slide.crashes, 0);
  EXPECT_EQ(slide.grazes, 1);
  // The line is half the speed before the contact (0.15 m/s).
  EXPECT_EQ(touch_then(0.16).crashes, 0);
  EXPECT_EQ(touch_then(0.14).crashes, 1);
  // A touch before any motion has no progress to lose: a graze.
  const RobotMetrics still = touch_then(0.0, 0.0);
  EXPECT_EQ(still.grazes, 1);
  EXPECT_EQ(still.crashes, 0);
}

TEST(RecorderContacts, EpisodesAreClassifiedOneByOneAndWrittenToJson) {
  const world::World w = square_world();
  Recorder rec(w, {"r0"}, {});
  double x = -1.5;
  // 0-1 s at 0.3 m/s, contact at 1 s, stop 1-2 s (crash); 2-4 s at 0.3, contact at 3 s and
  // keep going (graze).
  for (int k = 0; k <= 400; ++k) {
    const double t = k * 0.01;
    rec.record_step(0, k, t, Pose2(x, 0, 0), Pose2(0, 0, 0), {});
    if (k == 100 || k == 300) rec.record_collision(0, t + 0.01, "wall", {x, 0});
    x += (t >= 1.0 && t < 2.0 ? 0.0 : 0.3) * 0.01;
  }
  const RunMetrics m = rec.metrics(4.0);
  EXPECT_EQ(m.robots[0].collisions, 2);
  EXPECT_EQ(m.robots[0].crashes, 1);
  EXPECT_EQ(m.robots[0].grazes, 1);
  const auto j = to_json(m);
  EXPECT_EQ(j["robots"][0]["crashes"], 1);
  EXPECT_EQ(j["robots"][0]["grazes"], 1);
}

}  // namespace
}  // namespace swarmmap::eval

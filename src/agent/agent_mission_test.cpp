// The brain's mission after exploring, in closed loop with the square-room fixture: plan back to
// the start and follow; share points with a fusion node and plan on the merged map it sends;
// a share phase that gets no answer falls back on the robot's own map.
#include <gtest/gtest.h>

#include <limits>

#include "agent/agent.hpp"
#include "agent/front_clearance.hpp"
#include "agent/square_room_fixture.hpp"
#include "team/map_share.hpp"

namespace swarmmap::agent {
namespace {

using testing::Room;
using testing::thesis_robot;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kDt = 0.003;

struct Loop {
  Room room;
  Agent agent;
  std::vector<AgentEvent> events;
  Loop(AgentConfig cfg, AgentDeployment d)
      : agent(thesis_robot(), std::move(cfg), Rng::stream(1, "r0"), d) {}
  long k = 0;  // steps so far; time is k * kDt (no accumulated rounding)
  /// Steps until time t_end (s) or until the mission is done; inbox given at the first step.
  void run(double t_end, Inbox first = {}, Outbox* sent = nullptr) {
    Outbox out;
    for (; k * kDt < t_end - 1e-9 && agent.phase() != MissionPhase::Done; ++k) {
      room.sense(k * kDt);
      out.clear();
      const WheelCommand c = agent.step(room.frame, first, out);
      first.clear();
      if (sent) sent->insert(sent->end(), out.begin(), out.end());
      room.move(c, kDt);
      events.insert(events.end(), agent.events().begin(), agent.events().end());
    }
  }
  bool has_event(AgentEventKind k, const std::string& part) const {
    for (const auto& e : events)
      if (e.kind == k && e.detail.find(part) != std::string::npos) return true;
    return false;
  }
};

AgentConfig mission(std::vector<PhaseSpec> phases) {
  AgentConfig c;
  c.mission = std::move(phases);
  c.mapping.every_steps = 5;
  return c;
}

TEST(AgentMission, ExploresThenPlansBackToItsStartAndDrivesThere) {
  AgentDeployment d;
  d.start_offset_m = {1.5, 1.5};  // the room fixture's start
  d.goal_world = {1.5, 1.5};
  d.goal_radius_m = 0.0;  // a point goal: reached within goal_tolerance_m (0.03 m)
  Loop l(mission({{MissionPhase::Explore, 120.0},
                  {MissionPhase::Plan, 0.0},
                  {MissionPhase::Follow, kInf}}),
         d);
  l.run(400.0);
  ASSERT_EQ(l.agent.phase(), MissionPhase::Done) << l.agent.navigation().end_reason;
  const NavigationOutcome& o = l.agent.navigation();
  EXPECT_TRUE(o.planned);
  EXPECT_TRUE(o.reached);
  EXPECT_EQ(o.end_reason, "reached");
  EXPECT_GT(o.route_length_m, 0.3);  // 2 min of exploring take the robot away from its start
  EXPECT_NEAR(o.planned_at_s, 120.0, 1e-9);
  EXPECT_GT(o.ended_at_s, o.planned_at_s);
  // The estimate is within 3 cm of the goal; ideal wheels and compass keep the truth with it.
  EXPECT_LT(distance(l.room.pose.position, {1.5, 1.5}), 0.04);
  EXPECT_TRUE(l.has_event(AgentEventKind::Route, "planned"));
  EXPECT_TRUE(l.has_event(AgentEventKind::Navigation, "reached"));
  EXPECT_TRUE(l.has_event(AgentEventKind::MissionPhase, "follow"));
}

TEST(AgentMission, SharesItsPointsAndPlansOnTheMergedMapToTheGoalItReceives) {
  AgentDeployment d;
  d.node_id = 0;
  d.fusion_node = 7;
  d.start_offset_m = {1.5, 1.5};
  d.goal_world = {1.5, 1.5};  // replaced by the goal in the merged map
  Loop l(mission({{MissionPhase::Explore, 10.0},
                  {MissionPhase::Share, 30.0},
                  {MissionPhase::Plan, 0.0},
                  {MissionPhase::Follow, kInf}}),
         d);
  Outbox sent;
  l.run(10.0 + kDt, {}, &sent);
  ASSERT_EQ(l.agent.phase(), MissionPhase::Share);
  ASSERT_EQ(sent.size(), 1u);
  EXPECT_EQ(sent[0].to, 7);
  EXPECT_EQ(sent[0].from, 0);
  const auto report = team::decode_obstacle_points(sent[0]);
  ASSERT_TRUE(report);
  EXPECT_EQ(report->points.size(), l.agent.obstacle_points().size());
  EXPECT_DOUBLE_EQ(report->start_offset_m.x, 1.5);
  // Without an answer the robot sends again after 5 s.
  l.run(15.2, {}, &sent);
  EXPECT_EQ(sent.size(), 2u);
  // The fusion node's answer: the room's walls (world frame) and a goal disc in a corner.
  team::MergedMapMsg merged;
  for (int i = 0; i <= 300; ++i) {
    const double s = 0.01 * i;
    for (Vec2 p : {Vec2{s, 0}, Vec2{s, 3}, Vec2{0, s}, Vec2{3, s}}) merged.points.push_back(p);
  }
  merged.goal = {{2.4, 2.4}, 0.3};
  merged.contributors = 3;
  l.run(300.0, {team::encode(merged, 7, 0)});
  const NavigationOutcome& o = l.agent.navigation();
  EXPECT_TRUE(o.merged_map);
  EXPECT_TRUE(o.reached) << o.end_reason;
  // The goal in the robot frame is the world goal minus the start offset.
  EXPECT_NEAR(l.agent.goal().x, 0.9, 1e-12);
  EXPECT_NEAR(l.agent.goal().y, 0.9, 1e-12);
  EXPECT_DOUBLE_EQ(l.agent.goal_radius_m(), 0.3);
  // A 0.3 m disc with the 0.2 m margin: reached within 0.1 m of its centre (estimate).
  EXPECT_LT(distance(l.room.pose.position, {2.4, 2.4}), 0.12);
  // The map planned on began as the merged points, in the robot frame.
  ASSERT_GE(l.agent.navigation_points().size(), merged.points.size());
  EXPECT_NEAR(l.agent.navigation_points()[0].x, -1.5, 1e-12);
  EXPECT_NEAR(l.agent.navigation_points()[0].y, -1.5, 1e-12);
}

TEST(AgentMission, AShareWithoutAnswerFallsBackOnTheRobotsOwnMap) {
  AgentDeployment d;
  d.fusion_node = 3;
  d.start_offset_m = {1.5, 1.5};
  d.goal_world = {1.5, 1.5};
  d.goal_radius_m = 0.0;
  Loop l(mission({{MissionPhase::Explore, 20.0},
                  {MissionPhase::Share, 6.0},
                  {MissionPhase::Follow, kInf}}),
         d);
  l.run(300.0);
  EXPECT_TRUE(l.has_event(AgentEventKind::Share, "no merged map within the share phase"));
  EXPECT_FALSE(l.agent.navigation().merged_map);
  EXPECT_TRUE(l.agent.navigation().reached) << l.agent.navigation().end_reason;
  // 20 s and 6 s are not whole numbers of 3 ms steps: each phase ends at the first step after.
  EXPECT_NEAR(l.agent.navigation().planned_at_s, 26.0, 2 * kDt);
}

TEST(FrontClearance, CountsOnlyWhatStandsInTheSweptCorridor) {
  const RobotDescription d =
      thesis_robot();  // ds_0 at 0 deg, ds_1 at -45, ds_5 at +45, ring 0.08 m
  const FrontClearance fc(d, 0.075, mapping::ObstaclePointConfig{});
  SensorFrame f;
  f.distance_values = {200, 200, 200, 200, 200, 200};  // 2 m: nothing seen
  EXPECT_FALSE(fc(f));
  f.distance_values[0] = 30;  // 0.3 m ahead of the front sensor: 0.38 m from the centre
  EXPECT_NEAR(*fc(f), 0.38, 1e-12);
  // ds_1 at -45 deg reading 5 cm: hit at 0.13 * (cos 45, -sin 45) = (0.0919, -0.0919): lateral
  // 0.092 m > 0.075 m, a wall the robot passes beside, not in its way.
  f.distance_values[1] = 5;
  EXPECT_NEAR(*fc(f), 0.38, 1e-12);
  // Reading 1 cm: hit at 0.09 * (0.7071, -0.7071) = lateral 0.0636 m, inside: 0.0636 m ahead.
  f.distance_values[1] = 1;
  EXPECT_NEAR(*fc(f), 0.09 * std::sqrt(0.5), 1e-12);
}

// The VL53L0X's "nothing there" (2,000 mm with 5 % noise) is told from a return as the point map
// tells it: within 0.301 m of the table's end (3 sigma + 1 mm) is nothing, not an obstacle 1.8 m
// ahead; the thesis's fixed 0.01 m would have taken 1,800 mm for one.
TEST(FrontClearance, ANoisyToFNothingSeenIsNothingAsForTheMap) {
  RobotDescription d;
  DistanceSensorSpec tof;
  tof.name = "ds_0";
  tof.lookup_table = {{0, 0, 0}, {0.03, 30, 0.03}, {1.2, 1200, 0.03}, {2, 2000, 0.05}};
  tof.type = DistanceSensorType::Generic;
  tof.resolution = 1;
  tof.mount = Pose2(0.045, 0.0, 0.0);
  d.distance_sensors.push_back(tof);
  const FrontClearance fc(d, 0.05, mapping::ObstaclePointConfig{});
  SensorFrame f;
  f.distance_values = {1800};
  EXPECT_FALSE(fc(f));
  f.distance_values = {1698};  // 1.698 m < 2 - 0.301: a return, 0.045 + 1.698 m from the centre
  EXPECT_NEAR(*fc(f), 1.743, 1e-9);
}

}  // namespace
}  // namespace swarmmap::agent

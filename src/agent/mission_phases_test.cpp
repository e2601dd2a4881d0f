// The explore phase with an explorer that names goals instead of wheel commands (what a frontier
// explorer does): the agent plans and follows to each goal on the robot's own map, reports the
// progress back, and ends the phase when the explorer says exploring is over.
#include "agent/mission_phases.hpp"

#include <gtest/gtest.h>

#include "agent/square_room_fixture.hpp"

namespace swarmmap::agent {
namespace {

// Asks for one goal (robot frame) and ends exploring once the agent reports it reached.
class OneGoalExplorer final : public explore::Explorer {
 public:
  explicit OneGoalExplorer(Vec2 goal) : goal_(goal) {}
  explore::ExplorerOutput explore(const explore::ExplorerInput& in) override {
    explore::ExplorerOutput out;
    seen_ = in.goal.state;
    if (in.goal.state == explore::GoalState::Reached)
      out.end = explore::ExplorationEnd{"explored", "the one goal was reached"};
    else
      out.goal = goal_;
    return out;
  }
  const char* kind() const override { return "one_goal"; }
  explore::GoalState seen_ = explore::GoalState::None;

 private:
  Vec2 goal_;
};

TEST(ExplorePhase, DrivesToTheExplorersGoalAndEndsWhenItSaysSo) {
  testing::Room room;  // 3 m square, the robot at (1.5, 1.5) facing north
  // The fixture's drive: wheel radius 0.035 m, axle 0.14 m; the brain believes the same.
  room.desc.wheel_radius_m = 0.035;
  room.desc.axle_length_m = room.desc.odometry_axle_m = 0.14;
  AgentConfig cfg;
  cfg.mission = {{MissionPhase::Explore, 1e9}};
  cfg.estimation.kind = "wheel_odometry";  // the thesis dead reckoning tracks straight segments
  cfg.navigation.controller = "lqr";
  AgentState s(room.desc, cfg, Rng::stream(1, "r0"), {});
  auto explorer = std::make_unique<OneGoalExplorer>(Vec2{0.6, -0.4});
  OneGoalExplorer& ex = *explorer;
  s.explorer = std::move(explorer);
  const PhaseHandler& h = phase_handler(MissionPhase::Explore);
  Inbox inbox;
  Outbox outbox;
  const double dt = 0.003;
  room.sense(0.0);
  s.estimator->reset(Pose2(0, 0, kPi / 2), room.frame.wheel_angle_rad);
  bool finished = false;
  int k = 0;
  for (; k < 20000 && !finished; ++k) {
    room.sense(k * dt);
    s.estimator->predict({k * dt, room.frame.wheel_angle_rad, s.straight, {}});
    s.estimator->update_heading({kPi / 2, true});
    const StepInput in{room.frame, inbox, outbox, k * dt, k > 0 ? dt : 0.0, kPi / 2, true};
    finished = h.finished(s, in);
    if (!finished) room.move(h.step(s, in), dt);
  }
  ASSERT_TRUE(finished) << "after " << k << " steps";
  EXPECT_GT(k, 100);  // it drove there
  EXPECT_EQ(ex.seen_, explore::GoalState::Reached);
  ASSERT_TRUE(s.exploration_end);
  EXPECT_EQ(s.exploration_end->reason, "explored");
  // The goal, moved into the world by the start (1.5, 1.5): within the navigator's tolerance
  // (3 cm); the odometry is exact here (same drive model as the fixture, no slip).
  EXPECT_LT(distance(room.pose.position, Vec2{2.1, 1.1}), 0.035);
  bool saw_end = false;
  for (const AgentEvent& e : s.events) saw_end |= e.kind == AgentEventKind::ExplorationEnd;
  EXPECT_TRUE(saw_end);
  EXPECT_GT(s.map->version(), 0u);  // the walls seen on the way went into the robot's map
}

}  // namespace
}  // namespace swarmmap::agent

#include "agent/agent.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/angle.hpp"
#include "core/error.hpp"

namespace swarmmap::agent {
namespace {

RobotDescription thesis_robot() {
  RobotDescription d;
  d.name = "thesis-test";
  d.wheel_radius_m = 0.035;
  d.axle_length_m = 0.14;
  d.odometry_axle_m = 0.1497;
  const double deg[6] = {0, -45, -90, 180, 90, 45};
  for (int k = 0; k < 6; ++k) {
    DistanceSensorSpec s;
    s.name = "ds_" + std::to_string(k);
    s.mount = Pose2(Vec2::from_angle(deg2rad(deg[k])) * 0.08, deg2rad(deg[k]));
    s.lookup_table = {{0.0, 0.0, 0.0}, {2.0, 200.0, 0.0}};
    d.distance_sensors.push_back(s);
  }
  return d;
}

// A synthetic square room [0, L]^2 and an ideal differential drive (true axle 0.14 m, no slip):
// laser readings from exact ray casts to the walls. Ground truth stays in this test harness.
struct Room {
  double L = 3.0;
  Pose2 pose{1.5, 1.5, kPi / 2};
  std::array<double, 2> wheels{0, 0};
  SensorFrame frame;
  const RobotDescription desc = thesis_robot();

  double ray(Vec2 o, double a) const {
    const Vec2 u = Vec2::from_angle(a);
    double t = std::numeric_limits<double>::infinity();
    if (u.x > 1e-12) t = std::min(t, (L - o.x) / u.x);
    if (u.x < -1e-12) t = std::min(t, -o.x / u.x);
    if (u.y > 1e-12) t = std::min(t, (L - o.y) / u.y);
    if (u.y < -1e-12) t = std::min(t, -o.y / u.y);
    return t;
  }
  void sense(double t) {
    frame.time_s = t;
    frame.distance_values.clear();
    for (const auto& s : desc.distance_sensors) {
      const Vec2 o = pose.transform(s.mount.position);
      frame.distance_values.push_back(100.0 * std::min(2.0, ray(o, pose.yaw + s.mount.yaw)));
    }
    frame.wheel_angle_rad = wheels;
    frame.compass = {std::sin(pose.yaw), std::cos(pose.yaw), 0.0};
    frame.has_compass = true;
  }
  void move(const WheelCommand& c, double dt) {
    wheels[0] += c.left_rad_s * dt;
    wheels[1] += c.right_rad_s * dt;
    const double v = 0.035 * (c.left_rad_s + c.right_rad_s) / 2;
    const double w = 0.035 * (c.right_rad_s - c.left_rad_s) / 0.14;
    pose.position += Vec2::from_angle(pose.yaw + w * dt / 2) * (v * dt);
    pose.yaw = wrap_angle(pose.yaw + w * dt);
  }
};

TEST(Agent, ExploresARoomWithAnExactEstimateAndPointsOnTheWalls) {
  AgentConfig cfg;
  cfg.mission = {{MissionPhase::Explore, 240.0}};
  cfg.points.correction_m = 0.0;  // the points then lie exactly on the walls
  cfg.point_sensors = "front5";
  Agent agent(thesis_robot(), cfg, Rng::stream(1, "robot/0"));
  Room room;
  const Vec2 start = room.pose.position;
  Inbox in;
  Outbox out;
  const double dt = 0.003;
  double min_wall = 1e9;
  std::int64_t nodes = 0;
  for (int k = 0; k < 80000; ++k) {
    room.sense(k * dt);
    const WheelCommand c = agent.step(room.frame, in, out);
    room.move(c, dt);
    for (const AgentEvent& e : agent.events())
      if (e.kind == AgentEventKind::Node) {
        ++nodes;
        // At each node the estimate (robot frame, from (0, 0)) equals the true displacement:
        // ideal wheels and an exact compass leave only the rounding of the segment heading.
        const Vec2 truth = room.pose.position - start;
        EXPECT_NEAR(e.estimate.x(), truth.x, 2e-3);
        EXPECT_NEAR(e.estimate.y(), truth.y, 2e-3);
      }
    const Vec2 p = room.pose.position;
    min_wall = std::min({min_wall, p.x, p.y, room.L - p.x, room.L - p.y});
  }
  EXPECT_GT(nodes, 5);
  EXPECT_EQ(nodes, agent.nodes());
  EXPECT_GT(min_wall, 0.075);  // the body (radius 0.075 m) never reached a wall
  // Every obstacle point is on a wall (in the world frame: robot frame + start).
  ASSERT_FALSE(agent.obstacle_points().empty());
  int off_wall = 0;
  for (const Vec2& q : agent.obstacle_points()) {
    const Vec2 w = q + start;
    const double dw =
        std::min({std::abs(w.x), std::abs(w.y), std::abs(room.L - w.x), std::abs(room.L - w.y)});
    off_wall += dw > 0.01;
  }
  EXPECT_EQ(off_wall, 0);
  // The wheel odometry beside it drifts in heading (axle 0.1497 believed, 0.14 true).
  EXPECT_GT(std::abs(angle_diff(agent.odometry().yaw, room.pose.yaw)), 0.05);
}

TEST(Agent, StopsWhenTheMissionEnds) {
  AgentConfig cfg;
  cfg.mission = {{MissionPhase::Explore, 1.0}};
  Agent agent(thesis_robot(), cfg, Rng(1));
  Room room;
  Inbox in;
  Outbox out;
  bool saw_done = false;
  for (int k = 0; k < 400; ++k) {
    room.sense(k * 0.003);
    const WheelCommand c = agent.step(room.frame, in, out);
    for (const AgentEvent& e : agent.events())
      if (e.kind == AgentEventKind::MissionPhase && e.detail == "done") saw_done = true;
    if (k * 0.003 >= 1.0) {
      EXPECT_EQ(agent.phase(), MissionPhase::Done);
      EXPECT_EQ(c.left_rad_s, 0.0);
      EXPECT_EQ(c.right_rad_s, 0.0);
    } else {
      EXPECT_EQ(agent.phase(), MissionPhase::Explore);
    }
    room.move(c, 0.003);
  }
  EXPECT_TRUE(saw_done);
}

TEST(Mission, PhasesEndAtTheirTimes) {
  Mission m({{MissionPhase::Explore, 10.0}, {MissionPhase::Done, 0.0}});
  EXPECT_EQ(m.phase_at(0.0), MissionPhase::Explore);
  EXPECT_EQ(m.phase_at(9.999), MissionPhase::Explore);
  EXPECT_EQ(m.phase_at(10.0), MissionPhase::Done);
  EXPECT_FALSE(m.update(5.0));
  EXPECT_TRUE(m.update(10.0));
  EXPECT_THROW(Mission({{MissionPhase::Explore, -1.0}}), Error);
  EXPECT_EQ(mission_phase_from("follow"), MissionPhase::Follow);
  EXPECT_FALSE(mission_phase_from("wander"));
}

TEST(AgentConfig, ReadsStrictlyAndWritesEveryKey) {
  auto root = ConfigNode::parse(R"(
behaviour:
  mission: explore
  explorer: {prototype: 1, brake_cm: 12, tie_break: random}
  estimation: {dead_reckoning: continuous}
  mapping: {sensors: ds024, correction_m: 0.0}
)",
                                "s.yaml");
  const AgentConfig c = read_agent_config(root.at("behaviour"), 300.0);
  EXPECT_EQ(c.explorer.prototype, explore::ThesisPrototype::One);
  EXPECT_EQ(c.explorer.brake_cm, 12.0);
  EXPECT_EQ(c.explorer.tie_break, explore::TieBreak::Random);
  EXPECT_EQ(c.dead_reckoning, estimation::DeadReckoningMode::Continuous);
  EXPECT_EQ(c.points.sensors, (std::vector<int>{0, 2, 4}));
  ASSERT_EQ(c.mission.size(), 1u);
  EXPECT_EQ(c.mission[0].duration_s, 300.0);
  // Written back and read again: the same settings.
  YAML::Node y = to_yaml(c);
  const AgentConfig again = read_agent_config(ConfigNode(y, "resolved.yaml", "behaviour"), 300.0);
  EXPECT_EQ(to_yaml_text(to_yaml(again)), to_yaml_text(y));
}

TEST(AgentConfig, RejectsUnknownKeysBadValuesAndUnavailablePhases) {
  auto bad = [](const std::string& text) {
    auto root = ConfigNode::parse(text, "s.yaml");
    return read_agent_config(root.at("behaviour"), 60.0);
  };
  EXPECT_THROW(bad("behaviour: {explorer: {protoype: 2}}"), Error);
  EXPECT_THROW(bad("behaviour: {explorer: {prototype: 3}}"), Error);
  EXPECT_THROW(bad("behaviour: {mapping: {sensors: ds7}}"), Error);
  EXPECT_THROW(bad("behaviour: {mission: [{phase: plan, duration_s: 5}]}"), Error);
  EXPECT_THROW(bad("behaviour: {estimation: {dead_reckoning: kalman}}"), Error);
  EXPECT_THROW(bad("behaviour: {speed: 3}"), Error);
  try {
    bad("behaviour:\n  explorer:\n    turn_kp: -1\n");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), "s.yaml");
    EXPECT_EQ(e.line(), 3);
  }
}

}  // namespace
}  // namespace swarmmap::agent

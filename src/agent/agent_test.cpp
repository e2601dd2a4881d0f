#include "agent/agent.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>

#include "agent/square_room_fixture.hpp"
#include "core/angle.hpp"
#include "core/error.hpp"

namespace swarmmap::agent {
namespace {

using testing::Room;
using testing::thesis_robot;

TEST(Agent, ExploresARoomWithAnExactEstimateAndPointsOnTheWalls) {
  AgentConfig cfg;
  cfg.mission = {{MissionPhase::Explore, 240.0}};
  cfg.mapping.points.correction_m = 0.0;  // the points then lie exactly on the walls
  cfg.mapping.sensors = "front5";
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

// Runs an agent in the room for `steps` control steps; returns a hash of every wheel command
// and the number of nodes.
std::pair<std::uint64_t, std::int64_t> run_room(const RobotDescription& d, AgentConfig cfg,
                                                std::uint64_t seed, int steps, Room& room) {
  room.desc = d;
  Agent agent(d, cfg, Rng::stream(seed, "robot/0"));
  Inbox in;
  Outbox out;
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (int k = 0; k < steps; ++k) {
    room.sense(k * 0.003);
    const WheelCommand c = agent.step(room.frame, in, out);
    h = fnv1a64(&c, sizeof c, h);
    room.move(c, 0.003);
  }
  return {h, agent.nodes()};
}

TEST(Agent, Prototype1OnTheSixtyDegreeRingStaysInsideTheRoom) {
  AgentConfig cfg;
  cfg.explorer.thesis.prototype = explore::ThesisPrototype::One;
  cfg.mission = {{MissionPhase::Explore, 1e9}};
  Room room;
  room.L = 2.0;
  room.pose = Pose2(1.0, 0.6, 0.3);
  double min_wall = 1e9;
  Agent agent(testing::thesis_robot_ring({0, -60, -120, 180, 120, 60}), cfg,
              Rng::stream(5, "robot/0"));
  room.desc = testing::thesis_robot_ring({0, -60, -120, 180, 120, 60});
  Inbox in;
  Outbox out;
  for (int k = 0; k < 60000; ++k) {
    room.sense(k * 0.003);
    room.move(agent.step(room.frame, in, out), 0.003);
    const Vec2 p = room.pose.position;
    min_wall = std::min({min_wall, p.x, p.y, room.L - p.x, room.L - p.y});
  }
  EXPECT_GT(agent.nodes(), 3);
  // Without the brake prototype 1 may come close, but the 30 cm front rule keeps it off the wall.
  EXPECT_GT(min_wall, 0.075);
  EXPECT_TRUE(std::isfinite(agent.estimate().x()) && std::isfinite(agent.estimate().y()));
}

TEST(Agent, SameSeedSameRunOtherSeedOtherRun) {
  AgentConfig cfg;
  // Prototype 2 with random ties and 1 m sensors in a 5 m room: the robot stops about 0.9 m
  // from a wall, where both diagonals see nothing (108 cm each) and a coin decides.
  cfg.explorer.thesis.tie_break = explore::TieBreak::Random;
  cfg.mission = {{MissionPhase::Explore, 1e9}};
  RobotDescription d = thesis_robot();
  for (auto& s : d.distance_sensors) s.lookup_table = {{0.0, 0.0, 0.0}, {1.0, 100.0, 0.0}};
  auto go = [&](std::uint64_t seed) {
    Room room;
    room.L = 5.0;
    room.pose = Pose2(2.5, 2.5, 0.0);
    return run_room(d, cfg, seed, 40000, room);
  };
  const auto a = go(11), b = go(11);
  EXPECT_EQ(a, b);
  EXPECT_GT(a.second, 3);
  // The first node is a tie; over eight seeds both turns occur, so the runs differ.
  std::set<std::uint64_t> hashes;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) hashes.insert(go(seed).first);
  EXPECT_GE(hashes.size(), 2u);
}

TEST(Agent, WithoutACompassTheHeadingComesFromTheWheels) {
  AgentConfig cfg;
  Agent agent(thesis_robot(), cfg, Rng(1));
  SensorFrame f;
  f.distance_values.assign(6, 200.0);
  f.has_compass = false;
  Inbox in;
  Outbox out;
  agent.step(f, in, out);
  // Right wheel +a, left -a: a quarter turn for the believed axle 0.1497 m.
  const double a = (kPi / 2) * 0.1497 / (2 * 0.035);
  f.wheel_angle_rad = {-a, a};
  f.time_s = 0.003;
  agent.step(f, in, out);
  EXPECT_NEAR(agent.odometry().yaw, kPi / 2, 1e-12);
  EXPECT_NEAR(agent.estimate().yaw, kPi / 2, 1e-12);
}

TEST(Mission, TimedPhasesEndAtTheirTimesOthersWhenFinished) {
  const double inf = std::numeric_limits<double>::infinity();
  Mission m({{MissionPhase::Explore, 10.0},
             {MissionPhase::Share, 30.0},
             {MissionPhase::Plan, 0.0},
             {MissionPhase::Follow, inf}});
  EXPECT_EQ(m.phase(), MissionPhase::Explore);
  EXPECT_FALSE(m.update(5.0));
  EXPECT_FALSE(m.update(9.999));
  EXPECT_TRUE(m.update(10.0));
  EXPECT_EQ(m.phase(), MissionPhase::Share);
  EXPECT_TRUE(m.last_timed_out());
  EXPECT_DOUBLE_EQ(m.phase_start_s(), 10.0);
  // Share ends when the brain finished it (the merged map came), before its 30 s limit.
  EXPECT_FALSE(m.update(12.0));
  EXPECT_TRUE(m.update(12.5, true));
  EXPECT_FALSE(m.last_timed_out());
  EXPECT_EQ(m.phase(), MissionPhase::Plan);
  // Plan never ends by time, only when planned.
  EXPECT_FALSE(m.update(1e6));
  EXPECT_TRUE(m.update(12.503, true));
  EXPECT_EQ(m.phase(), MissionPhase::Follow);
  EXPECT_FALSE(m.update(1e9));
  EXPECT_TRUE(m.update(1e9, true));
  EXPECT_EQ(m.phase(), MissionPhase::Done);
  EXPECT_FALSE(m.update(2e9, true));
  EXPECT_TRUE(m.has(MissionPhase::Share));
  EXPECT_FALSE(m.has(MissionPhase::Scan));
}

TEST(Mission, ShareTimesOutAndBadDurationsAreRejected) {
  Mission m({{MissionPhase::Explore, 1.0}, {MissionPhase::Share, 2.0}});
  EXPECT_TRUE(m.update(1.0));
  EXPECT_FALSE(m.update(2.9));
  EXPECT_TRUE(m.update(3.0));
  EXPECT_TRUE(m.last_timed_out());
  EXPECT_EQ(m.phase(), MissionPhase::Done);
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
  EXPECT_EQ(c.explorer.thesis.prototype, explore::ThesisPrototype::One);
  EXPECT_EQ(c.explorer.thesis.brake_cm, 12.0);
  EXPECT_EQ(c.explorer.thesis.tie_break, explore::TieBreak::Random);
  EXPECT_EQ(c.estimation.dead_reckoning, estimation::DeadReckoningMode::Continuous);
  EXPECT_EQ(c.mapping.points.sensors, (std::vector<int>{0, 2, 4}));
  ASSERT_EQ(c.mission.size(), 1u);
  EXPECT_EQ(c.mission[0].duration_s, 300.0);
  // Written back and read again: the same settings.
  YAML::Node y = to_yaml(c);
  const AgentConfig again = read_agent_config(ConfigNode(y, "resolved.yaml", "behaviour"), 300.0);
  EXPECT_EQ(to_yaml_text(to_yaml(again)), to_yaml_text(y));
}

TEST(AgentConfig, KindsDefaultToTheThesisAndAreChosenByName) {
  auto read = [](const std::string& text) {
    auto root = ConfigNode::parse(text, "s.yaml");
    return read_agent_config(root.at("behaviour"), 60.0);
  };
  const AgentConfig d = read("behaviour: {}");
  EXPECT_EQ(d.estimation.kind, "thesis");
  EXPECT_EQ(d.explorer.kind, "thesis");
  EXPECT_EQ(d.mapping.kind, "points");
  EXPECT_EQ(read("behaviour: {estimation: {kind: wheel_odometry}}").estimation.kind,
            "wheel_odometry");
  const YAML::Node y = to_yaml(d);
  EXPECT_EQ(y["estimation"]["kind"].as<std::string>(), "thesis");
  EXPECT_EQ(y["mapping"]["kind"].as<std::string>(), "points");
  EXPECT_EQ(y["explorer"]["kind"].as<std::string>(), "thesis");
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
  EXPECT_THROW(bad("behaviour: {mission: [{phase: scan, duration_s: 5}]}"), Error);
  EXPECT_THROW(bad("behaviour: {navigation: {controller: pid}}"), Error);
  EXPECT_THROW(bad("behaviour: {navigation: {connectivity: 6}}"), Error);
  EXPECT_THROW(bad("behaviour: {navigation: {algorithm: bfs}}"), Error);
  EXPECT_THROW(bad("behaviour: {goal: {at: start, center: [0, 0]}}"), Error);
  EXPECT_THROW(bad("behaviour: {goal: {center: [0]}}"), Error);
  EXPECT_THROW(bad("behaviour: {estimation: {dead_reckoning: kalman}}"), Error);
  EXPECT_THROW(bad("behaviour: {speed: 3}"), Error);
  // The kinds: each an Error at its line naming the key.
  for (const std::string text : {"behaviour:\n  estimation:\n    kind: kalman\n",
                                 "behaviour:\n  explorer:\n    kind: wander\n",
                                 "behaviour:\n  mapping:\n    kind: voxels\n"}) {
    try {
      bad(text);
      FAIL() << text;
    } catch (const Error& e) {
      EXPECT_EQ(e.line(), 3) << text;
      EXPECT_NE(std::string(e.what()).find(".kind"), std::string::npos) << e.what();
    }
  }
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

#include "sim/radio_medium.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "core/error.hpp"
#include "sim/static_geometry.hpp"
#include "sim/thesis_map1_fixture.hpp"

namespace swarmmap::sim {
namespace {

Message msg(int from, int to, std::string topic) {
  return {from, to, std::move(topic), {1, 2, 3}};
}

TEST(RadioMedium, DefaultReachesEveryoneAtOnce) {
  RadioMedium radio({}, Rng(1));
  radio.send(msg(0, -1, "hello"), {0, 0}, 1.0);
  std::vector<std::vector<Message>> in;
  radio.deliver(1.0, {{0, 0}, {100, 0}, {0, 1e4}}, in);
  ASSERT_EQ(in.size(), 3u);
  EXPECT_TRUE(in[0].empty());  // not to the sender
  ASSERT_EQ(in[1].size(), 1u);
  EXPECT_EQ(in[1][0].topic, "hello");
  EXPECT_EQ(in[2].size(), 1u);
}

TEST(RadioMedium, RangeAndLatency) {
  RadioConfig cfg;
  cfg.range_m = 2.0;
  cfg.latency_s = 0.5;
  RadioMedium radio(cfg, Rng(1));
  radio.send(msg(0, -1, "a"), {0, 0}, 0.0);
  std::vector<std::vector<Message>> in;
  radio.deliver(0.49, {{0, 0}, {1.5, 0}, {2.5, 0}}, in);
  EXPECT_TRUE(in[1].empty());
  radio.deliver(0.5, {{0, 0}, {1.5, 0}, {2.5, 0}}, in);
  EXPECT_EQ(in[1].size(), 1u);
  EXPECT_TRUE(in[2].empty());
  EXPECT_EQ(radio.stats().out_of_range, 1);
  EXPECT_EQ(radio.in_flight(), 0u);
}

TEST(RadioMedium, LossRateMatchesProbability) {
  RadioConfig cfg;
  cfg.loss_probability = 0.3;
  RadioMedium radio(cfg, Rng(7));
  std::vector<std::vector<Message>> in;
  for (int i = 0; i < 10000; ++i) radio.send(msg(0, 1, "x"), {0, 0}, 0.0);
  radio.deliver(0.0, {{0, 0}, {1, 0}}, in);
  // Binomial(10000, 0.7): sd = 45.8; 5 sigma bound.
  EXPECT_NEAR(static_cast<double>(in[1].size()), 7000.0, 230.0);
  EXPECT_EQ(radio.stats().lost + radio.stats().delivered, 10000);
}

Message sized(int from, int to, std::size_t bytes, std::uint8_t id) {
  return {from, to, "t", std::vector<std::uint8_t>(bytes, id)};
}

TEST(RadioMedium, DefaultLossDrawsAreTheRunStreamsInOrder) {
  // The thesis's team runs must not change: with the defaults, receiver k of message m draws
  // the (m * receivers + k)-th bernoulli of the stream, exactly as before jitter, walls and
  // bandwidth existed.
  RadioConfig cfg;
  cfg.loss_probability = 0.4;
  RadioMedium radio(cfg, Rng::stream(1, "radio"));
  Rng expect = Rng::stream(1, "radio");
  std::vector<std::vector<Message>> in;
  const std::vector<Vec2> at{{0, 0}, {1, 0}, {2, 0}};
  int expected_delivered = 0;
  for (int m = 0; m < 200; ++m) {
    radio.send(sized(0, -1, 4, static_cast<std::uint8_t>(m)), {0, 0}, m * 0.1);
    for (int k = 0; k < 2; ++k) expected_delivered += !expect.bernoulli(0.4);
  }
  radio.deliver(100.0, at, in);
  EXPECT_EQ(static_cast<int>(in[1].size() + in[2].size()), expected_delivered);
  EXPECT_EQ(radio.stats().delivered, expected_delivered);
  EXPECT_EQ(radio.stats().lost, 400 - expected_delivered);
}

// One wall (0.08 m thick, 2 m long, along y at x = 1) and one disc (r 0.2 at (3, 0)).
world::World one_wall_world() {
  world::World w;
  world::OrientedBox b;
  b.center = {1.0, 0.0};
  b.yaw = 1.5707963267948966;
  b.length = 2.0;
  b.thickness = 0.08;
  w.walls.push_back(b);
  world::Disc d;
  d.center = {3.0, 0.0};
  d.radius = 0.2;
  w.discs.push_back(d);
  return w;
}

TEST(RadioMedium, CountsObstaclesOnTheLineOfSight) {
  RadioMedium radio({}, Rng(1));
  const StaticGeometry g(one_wall_world());
  radio.set_walls(g);
  EXPECT_EQ(radio.walls_crossed({0, 0}, {0.5, 0.5}), 0);
  EXPECT_EQ(radio.walls_crossed({0, 0}, {2, 0}), 1);      // through the wall: two faces, one wall
  EXPECT_EQ(radio.walls_crossed({0, 0}, {4, 0}), 2);      // the wall and the disc
  EXPECT_EQ(radio.walls_crossed({0, 2}, {2, 2}), 0);      // past the wall's end (it spans y -1..1)
  EXPECT_EQ(radio.walls_crossed({2.5, 1}, {3.5, 1}), 0);  // above the disc
  EXPECT_EQ(radio.walls_crossed({1.0, 0}, {2, 0}), 1);    // from inside the wall
}

TEST(RadioMedium, ThesisMap1WallsBetweenRoomsCount) {
  RadioMedium radio({}, Rng(1));
  const StaticGeometry g(thesis_map1_world());
  radio.set_walls(g);
  // Along y = 0.3 from x = -2.4 to -1.5 crosses wall(1) (vertical at x = -2.13, y -2.5 .. 1.5).
  EXPECT_EQ(radio.walls_crossed({-2.4, 0.3}, {-1.5, 0.3}), 1);
  // The arena's four sides lie outside the floor: a link inside never crosses them.
  EXPECT_EQ(radio.walls_crossed({-2.4, 2.0}, {-2.4, 1.7}), 0);
}

TEST(RadioMedium, MaxWallsBlocksLinksBehindWalls) {
  RadioConfig cfg;
  cfg.max_walls = 0;
  RadioMedium radio(cfg, Rng(1));
  const StaticGeometry g(one_wall_world());
  radio.set_walls(g);
  radio.send(sized(0, -1, 10, 1), {0, 0}, 0.0);
  std::vector<std::vector<Message>> in;
  radio.deliver(0.0, {{0, 0}, {0.5, 0.5}, {2, 0}}, in);
  EXPECT_EQ(in[1].size(), 1u);
  EXPECT_TRUE(in[2].empty());
  EXPECT_EQ(radio.stats().blocked, 1);
  EXPECT_EQ(radio.stats().delivered, 1);
}

TEST(RadioMedium, LogDistancePathLossWithWallPenalty) {
  RadioConfig cfg;
  cfg.path_loss.enabled = true;
  cfg.path_loss.tx_power_dbm = 0.0;
  cfg.path_loss.reference_loss_db = 40.0;
  cfg.path_loss.exponent = 3.0;
  cfg.path_loss.wall_loss_db = 5.0;
  cfg.path_loss.sensitivity_dbm = -72.0;
  RadioMedium radio(cfg, Rng(1));
  EXPECT_DOUBLE_EQ(radio.received_power_dbm(10.0, 0), -70.0);  // 0 - 40 - 30 log10(10)
  EXPECT_DOUBLE_EQ(radio.received_power_dbm(10.0, 2), -80.0);
  EXPECT_DOUBLE_EQ(radio.received_power_dbm(0.5, 0), -40.0);  // held at the 1 m value
  const StaticGeometry g(one_wall_world());
  radio.set_walls(g);
  // Receivers: 10 m away in the open (-70 dBm: heard); 10 m away through the wall (-75: not);
  // 1.5 m through the wall (-40 - 5.28 - 5 = -50.3: heard).
  radio.send(sized(0, -1, 10, 1), {0, 0}, 0.0);
  std::vector<std::vector<Message>> in;
  radio.deliver(0.0, {{0, 0}, {0, 10}, {10, 0}, {1.5, 0}}, in);
  EXPECT_EQ(in[1].size(), 1u);
  EXPECT_TRUE(in[2].empty());
  EXPECT_EQ(in[3].size(), 1u);
  EXPECT_EQ(radio.stats().blocked, 1);
}

TEST(RadioMedium, JitterDelaysWithinItsBoundAndLeavesLossDrawsAlone) {
  RadioConfig plain;
  plain.loss_probability = 0.3;
  plain.latency_s = 0.05;
  RadioConfig jittery = plain;
  jittery.jitter_s = 0.02;
  RadioMedium a(plain, Rng(9)), b(jittery, Rng(9));
  for (int m = 0; m < 500; ++m) {
    a.send(sized(0, 1, 1, static_cast<std::uint8_t>(m % 251)), {0, 0}, 0.0);
    b.send(sized(0, 1, 1, static_cast<std::uint8_t>(m % 251)), {0, 0}, 0.0);
  }
  std::vector<std::vector<Message>> ia, ib;
  const std::vector<Vec2> at{{0, 0}, {1, 0}};
  b.deliver(0.0499, at, ib);
  EXPECT_TRUE(ib[1].empty());  // nothing before the latency
  b.deliver(0.07, at, ib);
  EXPECT_EQ(b.in_flight(), 0u);  // everything within latency + jitter
  a.deliver(0.07, at, ia);
  // Jitter reorders the messages but the same number survive: the loss stream is untouched
  // (receiver draws happen in due order, so which ones survive may differ; how many may not,
  // since each draw is independent of the message: the k-th draw decides the k-th delivery).
  EXPECT_EQ(a.stats().lost, b.stats().lost);
  EXPECT_EQ(ia[1].size(), ib[1].size());
  bool reordered = false;
  for (std::size_t i = 0; i < ib[1].size() && i < ia[1].size(); ++i)
    reordered |= ia[1][i].payload != ib[1][i].payload;
  EXPECT_TRUE(reordered);
}

TEST(RadioMedium, BandwidthQueuesPerSenderAndDropsPastTheBacklog) {
  RadioConfig cfg;
  cfg.bandwidth_bytes_per_s = 1000.0;
  cfg.max_backlog_s = 0.15;
  RadioMedium radio(cfg, Rng(1));
  for (std::uint8_t id = 1; id <= 3; ++id) radio.send(sized(0, 1, 100, id), {0, 0}, 0.0);
  radio.send(sized(2, 1, 100, 9), {0, 0}, 0.0);  // another sender: its own channel
  EXPECT_EQ(radio.stats().queue_dropped, 1);     // the third waits 0.2 s > 0.15 s
  std::vector<std::vector<Message>> in;
  const std::vector<Vec2> at{{0, 0}, {1, 0}, {2, 0}};
  radio.deliver(0.0999, at, in);
  EXPECT_TRUE(in[1].empty());
  radio.deliver(0.1, at, in);  // the first of sender 0 and sender 2's
  ASSERT_EQ(in[1].size(), 2u);
  EXPECT_EQ(in[1][0].payload[0], 1);
  EXPECT_EQ(in[1][1].payload[0], 9);
  in.assign(3, {});
  radio.deliver(0.2, at, in);
  ASSERT_EQ(in[1].size(), 1u);
  EXPECT_EQ(in[1][0].payload[0], 2);
  const RadioStats& s = radio.stats();
  EXPECT_EQ(s.sent, 4);
  EXPECT_EQ(s.bytes_sent, 300);
  EXPECT_EQ(s.bytes_delivered, 300);
  ASSERT_EQ(s.bytes_sent_by_node.size(), 3u);
  EXPECT_EQ(s.bytes_sent_by_node[0], 200);
  EXPECT_EQ(s.bytes_sent_by_node[2], 100);
  // Once the channel is free again, sending resumes at once.
  radio.send(sized(0, 1, 100, 4), {0, 0}, 1.0);
  radio.deliver(1.1, at, in);
  EXPECT_EQ(radio.stats().delivered, 4);
}

TEST(RadioMedium, EveryKeyIsInTheDocs) {
  std::ifstream in(std::string(SWARMMAP_ROOT) + "/docs/team.md");
  ASSERT_TRUE(in.good());
  std::stringstream text;
  text << in.rdbuf();
  const std::string doc = text.str();
  for (const auto& row : radio_config_table().rows())
    EXPECT_NE(doc.find("| `" + row.key + "` |"), std::string::npos) << row.key;
  std::istringstream rows(path_loss_config_table().markdown(PathLossConfig{}, "path_loss."));
  std::string line;
  int n = 0;
  while (std::getline(rows, line))
    if (++n > 2) {
      EXPECT_NE(doc.find(line), std::string::npos) << line;
    }
  EXPECT_EQ(n, 8);
}

TEST(RadioMedium, ConfigTableReadsStrictlyAndWritesEveryKey) {
  auto root = ConfigNode::parse(
      "radio: {range_m: 3, jitter_s: 0.01, max_walls: 2,\n"
      "        path_loss: {enabled: true, exponent: 2.5}}\n",
      "r.yaml");
  const RadioConfig c = radio_config_table().read_map(root.at("radio"));
  EXPECT_EQ(c.range_m, 3.0);
  EXPECT_EQ(c.jitter_s, 0.01);
  EXPECT_EQ(c.max_walls, 2);
  EXPECT_TRUE(c.path_loss.enabled);
  EXPECT_EQ(c.path_loss.exponent, 2.5);
  EXPECT_EQ(c.path_loss.wall_loss_db, 5.0);
  auto bad = ConfigNode::parse("radio: {path_loss: {exponant: 2}}\n", "r.yaml");
  EXPECT_THROW(radio_config_table().read_map(bad.at("radio")), Error);
  // A packet size below the header and one fragment byte: an error naming the file and line.
  auto tiny = ConfigNode::parse("radio:\n  range_m: 2\n  packet_bytes: 13\n", "r.yaml");
  try {
    radio_config_table().read_map(tiny.at("radio"));
    ADD_FAILURE() << "packet_bytes 13 accepted";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("r.yaml:3"), std::string::npos) << what;
    EXPECT_NE(what.find("packet_bytes"), std::string::npos) << what;
  }
  auto neg = ConfigNode::parse("radio: {jitter_s: -1}\n", "r.yaml");
  EXPECT_THROW(radio_config_table().read_map(neg.at("radio")), Error);
  const YAML::Node y = radio_config_table().to_yaml(c);
  EXPECT_EQ(y["path_loss"]["exponent"].as<double>(), 2.5);
  EXPECT_EQ(y["max_walls"].as<int>(), 2);
}

}  // namespace
}  // namespace swarmmap::sim

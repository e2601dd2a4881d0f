#include "team/dsct.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <memory>
#include <optional>
#include <sstream>

#include "core/error.hpp"
#include "team/loopback_network.hpp"
#include "team/team_link.hpp"

namespace swarmmap::team {
namespace {

using Kind = DsctEvent::Kind;

// N robots, each a TeamLink over an in-memory network, stepped every 0.1 s: the network delivers
// what was sent in the previous step, then every live robot steps in address order.
struct Swarm {
  DsctConfig cfg;
  LoopbackNetwork net;
  std::vector<int> ids;
  std::vector<std::unique_ptr<TeamLink>> links;
  std::vector<std::vector<DsctEvent>> events;  // per address, everything so far
  int k = 0;
  static constexpr double dt = 0.1;

  explicit Swarm(std::vector<int> robot_ids, DsctConfig c = {}, std::uint64_t seed = 1,
                 int extra_nodes = 0)
      : cfg(c),
        net(static_cast<int>(robot_ids.size()) + extra_nodes, Rng(seed)),
        ids(std::move(robot_ids)),
        events(ids.size()) {
    for (std::size_t i = 0; i < ids.size(); ++i)
      links.push_back(
          std::make_unique<TeamLink>(net.endpoint(static_cast<int>(i)), ids[i], cfg, 0.0));
  }
  double now() const { return k * dt; }
  int size() const { return static_cast<int>(ids.size()); }
  std::function<void(double)> before_step;  // e.g. garbage injected by a test

  void step() {
    const double t = now();
    net.advance(t);
    if (before_step) before_step(t);
    for (int i = 0; i < size(); ++i) {
      if (!net.alive(i)) continue;
      links[i]->step(t);
      for (const DsctEvent& e : links[i]->node().take_events()) events[i].push_back(e);
    }
    ++k;
  }
  /// Steps up to and including time t.
  void run_until(double t) {
    while (now() <= t + 1e-9) step();
  }
  void kill(int i) { net.set_alive(i, false); }
  /// A robot restarted: a fresh protocol state, from now.
  void reboot(int i) {
    links[i] = std::make_unique<TeamLink>(net.endpoint(i), ids[i], cfg, now());
    net.set_alive(i, true);
  }
  const DsctNode& node(int i) const { return links[i]->node(); }
  /// The first event of robot i of this kind at or after `from_s`.
  std::optional<DsctEvent> first(int i, Kind kind, double from_s = 0.0) const {
    for (const DsctEvent& e : events[i])
      if (e.kind == kind && e.time_s >= from_s - 1e-9) return e;
    return std::nullopt;
  }
  int count(Kind kind) const {
    int n = 0;
    for (const auto& ev : events)
      for (const DsctEvent& e : ev) n += e.kind == kind;
    return n;
  }
  /// Every live robot follows `master` with exactly these members and is accepted.
  void expect_star(const std::vector<int>& addresses, int master,
                   const std::vector<int>& member_ids) const {
    for (int i : addresses) {
      SCOPED_TRACE("robot at address " + std::to_string(i));
      EXPECT_EQ(node(i).master(), master);
      EXPECT_EQ(node(i).member_ids(), member_ids);
      EXPECT_TRUE(node(i).accepted());
      EXPECT_EQ(node(i).role(), ids[i] == master ? Role::Master : Role::Member);
    }
  }
};

TEST(Dsct, ThreeRobotsFormOneStarAroundTheSmallestId) {
  Swarm s({0, 1, 2});
  s.run_until(3.0);
  // Robot 0 hears nobody smaller for one timeout (3 x 0.5 s) and takes the star at 1.5 s; the
  // others hear its announcement at 1.6 s, ask to join, and are accepted at 1.8 s.
  const auto m = s.first(0, Kind::BecameMaster);
  ASSERT_TRUE(m);
  EXPECT_NEAR(m->time_s, 1.5, 1e-9);
  EXPECT_EQ(m->term, 1u);
  EXPECT_EQ(m->other, -1);
  for (int i : {1, 2}) {
    const auto j = s.first(i, Kind::Joined);
    ASSERT_TRUE(j);
    EXPECT_NEAR(j->time_s, 1.8, 1e-9);
    EXPECT_EQ(j->other, 0);
  }
  EXPECT_EQ(s.count(Kind::BecameMaster), 1);
  s.expect_star({0, 1, 2}, 0, {0, 1, 2});
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(s.node(i).term(), 1u);
    EXPECT_EQ(s.links[i]->decode_stats().bad(), 0);
  }
}

TEST(Dsct, TheSmallestIdWinsNotTheSmallestAddress) {
  Swarm s({7, 3, 5});
  s.run_until(3.0);
  s.expect_star({0, 1, 2}, 3, {3, 5, 7});
  // The master's list carries each robot's address.
  const auto& members = s.node(1).members();
  ASSERT_EQ(members.size(), 3u);
  EXPECT_EQ(members[0], (Member{3, 1}));
  EXPECT_EQ(members[1], (Member{5, 2}));
  EXPECT_EQ(members[2], (Member{7, 0}));
}

TEST(Dsct, ASilentMemberIsDroppedAnnouncedAndRejoinsAfterARestart) {
  Swarm s({0, 1, 2, 3});
  s.run_until(4.9);
  s.expect_star({0, 1, 2, 3}, 0, {0, 1, 2, 3});
  s.kill(2);  // dead from 5.0 s: its last heartbeat went at 4.6 s, heard at 4.7 s
  s.run_until(7.9);
  const auto d = s.first(0, Kind::MemberDropped);
  ASSERT_TRUE(d);
  EXPECT_EQ(d->other, 2);
  // Silent for more than one timeout (1.5 s) after 4.7 s: dropped at the 6.3 s step.
  EXPECT_NEAR(d->time_s, 6.3, 1e-9);
  EXPECT_LE(d->time_s - 5.0, s.cfg.timeout_s());  // detected within one timeout of the death
  for (int i : {1, 3}) {
    const auto a = s.first(i, Kind::MemberDropped);
    ASSERT_TRUE(a);
    EXPECT_EQ(a->other, 2);
    EXPECT_NEAR(a->time_s, 6.4, 1e-9);  // the announcement, one step later
  }
  s.expect_star({0, 1, 3}, 0, {0, 1, 3});
  EXPECT_EQ(s.count(Kind::BecameMaster), 1);  // nobody else thought the master gone
  s.reboot(2);  // back at 8.0 s, knowing nothing: it searches, hears the master, joins
  s.run_until(10.0);
  const auto j = s.first(2, Kind::Joined, 8.0);
  ASSERT_TRUE(j);
  EXPECT_NEAR(j->time_s, 8.2, 1e-9);
  s.expect_star({0, 1, 2, 3}, 0, {0, 1, 2, 3});
}

TEST(Dsct, MasterKilledTheNextSmallestIdTakesOverWithinOneTimeout) {
  Swarm s({0, 1, 2, 3});
  s.run_until(4.9);
  s.kill(0);  // its last heartbeat went at 4.5 s, heard at 4.6 s
  s.run_until(8.0);
  // Everyone detects at the first step more than 1.5 s after 4.6 s; robot 1, the smallest id
  // left in the list, elects itself in that same step and inherits (the hook: other = 0).
  for (int i : {1, 2, 3}) {
    const auto lost = s.first(i, Kind::MasterLost);
    ASSERT_TRUE(lost);
    EXPECT_EQ(lost->other, 0);
    EXPECT_NEAR(lost->time_s, 6.2, 1e-9);
  }
  const auto m = s.first(1, Kind::BecameMaster);
  ASSERT_TRUE(m);
  EXPECT_NEAR(m->time_s, 6.2, 1e-9);
  EXPECT_EQ(m->other, 0);
  EXPECT_EQ(m->term, 2u);
  EXPECT_LE(m->time_s - 5.0, 3 * s.cfg.timeout_s());  // the target: <= 3 timeouts
  for (int i : {2, 3}) {
    const auto j = s.first(i, Kind::Joined, 6.2);
    ASSERT_TRUE(j);
    EXPECT_EQ(j->other, 1);
    // Already in the list robot 1 inherited: its first MemberList (heard at 6.3 s) accepts them.
    EXPECT_NEAR(j->time_s, 6.3, 1e-9);
  }
  s.expect_star({1, 2, 3}, 1, {1, 2, 3});
  EXPECT_EQ(s.count(Kind::BecameMaster), 2);  // robot 0 at the start, robot 1 now
}

TEST(Dsct, MasterAndNextCandidateDieTheOneAfterTakesOver) {
  Swarm s({0, 1, 2, 3});
  s.run_until(4.9);
  s.kill(0);
  s.kill(1);
  s.run_until(10.0);
  // 6.2 s: master 0 lost, robots 2 and 3 wait for candidate 1; it stays silent for a timeout, so
  // at 7.8 s they drop it too and robot 2 elects itself.
  for (int i : {2, 3}) {
    const auto lost = s.first(i, Kind::MasterLost, 7.0);
    ASSERT_TRUE(lost);
    EXPECT_EQ(lost->other, 1);
    EXPECT_NEAR(lost->time_s, 7.8, 1e-9);
  }
  const auto m = s.first(2, Kind::BecameMaster);
  ASSERT_TRUE(m);
  EXPECT_NEAR(m->time_s, 7.8, 1e-9);
  EXPECT_EQ(m->other, 1);
  EXPECT_LE(m->time_s - 5.0, 3 * s.cfg.timeout_s());
  s.expect_star({2, 3}, 2, {2, 3});
}

TEST(Dsct, APartitionMakesTwoStarsThatMergeWhenItHealsSmallerIdWins) {
  Swarm s({0, 1, 2, 3, 4});
  s.run_until(4.9);
  s.expect_star({0, 1, 2, 3, 4}, 0, {0, 1, 2, 3, 4});
  s.net.partition({0, 1}, {2, 3, 4});
  s.run_until(11.9);
  // Master 0 keeps robot 1 and drops the other three; they lose master 0, wait a timeout for
  // candidate 1 (out of reach), then robot 2 takes their star.
  s.expect_star({0, 1}, 0, {0, 1});
  s.expect_star({2, 3, 4}, 2, {2, 3, 4});
  const auto m2 = s.first(2, Kind::BecameMaster);
  ASSERT_TRUE(m2);
  EXPECT_NEAR(m2->time_s, 7.8, 1e-9);
  s.net.heal();
  s.run_until(15.0);
  // Master 2 hears master 0, steps down and takes its star along.
  const auto down = s.first(2, Kind::SteppedDown);
  ASSERT_TRUE(down);
  EXPECT_EQ(down->other, 0);
  // Master 0's heartbeats go every 0.5 s from 1.5 s: the one of 12.0 s is heard at 12.1 s.
  EXPECT_NEAR(down->time_s, 12.1, 1e-9);
  s.expect_star({0, 1, 2, 3, 4}, 0, {0, 1, 2, 3, 4});
  EXPECT_EQ(s.count(Kind::SteppedDown), 1);
}

TEST(Dsct, ThirtyPercentLossTheStarStillConvergesOnceTheRadioRecovers) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    Swarm s({0, 1, 2, 3, 4}, {}, seed);
    s.net.set_loss(0.3);
    s.run_until(60.0);
    EXPECT_GT(s.net.stats().lost, 0);
    s.net.set_loss(0.0);
    s.run_until(70.0);
    s.expect_star({0, 1, 2, 3, 4}, 0, {0, 1, 2, 3, 4});
  }
}

TEST(Dsct, ThirtyPercentLossMasterZeroKeepsItsStarAndFalseMastersGiveWay) {
  // With 5 heartbeats to miss, a member wrongly drops the master after 5 losses in a row (0.3^5
  // = 0.24 % per period): over 60 s, now and then. It then elects itself, hears master 0 again
  // and steps down; master 0 itself never gives way, and the star ends whole.
  DsctConfig cfg;
  cfg.missed_heartbeats = 5;
  for (std::uint64_t seed : {5u, 6u, 7u}) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    Swarm s({0, 1, 2, 3, 4}, cfg, seed);
    s.net.set_loss(0.3);
    s.run_until(60.0);
    s.net.set_loss(0.0);
    s.run_until(65.0);
    s.expect_star({0, 1, 2, 3, 4}, 0, {0, 1, 2, 3, 4});
    EXPECT_FALSE(s.first(0, Kind::SteppedDown));
    EXPECT_EQ(s.first(0, Kind::BecameMaster)->time_s, s.events[0].front().time_s);
    for (int i = 1; i < 5; ++i) {
      int became = 0, stepped = 0;
      for (const DsctEvent& e : s.events[i]) {
        became += e.kind == Kind::BecameMaster;
        stepped += e.kind == Kind::SteppedDown;
      }
      EXPECT_EQ(became, stepped) << "robot " << i;
    }
  }
}

TEST(Dsct, GarbageOnTheRadioIsCountedAndChangesNothing) {
  // A sixth radio (address 5) that is no robot broadcasts random bytes every step.
  Swarm clean({0, 1, 2});
  Swarm noisy({0, 1, 2}, {}, 1, 1);
  Rng rng(99);
  int injected = 0;
  noisy.before_step = [&](double t) {
    noisy.net.set_time(t);
    std::vector<std::uint8_t> junk(1 + rng.below(249));
    for (auto& b : junk) b = static_cast<std::uint8_t>(rng.below(256));
    if (injected % 2 == 0) junk[0] = kWireVersion;
    noisy.net.endpoint(3).send(Transport::kBroadcast, junk);
    ++injected;
  };
  clean.run_until(5.0);
  noisy.run_until(5.0);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(noisy.events[i], clean.events[i]);
    // Each robot received every junk packet but the last one (sent at 5.0 s, delivered later).
    EXPECT_EQ(noisy.links[i]->decode_stats().bad(), injected - 1);
    EXPECT_EQ(noisy.links[i]->decode_stats().ok, clean.links[i]->decode_stats().ok);
  }
  noisy.expect_star({0, 1, 2}, 0, {0, 1, 2});
}

TEST(Dsct, EveryKeyIsInTheDocs) {
  std::ifstream in(std::string(SWARMMAP_ROOT) + "/docs/team.md");
  ASSERT_TRUE(in.good());
  std::stringstream text;
  text << in.rdbuf();
  const std::string doc = text.str();
  const std::string table = dsct_config_table().markdown(DsctConfig{});
  // Every row of the generated table (after the two header lines) appears as it is.
  std::istringstream rows(table);
  std::string row;
  int n = 0;
  while (std::getline(rows, row))
    if (++n > 2) {
      EXPECT_NE(doc.find(row), std::string::npos) << row;
    }
  EXPECT_EQ(n, 5);
}

TEST(Dsct, ConfigTableReadsStrictly) {
  auto root =
      ConfigNode::parse("team: {heartbeat_period_s: 0.2, missed_heartbeats: 4}\n", "t.yaml");
  const DsctConfig c = dsct_config_table().read_map(root.at("team"));
  EXPECT_EQ(c.heartbeat_period_s, 0.2);
  EXPECT_EQ(c.missed_heartbeats, 4);
  EXPECT_EQ(c.join_retry_s, 1.0);
  EXPECT_NEAR(c.timeout_s(), 0.8, 1e-12);
  auto bad = ConfigNode::parse("team: {heartbeat_s: 1}\n", "t.yaml");
  EXPECT_THROW(dsct_config_table().read_map(bad.at("team")), Error);
  auto zero = ConfigNode::parse("team: {missed_heartbeats: 0}\n", "t.yaml");
  EXPECT_THROW(dsct_config_table().read_map(zero.at("team")), Error);
}

}  // namespace
}  // namespace swarmmap::team

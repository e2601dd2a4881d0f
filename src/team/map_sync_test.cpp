#include "team/map_sync.hpp"

#include <gtest/gtest.h>

#include "team/grid_compare_test_util.hpp"

#include <memory>

#include "core/rng.hpp"
#include "team/loopback_network.hpp"
#include "team/team_link.hpp"

namespace swarmmap::team {
namespace {

using mapping::OccupancyGrid;
using mapping::ScanUpdate;

// A random scan of 20 beams from a random point in a 4 m square.
ScanUpdate random_scan(Rng& rng) {
  ScanUpdate s;
  const Vec2 from{rng.uniform(-2, 2), rng.uniform(-2, 2)};
  for (int i = 0; i < 20; ++i) {
    const Vec2 to{from.x + rng.uniform(-1, 1), from.y + rng.uniform(-1, 1)};
    s.hits.push_back(to);
    s.free.push_back({from, to});
  }
  return s;
}

// Robot 0 maps and shares with robot 1 over TeamLinks (the protocol runs alongside), through a
// network that loses `loss` of the packets; each 0.1 s step robot 0 scans every 10th step.
struct Pair {
  LoopbackNetwork net{2, Rng(4)};
  TeamLink a{net.endpoint(0), 0, DsctConfig{}, 0.0};
  TeamLink b{net.endpoint(1), 1, DsctConfig{}, 0.0};
  OccupancyGrid grid;
  MapSender sender{kEspNowPacketBytes, 1.0};
  std::unique_ptr<MapReceiver> receiver = std::make_unique<MapReceiver>();
  Rng rng{8};
  int k = 0;
  void step(bool scan) {
    const double t = k * 0.1;
    net.advance(t);
    if (scan && k % 10 == 0) grid.insert(random_scan(rng));
    a.step(t);
    for (const Received& r : a.take_packets())
      if (const Ack* ack = std::get_if<Ack>(&r.packet.payload))
        sender.on_ack(r.packet.sender, *ack);
    for (MapFragment& f : sender.due(1, grid, t)) a.send(1, std::move(f));
    b.step(t);
    for (const Received& r : b.take_packets())
      if (const MapFragment* f = std::get_if<MapFragment>(&r.packet.payload))
        if (auto ack = receiver->on_fragment(r.packet.sender, *f, t)) b.send(r.from, *ack);
    ++k;
  }
};

TEST(MapSync, ReplicaIsExactOverALosslessLink) {
  Pair p;
  for (int i = 0; i < 300; ++i) p.step(true);
  for (int i = 0; i < 30; ++i) p.step(false);  // let the last delta and its ack through
  ASSERT_NE(p.receiver->replica(0), nullptr);
  EXPECT_EQ(differing_cells(p.grid, *p.receiver->replica(0)), 0);
  EXPECT_EQ(p.sender.acked(1), p.grid.version());
  EXPECT_EQ(p.receiver->applied(0), p.grid.version());
  EXPECT_EQ(p.receiver->reassembly_stats().corrupt, 0);
  EXPECT_GT(p.grid.known_cells(), 1000);
}

TEST(MapSync, ReplicaCatchesUpExactlyAfterThirtyPercentLoss) {
  Pair p;
  p.net.set_loss(0.3);
  for (int i = 0; i < 300; ++i) p.step(true);
  // Lossy all along: deltas of several fragments were lost and resent from the last ack.
  EXPECT_GT(p.net.stats().lost, 0);
  p.net.set_loss(0.0);
  for (int i = 0; i < 40; ++i) p.step(false);
  ASSERT_NE(p.receiver->replica(0), nullptr);
  EXPECT_EQ(differing_cells(p.grid, *p.receiver->replica(0)), 0);
  EXPECT_EQ(p.receiver->applied(0), p.grid.version());
  EXPECT_EQ(p.a.decode_stats().bad() + p.b.decode_stats().bad(), 0);
}

TEST(MapSync, AReceiverThatRestartsGetsTheWholeMapAgain) {
  Pair p;
  for (int i = 0; i < 100; ++i) p.step(true);
  for (int i = 0; i < 20; ++i) p.step(false);
  ASSERT_EQ(p.sender.acked(1), p.grid.version());
  p.receiver = std::make_unique<MapReceiver>();  // robot 1 restarted: no replica
  for (int i = 0; i < 30; ++i) p.step(true);     // a delta since the old ack: a gap for it
  for (int i = 0; i < 30; ++i) p.step(false);
  EXPECT_GE(p.receiver->gaps(), 1);
  ASSERT_NE(p.receiver->replica(0), nullptr);
  EXPECT_EQ(differing_cells(p.grid, *p.receiver->replica(0)), 0);
}

TEST(MapSync, NothingIsSentWhileTheMapIsUnchangedOrAwaitingItsAck) {
  OccupancyGrid g;
  MapSender s(kEspNowPacketBytes, 2.0);
  EXPECT_TRUE(s.due(3, g, 0.0).empty());  // version 0: nothing to share
  Rng rng(1);
  g.insert(random_scan(rng));
  const auto first = s.due(3, g, 0.0);
  EXPECT_FALSE(first.empty());
  EXPECT_EQ(first[0].base_version, 0u);
  EXPECT_TRUE(s.due(3, g, 1.9).empty());   // unacknowledged, within the resend period
  EXPECT_FALSE(s.due(3, g, 2.0).empty());  // resent whole after the period
  s.on_ack(3, Ack{PacketType::MapFragment, 1});
  EXPECT_EQ(s.acked(3), 1u);
  EXPECT_TRUE(s.due(3, g, 2.1).empty());         // acknowledged and unchanged
  s.on_ack(3, Ack{PacketType::MapFragment, 7});  // a version never sent proves nothing
  EXPECT_EQ(s.acked(3), 1u);
  g.insert(random_scan(rng));
  const auto next = s.due(3, g, 2.2);
  ASSERT_FALSE(next.empty());
  EXPECT_EQ(next[0].base_version, 1u);
  EXPECT_EQ(next[0].delta_version, 2u);
}

TEST(MapSync, AGridThatChangesEveryStepIsSentOncePerPeriod) {
  // A member's grid changes at every sensor step (0.01 s here) and each delta is acknowledged
  // at once; with a 1 s period it still goes out once a second, from the version last acked.
  OccupancyGrid g;
  MapSender s(kEspNowPacketBytes, 2.0, 1.0);
  Rng rng(5);
  int sends = 0;
  std::uint32_t last_base = 0, last_version = 0;
  for (int k = 0; k < 300; ++k) {
    const double t = k * 0.01;
    g.insert(random_scan(rng));
    const auto f = s.due(3, g, t);
    if (f.empty()) continue;
    ++sends;
    EXPECT_EQ(f[0].base_version, last_version);  // since the last acknowledged version
    last_base = f[0].base_version;
    last_version = f[0].delta_version;
    s.on_ack(3, Ack{PacketType::MapFragment, f[0].delta_version});
  }
  EXPECT_EQ(sends, 3);  // at 0, 1 and 2 s
  EXPECT_EQ(last_base, 101u);
  EXPECT_EQ(last_version, 201u);
  // Without a period the same grid goes out at every step after its ack.
  MapSender eager(kEspNowPacketBytes, 2.0);
  OccupancyGrid h;
  sends = 0;
  for (int k = 0; k < 300; ++k) {
    h.insert(random_scan(rng));
    const auto f = eager.due(3, h, k * 0.01);
    if (f.empty()) continue;
    ++sends;
    eager.on_ack(3, Ack{PacketType::MapFragment, f[0].delta_version});
  }
  EXPECT_EQ(sends, 300);
}

}  // namespace
}  // namespace swarmmap::team

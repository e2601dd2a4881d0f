#include "team/map_delta.hpp"

#include <gtest/gtest.h>
#include <zlib.h>

#include <algorithm>

#include "core/error.hpp"
#include "core/rng.hpp"
#include "team/wire.hpp"

namespace swarmmap::team {
namespace {

using mapping::OccupancyGrid;
using mapping::ScanUpdate;

// A grid with a few readings: a beam from the origin along +x ending in a wall at 1 m, and one
// along +y ending at 0.5 m; 2.5 cm cells.
OccupancyGrid sample_grid() {
  OccupancyGrid g;
  ScanUpdate s;
  s.hits = {{1.0, 0.01}, {0.01, 0.5}};
  s.free = {{{0.0, 0.01}, {1.0, 0.01}}, {{0.01, 0.0}, {0.01, 0.5}}};
  g.insert(s);
  return g;
}

void expect_same_cells(const OccupancyGrid& a, const OccupancyGrid& b) {
  const mapping::CellBox box = a.window().united(b.window());
  int differing = 0;
  for (int y = box.y0; y < box.y1; ++y)
    for (int x = box.x0; x < box.x1; ++x) differing += a.log_odds(x, y) != b.log_odds(x, y);
  EXPECT_EQ(differing, 0);
  EXPECT_EQ(a.known_cells(), b.known_cells());
}

TEST(MapDelta, FirstDeltaCarriesEveryKnownCellExactly) {
  const OccupancyGrid g = sample_grid();
  const MapDelta d = make_delta(g, 0);
  EXPECT_EQ(d.version, 1u);
  EXPECT_EQ(d.cell_um, 25000u);
  ASSERT_FALSE(d.patches.empty());
  OccupancyGrid replica;
  ASSERT_TRUE(apply_delta(d, replica));
  expect_same_cells(g, replica);
  // The wall cell (40, 0): one hit, +85 (p = 0.7); a crossed cell: one miss, -41.
  EXPECT_EQ(replica.log_odds(40, 0), 85);
  EXPECT_EQ(replica.log_odds(20, 0), -41);
  EXPECT_EQ(replica.log_odds(0, 20), 85);
  EXPECT_EQ(replica.log_odds(-5, -5), 0);
}

TEST(MapDelta, LaterDeltaHoldsOnlyChangedChunksAndSetsAbsoluteValues) {
  OccupancyGrid g = sample_grid();
  OccupancyGrid replica;
  ASSERT_TRUE(apply_delta(make_delta(g, 0), replica));
  const std::uint64_t acked = g.version();
  // A second scan far away (5 m east: another chunk), and the same wall hit again.
  ScanUpdate s;
  s.hits = {{5.0, 0.01}, {1.0, 0.01}};
  s.free = {{{4.5, 0.01}, {5.0, 0.01}}};
  g.insert(s);
  const MapDelta d = make_delta(g, acked);
  EXPECT_EQ(d.base_version, acked);
  EXPECT_EQ(d.version, 2u);
  // The grid marks the chunks under the scan's bounding box (x 1 m .. 5 m: cells 40 .. 200),
  // so the chunks starting at cells 0, 64, 128 and 192 of row 0.
  std::vector<int> x0s;
  for (const CellPatch& p : d.patches) {
    EXPECT_EQ(p.width, 64);
    EXPECT_EQ(p.height, 64);
    EXPECT_EQ(p.y0, 0);
    x0s.push_back(p.x0);
  }
  EXPECT_EQ(x0s, (std::vector<int>{0, 64, 128, 192}));
  ASSERT_TRUE(apply_delta(d, replica));
  expect_same_cells(g, replica);
  EXPECT_EQ(replica.log_odds(40, 0), 170);  // two hits
  EXPECT_EQ(replica.log_odds(200, 0), 85);
  // Applying the same delta again changes nothing (absolute values, not increments).
  ASSERT_TRUE(apply_delta(d, replica));
  expect_same_cells(g, replica);
  // Nothing changed since: an empty delta.
  EXPECT_TRUE(make_delta(g, g.version()).patches.empty());
}

TEST(MapDelta, ClampedValuesTravelExactly) {
  OccupancyGrid g;
  ScanUpdate s;
  s.hits = {{0.3, 0.3}};
  s.free = {{{0.0, 0.3}, {0.29, 0.3}}};
  for (int i = 0; i < 10; ++i) g.insert(s);  // saturates at +348 and -199
  EXPECT_EQ(g.log_odds(12, 12), g.max_log_odds());
  OccupancyGrid replica;
  ASSERT_TRUE(apply_delta(make_delta(g, 0), replica));
  EXPECT_EQ(replica.log_odds(12, 12), 348);
  EXPECT_EQ(replica.log_odds(5, 12), -199);
  expect_same_cells(g, replica);
}

TEST(MapDelta, ReplicaOfAnotherCellSizeIsRefused) {
  OccupancyGrid replica(mapping::OccupancyGridConfig{.cell_m = 0.05});
  EXPECT_FALSE(apply_delta(make_delta(sample_grid(), 0), replica));
  EXPECT_EQ(replica.known_cells(), 0);
}

TEST(MapDelta, SerializeParseRoundTripAndRejectsDamage) {
  const MapDelta d = make_delta(sample_grid(), 0);
  const auto raw = serialize(d);
  EXPECT_EQ(raw.size(), 16u + d.patches.size() * (12u + 64u * 64u * 2u));
  const auto back = parse_delta(raw.data(), raw.size());
  ASSERT_TRUE(back);
  EXPECT_EQ(*back, d);
  for (std::size_t cut : {std::size_t{0}, std::size_t{15}, std::size_t{20}, raw.size() - 1})
    EXPECT_FALSE(parse_delta(raw.data(), cut)) << cut;
  auto longer = raw;
  longer.push_back(0);
  EXPECT_FALSE(parse_delta(longer.data(), longer.size()));
}

// The cells of a delta are written and read in bulk (WireWriter::i16s, WireCursor::i16s): the
// bytes are those of one i16() per value, little-endian, and a short buffer reads nothing.
TEST(MapDelta, BulkCellsAreTheBytesOfOneValueAtATime) {
  const std::vector<std::int16_t> v{0, 1, -1, 255, 256, -32768, 32767, -200};
  WireWriter one, bulk;
  one.u8(7);
  bulk.u8(7);
  for (std::int16_t x : v) one.i16(x);
  bulk.i16s(v.data(), v.size());
  const std::vector<std::uint8_t> a = one.take(), b = bulk.take();
  ASSERT_EQ(b.size(), 1u + 2u * v.size());
  EXPECT_EQ(a, b);
  EXPECT_EQ(b[3], 0x01);  // 1, low byte first
  EXPECT_EQ(b[5], 0xff);  // -1
  EXPECT_EQ(b[6], 0xff);
  WireCursor c(b.data(), b.size());
  EXPECT_EQ(c.u8(), 7);
  std::vector<std::int16_t> back(v.size(), 99);
  ASSERT_TRUE(c.i16s(back.data(), back.size()));
  EXPECT_EQ(back, v);
  EXPECT_TRUE(c.done());
  WireCursor short_by_one(b.data(), b.size() - 1);
  short_by_one.u8();
  std::vector<std::int16_t> none(v.size(), 99);
  EXPECT_FALSE(short_by_one.i16s(none.data(), none.size()));
  EXPECT_TRUE(short_by_one.failed());
  EXPECT_EQ(none, std::vector<std::int16_t>(v.size(), 99));
  EXPECT_EQ(short_by_one.remaining(), 2u * v.size() - 1);
}

TEST(MapDelta, CompressionShrinksSparseDeltas) {
  const MapDelta d = make_delta(sample_grid(), 0);
  const auto raw = serialize(d);
  const auto z = compress_bytes(raw);
  // Two beams in 64 x 64 chunks: almost every cell is 0.
  EXPECT_LT(z.size() * 20, raw.size());
  const auto back = decompress_bytes(z.data(), z.size(), raw.size());
  ASSERT_TRUE(back);
  EXPECT_EQ(*back, raw);
  // One byte short of the output: refused, not truncated silently.
  EXPECT_FALSE(decompress_bytes(z.data(), z.size(), raw.size() - 1));
  EXPECT_FALSE(decompress_bytes(z.data(), z.size() - 1, raw.size()));
  const std::vector<std::uint8_t> junk{1, 2, 3, 4, 5, 6};
  EXPECT_FALSE(decompress_bytes(junk.data(), junk.size(), 1000));
}

// compress_bytes keeps one zlib stream per thread and resets it between blobs: each blob must be
// the bytes zlib's one-shot compress2 gives, whatever was compressed (or failed to inflate)
// before it and at whichever level.
TEST(MapDelta, ReusedStreamsGiveTheBytesOfOneShotZlib) {
  Rng rng(11);
  const std::vector<std::uint8_t> junk{7, 7, 7, 1, 2, 3};
  for (int round = 0; round < 12; ++round) {
    std::vector<std::uint8_t> raw(static_cast<std::size_t>(50 + round * 997));
    for (std::size_t i = 0; i < raw.size(); ++i)
      raw[i] = round % 3 == 0 ? static_cast<std::uint8_t>(rng.uniform(0.0, 255.0))
                              : static_cast<std::uint8_t>(i % 64 < 60 ? 0 : i & 0xff);
    const int level = round % 4 == 3 ? 1 : 6;
    uLongf n = compressBound(static_cast<uLong>(raw.size()));
    std::vector<std::uint8_t> one_shot(n);
    ASSERT_EQ(compress2(one_shot.data(), &n, raw.data(), static_cast<uLong>(raw.size()), level),
              Z_OK);
    one_shot.resize(n);
    const std::vector<std::uint8_t> z = compress_bytes(raw, level);
    EXPECT_EQ(z, one_shot) << "round " << round << ", level " << level;
    EXPECT_FALSE(decompress_bytes(junk.data(), junk.size(), 1000));
    EXPECT_FALSE(decompress_bytes(z.data(), z.size() / 2, raw.size()));
    const auto back = decompress_bytes(z.data(), z.size(), raw.size());
    ASSERT_TRUE(back) << "round " << round;
    EXPECT_EQ(*back, raw);
  }
}

TEST(MapDelta, FragmentsFitThePacketAndReassembleInAnyOrder) {
  // A busier grid: 200 random beams, so the compressed delta needs several 250-byte packets.
  OccupancyGrid g;
  Rng rng(3);
  ScanUpdate s;
  for (int i = 0; i < 200; ++i) {
    const Vec2 a{rng.uniform(-2, 2), rng.uniform(-2, 2)}, b{rng.uniform(-2, 2), rng.uniform(-2, 2)};
    s.hits.push_back(b);
    s.free.push_back({a, b});
  }
  g.insert(s);
  const MapDelta d = make_delta(g, 0);
  const auto frags = fragment_delta(d, kEspNowPacketBytes);
  ASSERT_GT(frags.size(), 3u);
  DecodeStats ds;
  std::vector<MapFragment> received;
  for (std::size_t i = 0; i < frags.size(); ++i) {
    const auto bytes = encode({1, static_cast<std::uint32_t>(i), frags[i]});
    EXPECT_LE(bytes.size(), kEspNowPacketBytes);
    const auto p = decode(bytes, kEspNowPacketBytes, ds);
    ASSERT_TRUE(p);
    received.push_back(std::get<MapFragment>(p->payload));
  }
  std::reverse(received.begin(), received.end());
  std::swap(received[0], received[2]);
  DeltaReassembler r;
  std::optional<MapDelta> out;
  for (std::size_t i = 0; i < received.size(); ++i) {
    out = r.add(1, received[i], 0.0);
    if (i + 1 < received.size()) {
      EXPECT_FALSE(out);
    }
  }
  ASSERT_TRUE(out);
  EXPECT_EQ(*out, d);
  OccupancyGrid replica;
  ASSERT_TRUE(apply_delta(*out, replica));
  expect_same_cells(g, replica);
  EXPECT_EQ(r.stats().completed, 1);
  EXPECT_EQ(r.pending(), 0u);
  // A late duplicate of a delivered delta is counted, not reassembled again.
  EXPECT_FALSE(r.add(1, received[0], 0.1));
  EXPECT_EQ(r.stats().duplicates, 1);
  EXPECT_EQ(r.pending(), 0u);
}

TEST(MapDelta, PacketSizeIsConfigurable) {
  const MapDelta d = make_delta(sample_grid(), 0);
  for (std::size_t size : {std::size_t{31}, std::size_t{64}, std::size_t{1400}}) {
    const auto frags = fragment_delta(d, size);
    for (const auto& f : frags) EXPECT_LE(encode({0, 0, f}).size(), size);
    DeltaReassembler r;
    std::optional<MapDelta> out;
    for (const auto& f : frags) out = r.add(0, f, 0.0);
    ASSERT_TRUE(out) << size;
    EXPECT_EQ(*out, d);
  }
  EXPECT_THROW(fragment_delta(d, 30), Error);  // 14 + 16 bytes of headers, no room for data
}

TEST(MapDelta, LostFragmentsTimeOutAndNewerDeltasPushOldOnesOut) {
  const MapDelta d = make_delta(sample_grid(), 0);
  const auto frags = fragment_delta(d, 64);
  ASSERT_GE(frags.size(), 2u);
  ReassemblyConfig cfg;
  cfg.timeout_s = 5.0;
  cfg.max_pending_per_sender = 2;
  DeltaReassembler r(cfg);
  // The first fragment only: pending until the timeout.
  EXPECT_FALSE(r.add(4, frags[0], 0.0));
  r.expire(5.0);
  EXPECT_EQ(r.pending(), 1u);
  r.expire(5.1);
  EXPECT_EQ(r.pending(), 0u);
  EXPECT_EQ(r.stats().abandoned, 1);
  // Three incomplete deltas of one sender, two kept: the oldest gives way.
  for (std::uint32_t v = 10; v < 13; ++v) {
    MapFragment f = frags[0];
    f.delta_version = v;
    EXPECT_FALSE(r.add(4, f, static_cast<double>(v)));
  }
  EXPECT_EQ(r.pending(), 2u);
  EXPECT_EQ(r.stats().abandoned, 2);
}

TEST(MapDelta, InconsistentAndCorruptFragmentsAreCounted) {
  const MapDelta d = make_delta(sample_grid(), 0);
  auto frags = fragment_delta(d, 64);
  ASSERT_GE(frags.size(), 2u);
  DeltaReassembler r;
  EXPECT_FALSE(r.add(1, frags[0], 0.0));
  EXPECT_FALSE(r.add(1, frags[0], 0.0));
  EXPECT_EQ(r.stats().duplicates, 1);
  MapFragment other = frags[1];
  other.count = static_cast<std::uint16_t>(other.count + 1);  // disagrees with fragment 0
  EXPECT_FALSE(r.add(1, other, 0.0));
  EXPECT_EQ(r.stats().inconsistent, 1);
  // A blob claiming more than the delta size limit is refused before anything is kept.
  MapFragment bomb = frags[0];
  bomb.delta_version = 99;
  bomb.blob_bytes = 5u << 20;
  EXPECT_FALSE(r.add(1, bomb, 0.0));
  EXPECT_EQ(r.stats().inconsistent, 2);
  // Every fragment present but one byte of the compressed data changed: corrupt, dropped.
  DeltaReassembler r2;
  frags[1].data[0] ^= 0xff;
  std::optional<MapDelta> out;
  for (const auto& f : frags) out = r2.add(1, f, 0.0);
  EXPECT_FALSE(out);
  EXPECT_EQ(r2.stats().corrupt, 1);
  EXPECT_EQ(r2.stats().completed, 0);
}

TEST(MapDelta, RandomFragmentsNeverCrashTheReassembler) {
  Rng rng(11);
  DeltaReassembler r;
  for (int i = 0; i < 5000; ++i) {
    MapFragment f;
    f.delta_version = static_cast<std::uint32_t>(rng.below(20));
    f.base_version = static_cast<std::uint32_t>(rng.below(2));
    f.count = static_cast<std::uint16_t>(1 + rng.below(3));
    f.index = static_cast<std::uint16_t>(rng.below(4));
    f.blob_bytes = static_cast<std::uint32_t>(rng.below(600));
    f.data.resize(rng.below(220));
    for (auto& b : f.data) b = static_cast<std::uint8_t>(rng.below(256));
    EXPECT_FALSE(r.add(static_cast<int>(rng.below(3)), f, i * 0.01));
  }
  const ReassemblyStats& s = r.stats();
  EXPECT_EQ(s.fragments, 5000);
  EXPECT_EQ(s.completed, 0);
  EXPECT_GT(s.inconsistent, 0);
}

}  // namespace
}  // namespace swarmmap::team

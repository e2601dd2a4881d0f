#include "team/packet.hpp"

#include <gtest/gtest.h>

#include "core/rng.hpp"

namespace swarmmap::team {
namespace {

std::vector<Packet> one_of_each() {
  std::vector<Member> members{{0, 10}, {3, 13}, {7, 17}};
  MapFragment f{42, 40, 1, 3, 500, {1, 2, 3, 250, 0, 9}};
  return {
      {5, 1, JoinRequest{15}},
      {0, 2, JoinAccept{4, 0, 9, members}},
      {3, 0xfffffffe, Heartbeat{4, 0, 3}},
      {0, 3, MemberList{4, 0, 10, members}},
      {0, 4, Drop{4, 0, 7}},
      {3, 5, MasterAnnounce{5, 3, 0}},
      {2, 6, f},
      {1, 7, Ack{PacketType::MapFragment, 42}},
      {2, 8, FrontierReport{-1500, 2750, {{10, -20, 1234, 65535}, {-3, 4, 0, 7}}}},
      {0, 9, FrontierAssignment{5, {{0, 100, -200}, {2, -7, 8}, {2, 9, 10}}}},
      {2, 10, PoseReport{-1234567, 89}},
  };
}

TEST(Packet, EveryTypeRoundTripsExactly) {
  DecodeStats st;
  for (const Packet& p : one_of_each()) {
    const auto bytes = encode(p);
    ASSERT_GE(bytes.size(), kHeaderBytes);
    EXPECT_EQ(bytes[0], kWireVersion);
    EXPECT_EQ(bytes[1], static_cast<std::uint8_t>(p.type()));
    const auto back = decode(bytes, kEspNowPacketBytes, st);
    ASSERT_TRUE(back) << "type " << static_cast<int>(p.type());
    EXPECT_EQ(*back, p);
  }
  EXPECT_EQ(st.ok, 11);
  EXPECT_EQ(st.bad(), 0);
}

TEST(Packet, HeaderLayoutIsLittleEndian) {
  const auto b = encode({0x0201, 0x06050403, Heartbeat{0x0a090807, 0x0c0b, 0x0e0d}});
  ASSERT_EQ(b.size(), kHeaderBytes + 8);
  const std::vector<std::uint8_t> head{1, 3, 0x01, 0x02, 0x03, 0x04, 0x05, 0x06, 8, 0};
  EXPECT_EQ(std::vector<std::uint8_t>(b.begin(), b.begin() + 10), head);
  const std::vector<std::uint8_t> body{7, 8, 9, 10, 11, 12, 13, 14};
  EXPECT_EQ(std::vector<std::uint8_t>(b.begin() + 14, b.end()), body);
  // The CRC covers bytes 0..9 and the payload.
  std::uint32_t crc = crc32_of(b.data(), 10);
  crc = crc32_of(b.data() + 14, 8, crc);
  EXPECT_EQ(b[10] | (b[11] << 8) | (b[12] << 16) | (static_cast<std::uint32_t>(b[13]) << 24), crc);
  // zlib's CRC-32 of "123456789" is the standard check value.
  const std::uint8_t digits[] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
  EXPECT_EQ(crc32_of(digits, 9), 0xCBF43926u);
}

TEST(Packet, EveryTruncationIsCountedTruncated) {
  DecodeStats st;
  int n = 0;
  for (const Packet& p : one_of_each()) {
    const auto bytes = encode(p);
    for (std::size_t len = 0; len < bytes.size(); ++len, ++n)
      EXPECT_FALSE(decode(bytes.data(), len, kEspNowPacketBytes, st));
  }
  EXPECT_EQ(st.truncated, n);
  EXPECT_EQ(st.bad(), n);
  EXPECT_EQ(st.ok, 0);
}

TEST(Packet, OversizedIsCountedOversized) {
  DecodeStats st;
  MapFragment f{1, 0, 0, 1, 300, std::vector<std::uint8_t>(300, 7)};
  const auto big = encode({1, 1, f});
  EXPECT_EQ(big.size(), 14u + 16u + 300u);
  EXPECT_FALSE(decode(big, kEspNowPacketBytes, st));
  EXPECT_EQ(st.oversized, 1);
  // The same packet is fine where packets may be larger.
  EXPECT_TRUE(decode(big, 400, st));
  std::vector<std::uint8_t> huge(100000, 1);
  EXPECT_FALSE(decode(huge, kEspNowPacketBytes, st));
  EXPECT_EQ(st.oversized, 2);
  EXPECT_EQ(st.ok, 1);
}

TEST(Packet, VersionTypeChecksumAndTrailingBytes) {
  DecodeStats st;
  auto b = encode({2, 9, Heartbeat{1, 0, 2}});
  auto v = b;
  v[0] = 2;
  EXPECT_FALSE(decode(v, 250, st));
  EXPECT_EQ(st.unknown_version, 1);
  auto c = b;
  c[15] ^= 0x10;  // one flipped payload bit
  EXPECT_FALSE(decode(c, 250, st));
  EXPECT_EQ(st.bad_checksum, 1);
  auto h = b;
  h[3] ^= 0x01;  // one flipped sender bit
  EXPECT_FALSE(decode(h, 250, st));
  EXPECT_EQ(st.bad_checksum, 2);
  // An unknown type with a valid checksum: a future message type this version does not know.
  for (std::uint8_t type : {std::uint8_t{0}, std::uint8_t{12}, std::uint8_t{255}}) {
    auto t = b;
    t[1] = type;
    std::uint32_t crc = crc32_of(t.data(), 10);
    crc = crc32_of(t.data() + 14, t.size() - 14, crc);
    for (int i = 0; i < 4; ++i) t[10 + i] = static_cast<std::uint8_t>(crc >> (8 * i));
    EXPECT_FALSE(decode(t, 250, st));
  }
  EXPECT_EQ(st.unknown_type, 3);
  auto tail = b;
  tail.push_back(0);  // a byte after the payload the header counts
  EXPECT_FALSE(decode(tail, 250, st));
  EXPECT_EQ(st.malformed, 1);
  EXPECT_EQ(st.ok, 0);
  EXPECT_EQ(st.total(), 7);
}

// A payload of the right type that does not parse, behind a valid header and checksum.
std::vector<std::uint8_t> with_payload(PacketType type, std::vector<std::uint8_t> payload) {
  std::vector<std::uint8_t> b{kWireVersion, static_cast<std::uint8_t>(type), 1, 0, 0, 0, 0, 0};
  b.push_back(static_cast<std::uint8_t>(payload.size()));
  b.push_back(static_cast<std::uint8_t>(payload.size() >> 8));
  std::uint32_t crc = crc32_of(b.data(), 10);
  crc = crc32_of(payload.data(), payload.size(), crc);
  for (int i = 0; i < 4; ++i) b.push_back(static_cast<std::uint8_t>(crc >> (8 * i)));
  b.insert(b.end(), payload.begin(), payload.end());
  return b;
}

TEST(Packet, PayloadsThatDoNotParseAreMalformed) {
  DecodeStats st;
  const std::vector<std::vector<std::uint8_t>> bad_payloads[] = {
      {{}, {1}, {1, 2, 3}},                    // JoinRequest: 2 bytes
      {{1, 0, 0, 0, 0, 0, 2, 0, 1, 0, 1, 0}},  // JoinAccept: 2 members, bytes for 1
      {{1, 0, 0, 0, 0, 0, 0}},                 // Heartbeat: 7 of 8 bytes
  };
  const PacketType types[] = {PacketType::JoinRequest, PacketType::JoinAccept,
                              PacketType::Heartbeat};
  int n = 0;
  for (int k = 0; k < 3; ++k)
    for (const auto& p : bad_payloads[k]) {
      EXPECT_FALSE(decode(with_payload(types[k], p), 250, st));
      ++n;
    }
  // Fragments: index not below count; count 0; no data; more data than the whole blob.
  const std::vector<std::vector<std::uint8_t>> frags{
      {1, 0, 0, 0, 0, 0, 0, 0, 3, 0, 3, 0, 9, 0, 0, 0, 5},
      {1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 9, 0, 0, 0, 5},
      {1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 9, 0, 0, 0},
      {1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 1, 0, 0, 0, 5, 6},
  };
  for (const auto& p : frags) {
    EXPECT_FALSE(decode(with_payload(PacketType::MapFragment, p), 250, st));
    ++n;
  }
  // A pose report one byte short.
  EXPECT_FALSE(decode(with_payload(PacketType::PoseReport, {1, 0, 0, 0, 2, 0, 0}), 250, st));
  ++n;
  // An ack of an unknown type.
  EXPECT_FALSE(decode(with_payload(PacketType::Ack, {0, 1, 0, 0, 0}), 250, st));
  ++n;
  EXPECT_EQ(st.malformed, n);
  EXPECT_EQ(st.bad(), n);
}

TEST(Packet, FrontierPayloadsThatDoNotParseAreMalformed) {
  DecodeStats st;
  // FrontierReport: x, y, a count of 2 but one candidate's bytes; a count of 0 with a stray
  // byte; cut inside the position.
  std::vector<std::uint8_t> one(9 + 12, 0);
  one[8] = 2;
  std::vector<std::uint8_t> stray(9 + 1, 0);
  const std::vector<std::vector<std::uint8_t>> reports{one, stray, {1, 2, 3, 4, 5}};
  for (const auto& p : reports)
    EXPECT_FALSE(decode(with_payload(PacketType::FrontierReport, p), 250, st));
  // FrontierAssignment: a count of 3 with two targets; no count; a target cut short.
  std::vector<std::uint8_t> two(5 + 20, 0);
  two[4] = 3;
  std::vector<std::uint8_t> cut(5 + 9, 0);
  cut[4] = 1;
  const std::vector<std::vector<std::uint8_t>> assigns{two, {5, 0, 0, 0}, cut};
  for (const auto& p : assigns)
    EXPECT_FALSE(decode(with_payload(PacketType::FrontierAssignment, p), 250, st));
  EXPECT_EQ(st.malformed, 6);
  EXPECT_EQ(st.bad(), 6);
  EXPECT_EQ(st.ok, 0);
  // A full packet of each fits 250 bytes and decodes; one more entry does not fit.
  EXPECT_EQ(max_report_candidates(250), 18u);  // (250 - 14 - 9) / 12
  EXPECT_EQ(max_assigned_targets(250), 23u);   // (250 - 14 - 5) / 10
  FrontierReport r;
  r.candidates.assign(18, {1, 2, 3, 4});
  FrontierAssignment a{1, std::vector<AssignedTarget>(23, {1, 2, 3})};
  EXPECT_TRUE(decode(encode({1, 1, r}), 250, st));
  EXPECT_TRUE(decode(encode({1, 2, a}), 250, st));
  r.candidates.push_back({});
  a.targets.push_back({});
  EXPECT_FALSE(decode(encode({1, 3, r}), 250, st));
  EXPECT_FALSE(decode(encode({1, 4, a}), 250, st));
  EXPECT_EQ(st.oversized, 2);
  EXPECT_EQ(max_report_candidates(22), 0u);
}

TEST(Packet, ThousandsOfRandomPacketsAreCountedBadAndNeverCrash) {
  Rng rng(20261216);
  DecodeStats st;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    std::vector<std::uint8_t> b(rng.below(400));
    for (auto& x : b) x = static_cast<std::uint8_t>(rng.below(256));
    // Half of them start like this version's packets, so the later checks see them too.
    if (i % 2 == 0 && !b.empty()) b[0] = kWireVersion;
    EXPECT_FALSE(decode(b, kEspNowPacketBytes, st));
  }
  EXPECT_EQ(st.total(), n);
  EXPECT_EQ(st.ok, 0);
  EXPECT_GT(st.oversized, 0);
  EXPECT_GT(st.truncated, 0);
  EXPECT_GT(st.unknown_version, 0);
  EXPECT_GT(st.bad_checksum, 0);
}

TEST(Packet, RandomCorruptionOfValidPacketsIsNeverAccepted) {
  // Every packet type with 1 to 3 random bytes changed: the CRC-32 catches each (it detects
  // every burst of up to 32 bits; three scattered bytes are missed with probability ~2^-32).
  Rng rng(7);
  DecodeStats st;
  int n = 0;
  for (int round = 0; round < 2000; ++round)
    for (const Packet& p : one_of_each()) {
      auto b = encode(p);
      const int flips = 1 + static_cast<int>(rng.below(3));
      for (int k = 0; k < flips; ++k)
        b[rng.below(b.size())] ^= static_cast<std::uint8_t>(1 + rng.below(255));
      if (b == encode(p)) continue;  // two flips cancelled
      ++n;
      EXPECT_FALSE(decode(b, kEspNowPacketBytes, st));
    }
  EXPECT_EQ(st.ok, 0);
  EXPECT_EQ(st.total(), n);
}

TEST(Packet, MemberListsFitThePacketSize) {
  EXPECT_EQ(max_members(250), 56u);  // (250 - 14 - 10) / 4
  std::vector<Member> m;
  for (std::uint16_t i = 0; i < 56; ++i) m.push_back({i, static_cast<std::uint16_t>(100 + i)});
  const auto b = encode({0, 0, MemberList{1, 0, 1, m}});
  EXPECT_LE(b.size(), 250u);
  DecodeStats st;
  const auto back = decode(b, 250, st);
  ASSERT_TRUE(back);
  EXPECT_EQ(std::get<MemberList>(back->payload).members, m);
  EXPECT_EQ(max_fragment_data(250), 220u);  // 250 - 14 - 16
  EXPECT_EQ(max_fragment_data(30), 0u);
}

}  // namespace
}  // namespace swarmmap::team

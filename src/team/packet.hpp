// The team's versioned wire format (docs/team.md has the byte layout): every team message is one
// packet of bytes, the way an ESP-NOW or serial radio carries it. A packet is a 14-byte header
// (version, type, sender, sequence number, payload length, CRC-32) and a typed payload, all
// little-endian. decode() takes any bytes from the radio: a packet that is truncated, oversized,
// corrupted, of an unknown version or type, or whose payload does not parse is counted in
// DecodeStats and dropped (nullopt); it never throws and never reads past the end.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <variant>
#include <vector>

namespace swarmmap::team {

/// The wire format's version; a packet of another version is dropped (counted unknown_version).
inline constexpr std::uint8_t kWireVersion = 1;
/// Header bytes before the payload.
inline constexpr std::size_t kHeaderBytes = 14;
/// ESP-NOW's largest frame payload (Espressif ESP-NOW guide: 250 bytes): the default packet size.
inline constexpr std::size_t kEspNowPacketBytes = 250;

enum class PacketType : std::uint8_t {
  JoinRequest = 1,
  JoinAccept = 2,
  Heartbeat = 3,
  MemberList = 4,
  Drop = 5,
  MasterAnnounce = 6,
  MapFragment = 7,
  Ack = 8,
  FrontierReport = 9,
  FrontierAssignment = 10,
  PoseReport = 11,
};

/// A member of the star: robot id and its transport address.
struct Member {
  std::uint16_t id = 0;
  std::uint16_t address = 0;
  bool operator==(const Member&) const = default;
};

/// "Let me in": sent by a robot looking for a star (broadcast) or joining a known master.
struct JoinRequest {
  std::uint16_t address = 0;  ///< where the sender receives
  bool operator==(const JoinRequest&) const = default;
};
/// The master's answer to a join request: the star as the master knows it.
struct JoinAccept {
  std::uint32_t term = 0;  ///< the master's term (increases with every election)
  std::uint16_t master = 0;
  std::uint16_t list_version = 0;  ///< +1 with every change of the master's list in this term
  std::vector<Member> members;     ///< master included, by id
  bool operator==(const JoinAccept&) const = default;
};
/// "I am alive": the master broadcasts it, members send it to their master. (term,
/// list_version) name the member list the sender holds, so a master can resend its list to a
/// member whose copy is stale (a lost MemberList).
struct Heartbeat {
  std::uint32_t term = 0;          ///< the term of the sender's list (0: it has none)
  std::uint16_t master = 0;        ///< the master the sender follows (itself for the master)
  std::uint16_t list_version = 0;  ///< the version of the sender's member list
  bool operator==(const Heartbeat&) const = default;
};
/// The master's member list, broadcast when it changes.
struct MemberList {
  std::uint32_t term = 0;
  std::uint16_t master = 0;
  std::uint16_t list_version = 0;
  std::vector<Member> members;
  bool operator==(const MemberList&) const = default;
};
/// The master tells all that a silent robot was dropped.
struct Drop {
  std::uint32_t term = 0;
  std::uint16_t master = 0;
  std::uint16_t dropped = 0;
  bool operator==(const Drop&) const = default;
};
/// A robot announces that it is master (after an election, or a master stepping down names the
/// master its star merges into).
struct MasterAnnounce {
  std::uint32_t term = 0;
  std::uint16_t master = 0;           ///< the new master
  std::uint16_t previous_master = 0;  ///< whom it replaces (itself when none)
  bool operator==(const MasterAnnounce&) const = default;
};
/// One fragment of a compressed map delta (team/map_delta.hpp); `data` is the rest of the payload.
struct MapFragment {
  std::uint32_t delta_version = 0;  ///< the sender's map version this delta brings the receiver to
  std::uint32_t base_version = 0;   ///< the version it starts from (the last acknowledged)
  std::uint16_t index = 0;          ///< 0 .. count - 1
  std::uint16_t count = 0;          ///< >= 1
  std::uint32_t blob_bytes = 0;     ///< the whole compressed delta's length
  std::vector<std::uint8_t> data;
  bool operator==(const MapFragment&) const = default;
};
/// Acknowledges a packet type's item: for MapFragment, a map delta fully received.
struct Ack {
  PacketType of = PacketType::MapFragment;
  std::uint32_t value = 0;  ///< for MapFragment: the delta_version received
  bool operator==(const Ack&) const = default;
};

/// A frontier a robot can drive to, as it reports it (common frame, millimetres).
struct FrontierCandidateWire {
  std::int32_t x_mm = 0, y_mm = 0;  ///< the frontier's goal cell (common frame, mm)
  std::uint16_t gain_cm2 = 0;       ///< its information gain (cm^2 of unknown area; saturates)
  std::uint16_t cost_cm = 0;        ///< the robot's path cost to it (cm; saturates)
  bool operator==(const FrontierCandidateWire&) const = default;
};
/// A member tells its master where it is and which frontiers it sees (coordinated exploration,
/// team/frontier_allocation.hpp): at most max_report_candidates(packet_bytes) of them.
struct FrontierReport {
  std::int32_t x_mm = 0, y_mm = 0;  ///< the robot's estimated position (common frame, mm)
  std::vector<FrontierCandidateWire> candidates;
  bool operator==(const FrontierReport&) const = default;
};
/// One target the master assigned: robot `robot` is to visit (x_mm, y_mm) (common frame).
struct AssignedTarget {
  std::uint16_t robot = 0;
  std::int32_t x_mm = 0, y_mm = 0;
  bool operator==(const AssignedTarget&) const = default;
};
/// The master's frontier allocation, broadcast: every robot's targets, each robot's in the
/// order it is to visit them (the ACS tour); a robot steers clear of the others' targets.
struct FrontierAssignment {
  std::uint32_t term = 0;  ///< the master's term (an assignment of an older term is stale)
  std::vector<AssignedTarget> targets;
  bool operator==(const FrontierAssignment&) const = default;
};

/// A member tells its master where it stands (its own frame, mm), so that the master's MLIF
/// body layer (team/mlif.hpp) knows where teammates' bodies were.
struct PoseReport {
  std::int32_t x_mm = 0;
  std::int32_t y_mm = 0;
  bool operator==(const PoseReport&) const = default;
};

/// The payloads, in PacketType order (index + 1 = type).
using Payload = std::variant<JoinRequest, JoinAccept, Heartbeat, MemberList, Drop, MasterAnnounce,
                             MapFragment, Ack, FrontierReport, FrontierAssignment, PoseReport>;

struct Packet {
  std::uint16_t sender = 0;    ///< robot id
  std::uint32_t sequence = 0;  ///< per sender, +1 per packet (wraps)
  Payload payload;
  PacketType type() const { return static_cast<PacketType>(payload.index() + 1); }
  bool operator==(const Packet&) const = default;
};

/// The packet as bytes (header with version kWireVersion and CRC-32, then the payload). Member
/// lists longer than max_members(packet_bytes) do not fit one packet: the caller splits them.
std::vector<std::uint8_t> encode(const Packet& packet);

/// How many members a JoinAccept or MemberList can carry in a packet of `packet_bytes`.
std::size_t max_members(std::size_t packet_bytes);
/// How many candidates a FrontierReport, and how many targets a FrontierAssignment, carries in
/// a packet of `packet_bytes` (at most 255: the count is one byte).
std::size_t max_report_candidates(std::size_t packet_bytes);
std::size_t max_assigned_targets(std::size_t packet_bytes);
/// The most map-delta bytes a MapFragment carries in a packet of `packet_bytes` (0 if none fit).
std::size_t max_fragment_data(std::size_t packet_bytes);

/// What the decoder saw, one counter per outcome (every packet lands in exactly one).
struct DecodeStats {
  std::int64_t ok = 0;
  std::int64_t truncated = 0;        ///< shorter than the header or than its payload length
  std::int64_t oversized = 0;        ///< longer than the packet size
  std::int64_t unknown_version = 0;  ///< version byte not kWireVersion
  std::int64_t bad_checksum = 0;     ///< CRC-32 mismatch (corrupted)
  std::int64_t unknown_type = 0;     ///< type byte not a PacketType
  std::int64_t malformed = 0;        ///< trailing bytes, or a payload that does not parse
  std::int64_t bad() const {
    return truncated + oversized + unknown_version + bad_checksum + unknown_type + malformed;
  }
  std::int64_t total() const { return ok + bad(); }
};

/// Decodes one packet of at most `packet_bytes`; counts the outcome in `stats`. Never throws.
std::optional<Packet> decode(const std::uint8_t* data, std::size_t size, std::size_t packet_bytes,
                             DecodeStats& stats) noexcept;
inline std::optional<Packet> decode(const std::vector<std::uint8_t>& bytes,
                                    std::size_t packet_bytes, DecodeStats& stats) noexcept {
  return decode(bytes.data(), bytes.size(), packet_bytes, stats);
}

/// CRC-32 (zlib's, ISO-HDLC polynomial) of a byte range, continuing from `crc`.
std::uint32_t crc32_of(const std::uint8_t* data, std::size_t size, std::uint32_t crc = 0);

}  // namespace swarmmap::team

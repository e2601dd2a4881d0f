#include "team/packet.hpp"

#include <zlib.h>

#include <type_traits>

#include "team/wire.hpp"

namespace swarmmap::team {

namespace {

constexpr std::size_t kCrcOffset = 10;       // header: version type sender seq length | crc
constexpr std::size_t kMemberBytes = 4;      // id u16, address u16
constexpr std::size_t kListFixedBytes = 10;  // term u32, master u16, version u16, count u16
constexpr std::size_t kFragmentFixedBytes = 16;
constexpr std::size_t kReportFixedBytes = 9;  // x_mm i32, y_mm i32, count u8
constexpr std::size_t kCandidateBytes = 12;   // x_mm i32, y_mm i32, gain_cm2 u16, cost_cm u16
constexpr std::size_t kAssignFixedBytes = 5;  // term u32, count u8
constexpr std::size_t kTargetBytes = 10;      // robot u16, x_mm i32, y_mm i32

void write_members(WireWriter& w, const std::vector<Member>& members) {
  w.u16(static_cast<std::uint16_t>(members.size()));
  for (const Member& m : members) {
    w.u16(m.id);
    w.u16(m.address);
  }
}

bool read_members(WireCursor& c, std::vector<Member>& out) {
  const std::uint16_t n = c.u16();
  if (c.failed() || c.remaining() != static_cast<std::size_t>(n) * kMemberBytes) return false;
  out.resize(n);
  for (Member& m : out) {
    m.id = c.u16();
    m.address = c.u16();
  }
  return !c.failed();
}

void write_payload(WireWriter& w, const Payload& p) {
  std::visit(
      [&w](const auto& m) {
        using T = std::decay_t<decltype(m)>;
        if constexpr (std::is_same_v<T, JoinRequest>) {
          w.u16(m.address);
        } else if constexpr (std::is_same_v<T, JoinAccept> || std::is_same_v<T, MemberList>) {
          w.u32(m.term);
          w.u16(m.master);
          w.u16(m.list_version);
          write_members(w, m.members);
        } else if constexpr (std::is_same_v<T, Heartbeat>) {
          w.u32(m.term);
          w.u16(m.master);
          w.u16(m.list_version);
        } else if constexpr (std::is_same_v<T, Drop>) {
          w.u32(m.term);
          w.u16(m.master);
          w.u16(m.dropped);
        } else if constexpr (std::is_same_v<T, MasterAnnounce>) {
          w.u32(m.term);
          w.u16(m.master);
          w.u16(m.previous_master);
        } else if constexpr (std::is_same_v<T, MapFragment>) {
          w.u32(m.delta_version);
          w.u32(m.base_version);
          w.u16(m.index);
          w.u16(m.count);
          w.u32(m.blob_bytes);
          w.bytes(m.data.data(), m.data.size());
        } else if constexpr (std::is_same_v<T, Ack>) {
          w.u8(static_cast<std::uint8_t>(m.of));
          w.u32(m.value);
        } else if constexpr (std::is_same_v<T, FrontierReport>) {
          w.i32(m.x_mm);
          w.i32(m.y_mm);
          w.u8(static_cast<std::uint8_t>(m.candidates.size()));
          for (const FrontierCandidateWire& c : m.candidates) {
            w.i32(c.x_mm);
            w.i32(c.y_mm);
            w.u16(c.gain_cm2);
            w.u16(c.cost_cm);
          }
        } else if constexpr (std::is_same_v<T, FrontierAssignment>) {
          w.u32(m.term);
          w.u8(static_cast<std::uint8_t>(m.targets.size()));
          for (const AssignedTarget& t : m.targets) {
            w.u16(t.robot);
            w.i32(t.x_mm);
            w.i32(t.y_mm);
          }
        } else if constexpr (std::is_same_v<T, PoseReport>) {
          w.u32(static_cast<std::uint32_t>(m.x_mm));
          w.u32(static_cast<std::uint32_t>(m.y_mm));
        }
      },
      p);
}

// The payload of a packet of type `type` (1 .. 11), or nullopt when it does not parse exactly.
std::optional<Payload> read_payload(std::uint8_t type, const std::uint8_t* data, std::size_t n) {
  WireCursor c(data, n);
  switch (static_cast<PacketType>(type)) {
    case PacketType::JoinRequest: {
      JoinRequest m;
      m.address = c.u16();
      if (c.done()) return m;
      return std::nullopt;
    }
    case PacketType::JoinAccept:
    case PacketType::MemberList: {
      JoinAccept m;
      m.term = c.u32();
      m.master = c.u16();
      m.list_version = c.u16();
      if (!read_members(c, m.members)) return std::nullopt;
      if (type == static_cast<std::uint8_t>(PacketType::JoinAccept)) return m;
      return MemberList{m.term, m.master, m.list_version, std::move(m.members)};
    }
    case PacketType::Heartbeat: {
      Heartbeat m;
      m.term = c.u32();
      m.master = c.u16();
      m.list_version = c.u16();
      if (c.done()) return m;
      return std::nullopt;
    }
    case PacketType::Drop: {
      Drop m;
      m.term = c.u32();
      m.master = c.u16();
      m.dropped = c.u16();
      if (c.done()) return m;
      return std::nullopt;
    }
    case PacketType::MasterAnnounce: {
      MasterAnnounce m;
      m.term = c.u32();
      m.master = c.u16();
      m.previous_master = c.u16();
      if (c.done()) return m;
      return std::nullopt;
    }
    case PacketType::MapFragment: {
      MapFragment m;
      m.delta_version = c.u32();
      m.base_version = c.u32();
      m.index = c.u16();
      m.count = c.u16();
      m.blob_bytes = c.u32();
      if (c.failed() || m.count == 0 || m.index >= m.count || c.remaining() == 0 ||
          c.remaining() > m.blob_bytes)
        return std::nullopt;
      const std::size_t k = c.remaining();
      const std::uint8_t* d = c.bytes(k);
      m.data.assign(d, d + k);
      return m;
    }
    case PacketType::Ack: {
      Ack m;
      const std::uint8_t of = c.u8();
      m.value = c.u32();
      if (!c.done() || of < 1 || of > std::variant_size_v<Payload>) return std::nullopt;
      m.of = static_cast<PacketType>(of);
      return m;
    }
    case PacketType::FrontierReport: {
      FrontierReport m;
      m.x_mm = c.i32();
      m.y_mm = c.i32();
      const std::uint8_t k = c.u8();
      // The count must account for every byte left, exactly.
      if (c.failed() || c.remaining() != static_cast<std::size_t>(k) * kCandidateBytes)
        return std::nullopt;
      m.candidates.resize(k);
      for (FrontierCandidateWire& f : m.candidates) {
        f.x_mm = c.i32();
        f.y_mm = c.i32();
        f.gain_cm2 = c.u16();
        f.cost_cm = c.u16();
      }
      if (c.done()) return m;
      return std::nullopt;
    }
    case PacketType::FrontierAssignment: {
      FrontierAssignment m;
      m.term = c.u32();
      const std::uint8_t k = c.u8();
      if (c.failed() || c.remaining() != static_cast<std::size_t>(k) * kTargetBytes)
        return std::nullopt;
      m.targets.resize(k);
      for (AssignedTarget& t : m.targets) {
        t.robot = c.u16();
        t.x_mm = c.i32();
        t.y_mm = c.i32();
      }
      if (c.done()) return m;
      return std::nullopt;
    }
    case PacketType::PoseReport: {
      PoseReport m;
      m.x_mm = static_cast<std::int32_t>(c.u32());
      m.y_mm = static_cast<std::int32_t>(c.u32());
      if (c.done()) return m;
      return std::nullopt;
    }
  }
  return std::nullopt;
}

}  // namespace

std::uint32_t crc32_of(const std::uint8_t* data, std::size_t size, std::uint32_t crc) {
  // zlib's crc32 takes uInt lengths; packets are far below 4 GiB, larger ranges go in pieces.
  uLong c = crc;
  while (size > 0) {
    const uInt piece = size > 0x40000000u ? 0x40000000u : static_cast<uInt>(size);
    c = ::crc32(c, data, piece);
    data += piece;
    size -= piece;
  }
  return static_cast<std::uint32_t>(c);
}

std::vector<std::uint8_t> encode(const Packet& packet) {
  WireWriter w;
  w.u8(kWireVersion);
  w.u8(static_cast<std::uint8_t>(packet.type()));
  w.u16(packet.sender);
  w.u32(packet.sequence);
  w.u16(0);  // payload length, patched below
  w.u32(0);  // CRC-32, patched below
  write_payload(w, packet.payload);
  std::vector<std::uint8_t> b = w.take();
  const std::size_t len = b.size() - kHeaderBytes;
  b[8] = static_cast<std::uint8_t>(len);
  b[9] = static_cast<std::uint8_t>(len >> 8);
  std::uint32_t crc = crc32_of(b.data(), kCrcOffset);
  crc = crc32_of(b.data() + kHeaderBytes, len, crc);
  for (int i = 0; i < 4; ++i) b[kCrcOffset + i] = static_cast<std::uint8_t>(crc >> (8 * i));
  return b;
}

std::size_t max_members(std::size_t packet_bytes) {
  if (packet_bytes < kHeaderBytes + kListFixedBytes) return 0;
  return std::min<std::size_t>((packet_bytes - kHeaderBytes - kListFixedBytes) / kMemberBytes,
                               0xffff);
}

std::size_t max_report_candidates(std::size_t packet_bytes) {
  if (packet_bytes < kHeaderBytes + kReportFixedBytes) return 0;
  return std::min<std::size_t>((packet_bytes - kHeaderBytes - kReportFixedBytes) / kCandidateBytes,
                               255);
}

std::size_t max_assigned_targets(std::size_t packet_bytes) {
  if (packet_bytes < kHeaderBytes + kAssignFixedBytes) return 0;
  return std::min<std::size_t>((packet_bytes - kHeaderBytes - kAssignFixedBytes) / kTargetBytes,
                               255);
}

std::size_t max_fragment_data(std::size_t packet_bytes) {
  if (packet_bytes <= kHeaderBytes + kFragmentFixedBytes) return 0;
  return std::min<std::size_t>(packet_bytes - kHeaderBytes - kFragmentFixedBytes,
                               0xffff - kFragmentFixedBytes);
}

std::optional<Packet> decode(const std::uint8_t* data, std::size_t size, std::size_t packet_bytes,
                             DecodeStats& stats) noexcept {
  if (size > packet_bytes) {
    ++stats.oversized;
    return std::nullopt;
  }
  // The version is checked before anything else: another version may lay its header out
  // differently, so nothing after the first byte means anything until it matches.
  if (size >= 1 && data[0] != kWireVersion) {
    ++stats.unknown_version;
    return std::nullopt;
  }
  if (size < kHeaderBytes) {
    ++stats.truncated;
    return std::nullopt;
  }
  WireCursor h(data, kHeaderBytes);
  h.u8();
  const std::uint8_t type = h.u8();
  Packet p;
  p.sender = h.u16();
  p.sequence = h.u32();
  const std::size_t len = h.u16();
  const std::uint32_t crc = h.u32();
  if (len > size - kHeaderBytes) {
    ++stats.truncated;
    return std::nullopt;
  }
  if (crc32_of(data + kHeaderBytes, len, crc32_of(data, kCrcOffset)) != crc) {
    ++stats.bad_checksum;
    return std::nullopt;
  }
  if (type < 1 || type > std::variant_size_v<Payload>) {
    ++stats.unknown_type;
    return std::nullopt;
  }
  if (len != size - kHeaderBytes) {  // bytes after the payload: not a packet this version wrote
    ++stats.malformed;
    return std::nullopt;
  }
  std::optional<Payload> body = read_payload(type, data + kHeaderBytes, len);
  if (!body) {
    ++stats.malformed;
    return std::nullopt;
  }
  p.payload = std::move(*body);
  ++stats.ok;
  return p;
}

}  // namespace swarmmap::team

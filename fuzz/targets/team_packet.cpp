// Team radio packets (docs/team.md): any bytes through the decoder, as they arrive from the air.
// The input is decoded as it is (mostly refused by the CRC) and again with its CRC-32 made right,
// so that the payload parsers are reached too. Properties: decode() never throws (it is noexcept:
// a throw would terminate); every input lands in exactly one counter; a packet that decodes
// encodes back to the same bytes; map fragments go through a reassembler (decompression with its
// size bound) that never trusts their counts and lengths.
#include <algorithm>
#include <vector>

#include "fuzz_support.hpp"
#include "team/map_delta.hpp"
#include "team/packet.hpp"

namespace {

using namespace swarmmap::team;

void check(const std::vector<std::uint8_t>& bytes, DeltaReassembler& reassembler, double now_s) {
  DecodeStats stats;
  const auto p = decode(bytes, kEspNowPacketBytes, stats);
  if (stats.total() != 1 || (p.has_value() != (stats.ok == 1))) __builtin_trap();
  if (!p) return;
  if (encode(*p) != bytes) __builtin_trap();
  if (const auto* f = std::get_if<MapFragment>(&p->payload)) reassembler.add(p->sender, *f, now_s);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // One reassembler per process, as a robot keeps one: fragments of different inputs meet.
  static DeltaReassembler reassembler;
  static double now_s = 0.0;
  now_s += 0.1;
  std::vector<std::uint8_t> bytes(data, data + size);
  check(bytes, reassembler, now_s);
  if (bytes.size() >= kHeaderBytes) {
    // Header: version(1) type(1) sender(2) sequence(4) length(2) crc(4), little-endian.
    const std::size_t length = bytes[8] | (std::size_t{bytes[9]} << 8);
    const std::size_t payload = std::min(length, bytes.size() - kHeaderBytes);
    const std::uint32_t crc =
        crc32_of(bytes.data() + kHeaderBytes, payload, crc32_of(bytes.data(), 10));
    for (int i = 0; i < 4; ++i) bytes[10 + i] = static_cast<std::uint8_t>(crc >> (8 * i));
    check(bytes, reassembler, now_s);
  }
  reassembler.expire(now_s);
  return 0;
}

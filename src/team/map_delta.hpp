// Map sharing by deltas: the log-odds cells of a robot's occupancy grid that changed since the
// version a teammate last acknowledged, as absolute values (so a delta applied twice, or over a
// newer base, does no harm), in patches of whole grid chunks (OccupancyGrid::changed_chunks_since).
// A delta is serialised little-endian, compressed with zlib (deflate; unknown cells are long runs
// of zeros) and cut into MapFragment packets that fit the radio's packet size; a DeltaReassembler
// on the receiving side puts the fragments of each (sender, version) back together, in any order,
// and decompresses them under a size limit. Bad fragments are counted and dropped, never thrown.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <tuple>
#include <vector>

#include "mapping/occupancy_grid.hpp"
#include "team/packet.hpp"

namespace swarmmap::team {

/// A rectangle of cells, row y0 first, each row x0 first; global cell indices of the grid.
struct CellPatch {
  std::int32_t x0 = 0, y0 = 0;
  std::uint16_t width = 0, height = 0;
  std::vector<std::int16_t> log_odds;  ///< width * height values (stored units, kLogOddsScale)
  bool operator==(const CellPatch&) const = default;
};

struct MapDelta {
  std::uint32_t version = 0;       ///< the sender grid's version the delta brings a replica to
  std::uint32_t base_version = 0;  ///< cells changed after this version are in the delta
  std::uint32_t cell_um = 0;       ///< the grid's cell edge in micrometres (replicas must match)
  std::vector<CellPatch> patches;
  bool operator==(const MapDelta&) const = default;
};

/// The cells of `grid` in every chunk changed after `since_version` (0: the whole known grid).
MapDelta make_delta(const mapping::OccupancyGrid& grid, std::uint64_t since_version);
/// Sets the replica's cells to the delta's values (a replica of the sender's grid, with the same
/// cell size and clamping limits: values are then exact). False, and nothing changed, when the
/// cell size differs.
bool apply_delta(const MapDelta& delta, mapping::OccupancyGrid& replica);

/// The delta as bytes (uncompressed) and back; parse is nullopt for bytes that do not parse.
std::vector<std::uint8_t> serialize(const MapDelta& delta);
std::optional<MapDelta> parse_delta(const std::uint8_t* data, std::size_t size) noexcept;

/// zlib deflate of bytes, and inflate with a limit on the output: nullopt when the input is not
/// a zlib stream or would inflate past `max_bytes` (a corrupted or hostile blob).
std::vector<std::uint8_t> compress_bytes(const std::vector<std::uint8_t>& raw, int level = 6);
std::optional<std::vector<std::uint8_t>> decompress_bytes(const std::uint8_t* data,
                                                          std::size_t size,
                                                          std::size_t max_bytes) noexcept;

/// The delta compressed and cut into fragments that each encode to at most `packet_bytes`
/// (Error when the packet size leaves no room for fragment data, or more than 65,535 fragments).
std::vector<MapFragment> fragment_delta(const MapDelta& delta, std::size_t packet_bytes);

struct ReassemblyConfig {
  std::size_t max_delta_bytes = 4u << 20;  ///< largest uncompressed delta accepted (bytes)
  int max_pending_per_sender = 4;          ///< incomplete deltas kept per sender (oldest dropped)
  double timeout_s = 10.0;                 ///< an incomplete delta older than this is dropped
};

struct ReassemblyStats {
  std::int64_t fragments = 0;     ///< fragments offered
  std::int64_t duplicates = 0;    ///< a fragment already held, of a delta delivered, or older
  std::int64_t inconsistent = 0;  ///< count, base or length disagreeing with earlier fragments
  std::int64_t completed = 0;     ///< deltas reassembled, inflated and parsed
  std::int64_t corrupt = 0;       ///< complete but not inflating or parsing
  std::int64_t abandoned = 0;     ///< incomplete and timed out or pushed out by newer ones
};

class DeltaReassembler {
 public:
  explicit DeltaReassembler(ReassemblyConfig config = {}) : cfg_(config) {}
  /// A fragment from `sender` received at now_s; the whole delta when this one completes it.
  std::optional<MapDelta> add(int sender, const MapFragment& f, double now_s);
  /// Drops incomplete deltas older than the timeout.
  void expire(double now_s);
  const ReassemblyStats& stats() const { return stats_; }
  std::size_t pending() const { return pending_.size(); }

 private:
  struct Pending {
    std::uint32_t base = 0, blob_bytes = 0;
    std::uint16_t count = 0;
    int have = 0;
    double first_s = 0.0;
    std::vector<std::vector<std::uint8_t>> parts;  ///< by index; empty = not yet received
  };
  ReassemblyConfig cfg_;
  using Key = std::tuple<int, std::uint32_t, std::uint32_t>;  ///< sender, version, base
  std::map<Key, Pending> pending_;
  /// By sender: the last delta delivered (version, base). A resend of that version from another
  /// base (the receiver could not use it) is a new delta.
  std::map<int, std::pair<std::uint32_t, std::uint32_t>> completed_;
  ReassemblyStats stats_;
};

}  // namespace swarmmap::team

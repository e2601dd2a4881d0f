#include "team/map_delta.hpp"

#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/error.hpp"
#include "team/wire.hpp"

namespace swarmmap::team {

namespace {
constexpr std::size_t kDeltaFixedBytes = 16;  // version, base, cell_um, patch count
constexpr std::size_t kPatchFixedBytes = 12;  // x0, y0, width, height

std::uint32_t cell_um_of(double cell_m) {
  return static_cast<std::uint32_t>(std::lround(cell_m * 1e6));
}
}  // namespace

MapDelta make_delta(const mapping::OccupancyGrid& grid, std::uint64_t since_version) {
  MapDelta d;
  d.version = static_cast<std::uint32_t>(grid.version());
  d.base_version = static_cast<std::uint32_t>(since_version);
  d.cell_um = cell_um_of(grid.cell_m());
  for (const mapping::CellBox& box : grid.changed_chunks_since(since_version)) {
    const Grid<std::int16_t> cells = grid.log_odds_window(box);
    CellPatch p;
    p.x0 = box.x0;
    p.y0 = box.y0;
    p.width = static_cast<std::uint16_t>(cells.width());
    p.height = static_cast<std::uint16_t>(cells.height());
    p.log_odds = cells.cells();
    d.patches.push_back(std::move(p));
  }
  return d;
}

bool apply_delta(const MapDelta& delta, mapping::OccupancyGrid& replica) {
  if (delta.cell_um != cell_um_of(replica.cell_m())) return false;
  // The grid adds log-odds (clamped), so setting a cell is adding the difference to its value.
  // The replica's cells under a patch are read as one window (not cell by cell: a master
  // applies every member's delta every fuse period).
  for (const CellPatch& p : delta.patches) {
    Grid<std::int16_t> diff =
        replica.log_odds_window({p.x0, p.y0, p.x0 + p.width, p.y0 + p.height});
    std::vector<std::int16_t>& d = diff.cells();
    for (std::size_t i = 0; i < d.size(); ++i)
      d[i] = static_cast<std::int16_t>(p.log_odds[i] - d[i]);
    replica.add_log_odds(p.x0, p.y0, diff);
  }
  return true;
}

std::vector<std::uint8_t> serialize(const MapDelta& d) {
  WireWriter w;
  std::size_t bytes = kDeltaFixedBytes;
  for (const CellPatch& p : d.patches) bytes += kPatchFixedBytes + 2 * p.log_odds.size();
  w.reserve(bytes);
  w.u32(d.version);
  w.u32(d.base_version);
  w.u32(d.cell_um);
  w.u32(static_cast<std::uint32_t>(d.patches.size()));
  for (const CellPatch& p : d.patches) {
    w.i32(p.x0);
    w.i32(p.y0);
    w.u16(p.width);
    w.u16(p.height);
    w.i16s(p.log_odds.data(), p.log_odds.size());
  }
  return w.take();
}

std::optional<MapDelta> parse_delta(const std::uint8_t* data, std::size_t size) noexcept {
  WireCursor c(data, size);
  MapDelta d;
  d.version = c.u32();
  d.base_version = c.u32();
  d.cell_um = c.u32();
  const std::uint32_t n = c.u32();
  if (c.failed() || d.cell_um == 0 || n > c.remaining() / kPatchFixedBytes) return std::nullopt;
  d.patches.resize(n);
  for (CellPatch& p : d.patches) {
    p.x0 = c.i32();
    p.y0 = c.i32();
    p.width = c.u16();
    p.height = c.u16();
    const std::size_t cells = static_cast<std::size_t>(p.width) * p.height;
    if (c.failed() || cells * 2 > c.remaining()) return std::nullopt;
    p.log_odds.resize(cells);
    if (!c.i16s(p.log_odds.data(), cells)) return std::nullopt;
  }
  if (!c.done()) return std::nullopt;
  return d;
}

namespace {
// One deflate and one inflate stream per thread, reset between blobs instead of set up and torn
// down for each: zlib's set-up allocates and clears its window and hash tables (about 270 KB
// for deflate), and with a delta every few steps per robot that was more than the compressing.
// A reset stream starts from the same state as a new one, so the bytes are the same.
struct Deflater {
  z_stream z{};
  int level = 0;
  bool ready = false;
  ~Deflater() {
    if (ready) deflateEnd(&z);
  }
  bool start(int lvl) {
    if (ready && level == lvl) return deflateReset(&z) == Z_OK;
    if (ready) deflateEnd(&z);
    z = z_stream{};
    ready = deflateInit(&z, lvl) == Z_OK;
    level = lvl;
    return ready;
  }
};

struct Inflater {
  z_stream z{};
  bool ready = false;
  ~Inflater() {
    if (ready) inflateEnd(&z);
  }
  bool start() {
    if (ready) return inflateReset(&z) == Z_OK;
    z = z_stream{};
    ready = inflateInit(&z) == Z_OK;
    return ready;
  }
};
}  // namespace

std::vector<std::uint8_t> compress_bytes(const std::vector<std::uint8_t>& raw, int level) {
  thread_local Deflater d;
  const auto fail = [&] {
    return Error("map delta: zlib deflate failed on " + std::to_string(raw.size()) + " bytes");
  };
  if (raw.size() > std::numeric_limits<uInt>::max() / 2 || !d.start(level)) throw fail();
  std::vector<std::uint8_t> out(deflateBound(&d.z, static_cast<uLong>(raw.size())));
  d.z.next_in = const_cast<Bytef*>(raw.data());
  d.z.avail_in = static_cast<uInt>(raw.size());
  d.z.next_out = out.data();
  d.z.avail_out = static_cast<uInt>(out.size());
  if (deflate(&d.z, Z_FINISH) != Z_STREAM_END) throw fail();
  out.resize(d.z.total_out);
  return out;
}

std::optional<std::vector<std::uint8_t>> decompress_bytes(const std::uint8_t* data,
                                                          std::size_t size,
                                                          std::size_t max_bytes) noexcept {
  // Inflate in steps into a buffer that grows up to max_bytes, so a blob that claims nothing
  // about its size still cannot make the receiver allocate without bound.
  thread_local Inflater inflater;
  if (!inflater.start()) return std::nullopt;
  z_stream& z = inflater.z;
  std::vector<std::uint8_t> out(
      std::min<std::size_t>(max_bytes, std::max<std::size_t>(size * 4, 256)));
  z.next_in = const_cast<Bytef*>(data);
  z.avail_in = static_cast<uInt>(size);
  int rc = Z_OK;
  while (true) {
    z.next_out = out.data() + z.total_out;
    z.avail_out = static_cast<uInt>(out.size() - z.total_out);
    rc = inflate(&z, Z_NO_FLUSH);
    if (rc == Z_STREAM_END) break;
    if (rc != Z_OK && rc != Z_BUF_ERROR) break;
    if (z.avail_out == 0) {
      if (out.size() >= max_bytes) {
        rc = Z_MEM_ERROR;
        break;
      }
      out.resize(std::min(max_bytes, out.size() * 2));
    } else if (z.avail_in == 0) {
      rc = Z_DATA_ERROR;  // input ended before the stream did
      break;
    }
  }
  const std::size_t produced = z.total_out;
  const bool whole = rc == Z_STREAM_END && z.avail_in == 0;
  if (!whole) return std::nullopt;
  out.resize(produced);
  return out;
}

std::vector<MapFragment> fragment_delta(const MapDelta& delta, std::size_t packet_bytes) {
  const std::size_t room = max_fragment_data(packet_bytes);
  if (room == 0)
    throw Error("map delta: a packet of " + std::to_string(packet_bytes) +
                " bytes leaves no room for map data (header and fragment fields take " +
                std::to_string(packet_bytes - room) + ")");
  const std::vector<std::uint8_t> blob = compress_bytes(serialize(delta));
  const std::size_t count = (blob.size() + room - 1) / room;
  if (count > 0xffff)
    throw Error("map delta: " + std::to_string(blob.size()) + " compressed bytes need " +
                std::to_string(count) + " fragments, more than 65535");
  std::vector<MapFragment> out(count);
  for (std::size_t i = 0; i < count; ++i) {
    MapFragment& f = out[i];
    f.delta_version = delta.version;
    f.base_version = delta.base_version;
    f.index = static_cast<std::uint16_t>(i);
    f.count = static_cast<std::uint16_t>(count);
    f.blob_bytes = static_cast<std::uint32_t>(blob.size());
    const std::size_t a = i * room, b = std::min(blob.size(), a + room);
    f.data.assign(blob.begin() + static_cast<std::ptrdiff_t>(a),
                  blob.begin() + static_cast<std::ptrdiff_t>(b));
  }
  return out;
}

std::optional<MapDelta> DeltaReassembler::add(int sender, const MapFragment& f, double now_s) {
  ++stats_.fragments;
  const Key key{sender, f.delta_version, f.base_version};
  if (auto done = completed_.find(sender);
      done != completed_.end() &&
      (f.delta_version < done->second.first ||
       (f.delta_version == done->second.first && f.base_version == done->second.second))) {
    ++stats_.duplicates;  // a late copy of a delta already delivered (or an older one)
    return std::nullopt;
  }
  auto it = pending_.find(key);
  if (it == pending_.end()) {
    // A blob longer than a complete delta may be, or shorter than its fragments: not ours.
    if (f.count == 0 || f.index >= f.count || f.blob_bytes > cfg_.max_delta_bytes ||
        f.data.size() > f.blob_bytes || f.blob_bytes > static_cast<std::size_t>(f.count) * 0xffff) {
      ++stats_.inconsistent;
      return std::nullopt;
    }
    // Keep at most max_pending_per_sender deltas in progress: the oldest gives way.
    int held = 0;
    auto oldest = pending_.end();
    for (auto p = pending_.lower_bound(Key{sender, 0, 0});
         p != pending_.end() && std::get<0>(p->first) == sender; ++p) {
      ++held;
      if (oldest == pending_.end() || p->second.first_s < oldest->second.first_s) oldest = p;
    }
    if (held >= cfg_.max_pending_per_sender && oldest != pending_.end()) {
      pending_.erase(oldest);
      ++stats_.abandoned;
    }
    Pending fresh;
    fresh.base = f.base_version;
    fresh.blob_bytes = f.blob_bytes;
    fresh.count = f.count;
    fresh.first_s = now_s;
    fresh.parts.resize(f.count);
    it = pending_.emplace(key, std::move(fresh)).first;
  }
  Pending& p = it->second;
  if (f.count != p.count || f.base_version != p.base || f.blob_bytes != p.blob_bytes ||
      f.index >= p.count || f.data.empty()) {
    ++stats_.inconsistent;
    return std::nullopt;
  }
  if (!p.parts[f.index].empty()) {
    ++stats_.duplicates;
    return std::nullopt;
  }
  p.parts[f.index] = f.data;
  if (++p.have < p.count) return std::nullopt;
  std::vector<std::uint8_t> blob;
  blob.reserve(p.blob_bytes);
  for (const auto& part : p.parts) blob.insert(blob.end(), part.begin(), part.end());
  const bool length_ok = blob.size() == p.blob_bytes;
  pending_.erase(it);
  std::optional<std::vector<std::uint8_t>> raw;
  if (length_ok) raw = decompress_bytes(blob.data(), blob.size(), cfg_.max_delta_bytes);
  std::optional<MapDelta> d;
  if (raw) d = parse_delta(raw->data(), raw->size());
  if (!d || d->version != f.delta_version || d->base_version != f.base_version) {
    ++stats_.corrupt;
    return std::nullopt;
  }
  ++stats_.completed;
  completed_[sender] = {f.delta_version, f.base_version};
  return d;
}

void DeltaReassembler::expire(double now_s) {
  for (auto it = pending_.begin(); it != pending_.end();) {
    if (now_s - it->second.first_s > cfg_.timeout_s) {
      it = pending_.erase(it);
      ++stats_.abandoned;
    } else {
      ++it;
    }
  }
}

}  // namespace swarmmap::team

#include "slam/carmen_log.hpp"

#include <bzlib.h>
#include <fmt/format.h>

#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string_view>

#include "core/error.hpp"
#include "core/open_failure.hpp"

namespace swarmmap::slam {

// The byte source: a plain file, or the bzip2 streams in it (a .bz2 may hold several
// concatenated streams, as pbzip2 writes them).
struct CarmenReader::Source {
  std::FILE* file = nullptr;
  BZFILE* bz = nullptr;
  bool compressed = false;
  bool eof = false;
  std::array<char, 1 << 16> buffer{};
  std::size_t begin = 0, end = 0;
  std::uint64_t total = 0;

  ~Source() {
    int e = 0;
    if (bz) BZ2_bzReadClose(&e, bz);
    if (file) std::fclose(file);
  }

  // Fills the buffer; false at the end of the data.
  bool fill(const std::string& path) {
    begin = end = 0;
    if (eof) return false;
    if (!compressed) {
      end = std::fread(buffer.data(), 1, buffer.size(), file);
      if (end == 0) {
        if (std::ferror(file)) throw Error(path, 0, "read error");
        eof = true;
        return false;
      }
      total += end;
      return true;
    }
    while (true) {
      int e = BZ_OK;
      const int n = BZ2_bzRead(&e, bz, buffer.data(), static_cast<int>(buffer.size()));
      if (e == BZ_OK || e == BZ_STREAM_END) {
        if (e == BZ_STREAM_END) next_stream(path);
        if (n > 0) {
          end = static_cast<std::size_t>(n);
          total += end;
          return true;
        }
        if (eof) return false;
        continue;
      }
      if (e == BZ_UNEXPECTED_EOF)
        throw Error(path, 0, "truncated bzip2 data (the file ends inside a compressed block)");
      if (e == BZ_DATA_ERROR || e == BZ_DATA_ERROR_MAGIC)
        throw Error(path, 0, "corrupt bzip2 data (a block fails its check)");
      if (e == BZ_IO_ERROR) throw Error(path, 0, "read error");
      throw Error(path, 0, fmt::format("bzip2 read failed (libbz2 status {})", e));
    }
  }

  // After BZ_STREAM_END: continue with a following stream, or mark the end.
  void next_stream(const std::string& path) {
    void* unused = nullptr;
    int n_unused = 0, e = 0;
    BZ2_bzReadGetUnused(&e, bz, &unused, &n_unused);
    std::array<char, BZ_MAX_UNUSED> carry{};
    std::memcpy(carry.data(), unused, static_cast<std::size_t>(n_unused));
    BZ2_bzReadClose(&e, bz);
    bz = nullptr;
    if (n_unused == 0) {
      const int c = std::fgetc(file);
      if (c == EOF) {
        eof = true;
        return;
      }
      std::ungetc(c, file);
    }
    bz = BZ2_bzReadOpen(&e, file, 0, 0, n_unused ? carry.data() : nullptr, n_unused);
    if (e != BZ_OK) throw Error(path, 0, "cannot continue with the next bzip2 stream");
  }
};

namespace {

constexpr std::array<unsigned char, 3> kBzMagic{'B', 'Z', 'h'};

using Fields = std::vector<std::string_view>;

void split(std::string_view s, Fields& out) {
  out.clear();
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && (s[i] == ' ' || s[i] == '\t' || s[i] == '\r')) ++i;
    if (i >= s.size()) break;
    std::size_t j = i;
    while (j < s.size() && s[j] != ' ' && s[j] != '\t' && s[j] != '\r') ++j;
    out.push_back(s.substr(i, j - i));
    i = j;
  }
}

struct LineParser {
  const std::string& path;
  int line;
  const Fields& f;
  std::string_view kind;

  [[noreturn]] void fail(const std::string& what) const {
    throw Error(path, line, fmt::format("{}: {}", kind, what));
  }
  void need(std::size_t n, const std::string& why) const {
    if (f.size() < n) fail(fmt::format("{} fields, expected at least {} ({})", f.size(), n, why));
  }
  double number(std::size_t i, std::string_view name) const {
    if (i >= f.size()) fail(fmt::format("field {} ({}) is missing", i, name));
    double v = 0;
    const std::string_view s = f[i];
    const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || p != s.data() + s.size() || !std::isfinite(v))
      fail(fmt::format("field {} ({}): '{}' is not a number", i, name, s));
    return v;
  }
  int count(std::size_t i, std::string_view name, int max) const {
    const double v = number(i, name);
    if (v != std::floor(v) || v < 0 || v > max)
      fail(fmt::format("field {} ({}): '{}' is not a count in 0..{}", i, name, f[i], max));
    return static_cast<int>(v);
  }
};

constexpr int kMaxBeams = 100000;

}  // namespace

CarmenReader::CarmenReader(const std::string& path, ReaderOptions options)
    : path_(path), options_(options), source_(std::make_unique<Source>()) {
  if (!(options_.default_max_range_m > 0)) throw Error("default laser maximum range must be > 0");
  source_->file = std::fopen(path.c_str(), "rb");
  if (!source_->file) throw Error(path, 0, open_failure_reason(path));
  std::array<unsigned char, 3> head{};
  const std::size_t n = std::fread(head.data(), 1, head.size(), source_->file);
  std::rewind(source_->file);
  source_->compressed = n == head.size() && head == kBzMagic;
  if (source_->compressed) {
    int e = 0;
    source_->bz = BZ2_bzReadOpen(&e, source_->file, 0, 0, nullptr, 0);
    if (e != BZ_OK) throw Error(path, 0, "cannot open the bzip2 stream");
  }
  front_max_range_m_ = rear_max_range_m_ = options_.default_max_range_m;
}

CarmenReader::~CarmenReader() = default;

std::uint64_t CarmenReader::bytes_read() const {
  return source_->total;
}

std::uint64_t CarmenReader::compressed_bytes_read() const {
  const long pos = source_->file ? std::ftell(source_->file) : -1;
  return pos < 0 ? 0 : static_cast<std::uint64_t>(pos);
}

bool CarmenReader::read_line(std::string& line) {
  line.clear();
  Source& s = *source_;
  while (true) {
    if (s.begin == s.end && !s.fill(path_)) return !line.empty();
    const char* b = s.buffer.data() + s.begin;
    const char* nl = static_cast<const char*>(std::memchr(b, '\n', s.end - s.begin));
    if (nl) {
      line.append(b, static_cast<std::size_t>(nl - b));
      s.begin += static_cast<std::size_t>(nl - b) + 1;
      return true;
    }
    line.append(b, s.end - s.begin);
    s.begin = s.end;
  }
}

bool CarmenReader::next(CarmenRecord& out) {
  while (read_line(line_)) {
    ++stats_.lines;
    if (parse(line_, out)) return true;
  }
  return false;
}

bool CarmenReader::parse(const std::string& text, CarmenRecord& out) {
  thread_local Fields f;
  split(text, f);
  if (f.empty() || f[0][0] == '#') {
    ++stats_.comments;
    return false;
  }
  const int line = static_cast<int>(stats_.lines);
  const LineParser p{path_, line, f, f[0]};
  const std::string_view kind = f[0];
  if (kind == "ODOM") {
    p.need(10, "x y theta tv rv accel ipc_timestamp ipc_hostname logger_timestamp");
    OdometryRecord o;
    o.pose = Pose2(p.number(1, "x"), p.number(2, "y"), wrap_angle(p.number(3, "theta")));
    o.tv_m_s = p.number(4, "tv");
    o.rv_rad_s = p.number(5, "rv");
    o.timestamp_s = p.number(7, "ipc_timestamp");
    o.line = line;
    ++stats_.odometry;
    out = o;
    return true;
  }
  if (kind == "FLASER" || kind == "RLASER" || kind == "ROBOTLASER1") {
    LaserRecord r;
    r.line = line;
    std::size_t i = 1;
    int n = 0;
    if (kind == "ROBOTLASER1") {
      p.need(9,
             "laser_type start_angle field_of_view angular_resolution maximum_range accuracy "
             "remission_mode num_readings");
      r.source = LaserSource::Robot;
      r.start_angle_rad = p.number(2, "start_angle");
      r.angle_step_rad = p.number(4, "angular_resolution");
      r.max_range_m = p.number(5, "maximum_range");
      if (!(r.max_range_m > 0)) p.fail(fmt::format("field 5 (maximum_range): must be > 0"));
      n = p.count(8, "num_readings", kMaxBeams);
      i = 9;
    } else {
      p.need(2, "num_readings");
      r.source = kind == "FLASER" ? LaserSource::Front : LaserSource::Rear;
      n = p.count(1, "num_readings", kMaxBeams);
      if (n < 2) p.fail("field 1 (num_readings): a scan needs at least 2 beams");
      const int gaps = (n % 2 == 1) ? n - 1 : n;
      r.angle_step_rad = kPi / gaps;
      r.start_angle_rad = -kPi / 2;
      r.max_range_m = kind == "FLASER" ? front_max_range_m_ : rear_max_range_m_;
      i = 2;
    }
    const std::size_t after = kind == "ROBOTLASER1" ? 14 : 9;
    const std::size_t ranges_end = i + static_cast<std::size_t>(n);
    std::size_t remissions = 0;
    if (kind == "ROBOTLASER1") {
      p.need(ranges_end + 1, fmt::format("{} readings, then num_remissions", n));
      remissions = static_cast<std::size_t>(p.count(ranges_end, "num_remissions", kMaxBeams));
    }
    const std::size_t tail = ranges_end + (kind == "ROBOTLASER1" ? 1 + remissions : 0);
    p.need(tail + after, fmt::format("{} readings", n));
    r.ranges_m.resize(static_cast<std::size_t>(n));
    for (int k = 0; k < n; ++k) {
      const double v = p.number(i + static_cast<std::size_t>(k), "range reading");
      r.ranges_m[static_cast<std::size_t>(k)] = static_cast<float>(v);
      if (v >= r.max_range_m) ++stats_.no_returns;
    }
    std::size_t t = tail;
    r.laser_pose =
        Pose2(p.number(t, "x"), p.number(t + 1, "y"), wrap_angle(p.number(t + 2, "theta")));
    r.odom_pose = Pose2(p.number(t + 3, "odom_x"), p.number(t + 4, "odom_y"),
                        wrap_angle(p.number(t + 5, "odom_theta")));
    t += kind == "ROBOTLASER1" ? 11 : 6;
    r.timestamp_s = p.number(t, "ipc_timestamp");
    r.logger_timestamp_s = p.number(t + 2, "logger_timestamp");
    if (have_laser_stamp_ && r.timestamp_s < last_laser_stamp_s_) ++stats_.laser_stamps_backwards;
    have_laser_stamp_ = true;
    last_laser_stamp_s_ = r.timestamp_s;
    if (r.source == LaserSource::Front) ++stats_.front_laser;
    if (r.source == LaserSource::Rear) ++stats_.rear_laser;
    if (r.source == LaserSource::Robot) ++stats_.robot_laser;
    out = std::move(r);
    return true;
  }
  if (kind == "PARAM" && f.size() >= 3) {
    // The lasers' maximum range, when the log records it (CARMEN's robot module parameters).
    const bool front = f[1] == "robot_front_laser_max", rear = f[1] == "robot_rear_laser_max";
    if (front || rear) {
      const double v = p.number(2, "param_value");
      if (!(v > 0)) p.fail("field 2 (param_value): a laser's maximum range must be > 0");
      (front ? front_max_range_m_ : rear_max_range_m_) = v;
    }
  }
  ++stats_.skipped[std::string(kind)];
  return false;
}

CarmenLog read_carmen_log(const std::string& path, ReaderOptions options) {
  CarmenReader reader(path, options);
  CarmenLog log;
  CarmenRecord rec;
  while (reader.next(rec)) {
    if (auto* o = std::get_if<OdometryRecord>(&rec))
      log.odometry.push_back(*o);
    else
      log.lasers.push_back(std::move(std::get<LaserRecord>(rec)));
  }
  log.stats = reader.stats();
  return log;
}

}  // namespace swarmmap::slam

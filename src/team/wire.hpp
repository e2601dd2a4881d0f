// A small little-endian binary encoding for message payloads (agent::Message::payload), so that
// the same bytes can later travel over DDS or a serial radio. Readers check every length and
// report truncated or malformed payloads as errors, never read past the end.
#pragma once

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/vec2.hpp"

namespace swarmmap::team {

class WireWriter {
 public:
  void u8(std::uint8_t v) { bytes_.push_back(v); }
  void u16(std::uint16_t v) {
    bytes_.push_back(static_cast<std::uint8_t>(v));
    bytes_.push_back(static_cast<std::uint8_t>(v >> 8));
  }
  void i16(std::int16_t v) { u16(static_cast<std::uint16_t>(v)); }
  /// n values as i16() writes them, in one resize (a map delta's cells: thousands per patch).
  void i16s(const std::int16_t* v, std::size_t n) {
    const std::size_t at = bytes_.size();
    bytes_.resize(at + 2 * n);
    std::uint8_t* out = bytes_.data() + at;
    for (std::size_t i = 0; i < n; ++i) {
      const auto u = static_cast<std::uint16_t>(v[i]);
      out[2 * i] = static_cast<std::uint8_t>(u);
      out[2 * i + 1] = static_cast<std::uint8_t>(u >> 8);
    }
  }
  /// Capacity for n more bytes (a record whose size is known before it is written).
  void reserve(std::size_t n) { bytes_.reserve(bytes_.size() + n); }
  void u64(std::uint64_t v) {
    for (int i = 0; i < 8; ++i) bytes_.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  /// Raw bytes, no length prefix (the caller writes the length when the reader needs one).
  void bytes(const std::uint8_t* data, std::size_t n) {
    bytes_.insert(bytes_.end(), data, data + n);
  }
  std::size_t size() const { return bytes_.size(); }
  /// Overwrites 4 bytes at `at` (a length or checksum known only once the rest is written).
  void patch_u32(std::size_t at, std::uint32_t v) {
    for (int i = 0; i < 4; ++i) bytes_[at + i] = static_cast<std::uint8_t>(v >> (8 * i));
  }
  void u32(std::uint32_t v) {
    for (int i = 0; i < 4; ++i) bytes_.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  void i32(std::int32_t v) { u32(static_cast<std::uint32_t>(v)); }
  void f64(double v) {
    std::uint64_t b;
    std::memcpy(&b, &v, 8);
    for (int i = 0; i < 8; ++i) bytes_.push_back(static_cast<std::uint8_t>(b >> (8 * i)));
  }
  /// Points as float32 pairs (0.1 mm resolution over tens of metres is far below sensor noise).
  void points(const std::vector<Vec2>& pts) {
    u32(static_cast<std::uint32_t>(pts.size()));
    for (const auto& p : pts) {
      f32(static_cast<float>(p.x));
      f32(static_cast<float>(p.y));
    }
  }
  void vec2(Vec2 v) {
    f64(v.x);
    f64(v.y);
  }
  std::vector<std::uint8_t> take() { return std::move(bytes_); }

 private:
  void f32(float v) {
    std::uint32_t b;
    std::memcpy(&b, &v, 4);
    u32(b);
  }
  std::vector<std::uint8_t> bytes_;
};

/// Thrown for a payload that does not decode (a bug or a corrupted message, not user input).
struct WireError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class WireReader {
 public:
  explicit WireReader(const std::vector<std::uint8_t>& b) : b_(b) {}
  std::uint8_t u8() {
    need(1);
    return b_[pos_++];
  }
  std::uint32_t u32() {
    need(4);
    std::uint32_t v = 0;
    for (int i = 0; i < 4; ++i) v |= static_cast<std::uint32_t>(b_[pos_++]) << (8 * i);
    return v;
  }
  std::int32_t i32() { return static_cast<std::int32_t>(u32()); }
  double f64() {
    need(8);
    std::uint64_t v = 0;
    for (int i = 0; i < 8; ++i) v |= static_cast<std::uint64_t>(b_[pos_++]) << (8 * i);
    double d;
    std::memcpy(&d, &v, 8);
    return d;
  }
  Vec2 vec2() {
    const double x = f64();
    return {x, f64()};
  }
  std::vector<Vec2> points() {
    const std::uint32_t n = u32();
    if (static_cast<std::size_t>(n) * 8 > b_.size() - pos_)
      throw WireError("point list longer than its payload");
    std::vector<Vec2> out;
    out.reserve(n);
    for (std::uint32_t i = 0; i < n; ++i) {
      const float x = f32();
      out.push_back({x, f32()});
    }
    return out;
  }
  bool at_end() const { return pos_ == b_.size(); }

 private:
  float f32() {
    const std::uint32_t v = u32();
    float f;
    std::memcpy(&f, &v, 4);
    return f;
  }
  void need(std::size_t n) const {
    if (b_.size() - pos_ < n) throw WireError("payload truncated");
  }
  const std::vector<std::uint8_t>& b_;
  std::size_t pos_ = 0;
};

/// A reader for bytes from the radio, which may be anything: it never throws and never reads
/// past the end. A read past the end returns 0 and sets failed(), which stays set, so a decoder
/// reads a whole record and checks failed() once (the receive path has no exceptions).
class WireCursor {
 public:
  WireCursor(const std::uint8_t* data, std::size_t size) : p_(data), n_(size) {}
  std::uint8_t u8() { return need(1) ? p_[pos_++] : 0; }
  std::uint16_t u16() {
    if (!need(2)) return 0;
    const auto v = static_cast<std::uint16_t>(p_[pos_] | (p_[pos_ + 1] << 8));
    pos_ += 2;
    return v;
  }
  std::int16_t i16() { return static_cast<std::int16_t>(u16()); }
  /// n values as n calls of i16() read them, checked once: on a short buffer nothing is
  /// written to `out`, nothing is consumed and failed() is set.
  bool i16s(std::int16_t* out, std::size_t n) {
    if (n > (n_ - pos_) / 2 || !need(2 * n)) {
      failed_ = true;
      return false;
    }
    const std::uint8_t* in = p_ + pos_;
    for (std::size_t i = 0; i < n; ++i)
      out[i] =
          static_cast<std::int16_t>(static_cast<std::uint16_t>(in[2 * i] | (in[2 * i + 1] << 8)));
    pos_ += 2 * n;
    return true;
  }
  std::uint32_t u32() {
    if (!need(4)) return 0;
    std::uint32_t v = 0;
    for (int i = 0; i < 4; ++i) v |= static_cast<std::uint32_t>(p_[pos_++]) << (8 * i);
    return v;
  }
  std::int32_t i32() { return static_cast<std::int32_t>(u32()); }
  std::uint64_t u64() {
    if (!need(8)) return 0;
    std::uint64_t v = 0;
    for (int i = 0; i < 8; ++i) v |= static_cast<std::uint64_t>(p_[pos_++]) << (8 * i);
    return v;
  }
  /// n raw bytes (a pointer into the buffer), or nullptr when fewer remain.
  const std::uint8_t* bytes(std::size_t n) {
    if (!need(n)) return nullptr;
    const std::uint8_t* at = p_ + pos_;
    pos_ += n;
    return at;
  }
  std::size_t remaining() const { return n_ - pos_; }
  bool failed() const { return failed_; }
  /// Everything read, nothing left over, nothing missing.
  bool done() const { return !failed_ && pos_ == n_; }

 private:
  bool need(std::size_t k) {
    if (failed_ || n_ - pos_ < k) {
      failed_ = true;
      return false;
    }
    return true;
  }
  const std::uint8_t* p_;
  std::size_t n_;
  std::size_t pos_ = 0;
  bool failed_ = false;
};

}  // namespace swarmmap::team

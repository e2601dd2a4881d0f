// Seeded random streams. One seed per run; every robot, sensor and algorithm draws from its own
// stream derived from (seed, name), so adding a sensor never shifts another's noise. The
// generator (xoshiro256**, Blackman & Vigna 2018) and the normal sampler are written here,
// not taken from <random>, so results are bit-identical across standard libraries.
#pragma once

#include <cstdint>
#include <string_view>

namespace swarmmap {

class Rng {
 public:
  explicit Rng(std::uint64_t seed = 0);
  /// A stream derived from a run seed and a stable name ("robot/0/ds_1").
  static Rng stream(std::uint64_t run_seed, std::string_view name);
  /// A child stream: this stream's identity combined with a name (does not advance this one).
  Rng derive(std::string_view name) const;

  std::uint64_t next_u64();
  /// Uniform in [0, 1).
  double uniform();
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// Uniform integer in [0, n), n > 0 (Lemire's unbiased method).
  std::uint64_t below(std::uint64_t n);
  /// Standard normal N(0, 1) (polar Box-Muller, spare value kept).
  double normal();
  double normal(double mean, double sigma) { return mean + sigma * normal(); }
  bool bernoulli(double p) { return uniform() < p; }

 private:
  std::uint64_t s_[4];
  std::uint64_t identity_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

/// 64-bit FNV-1a of bytes; stable across platforms (used for stream names and state hashes).
std::uint64_t fnv1a64(const void* data, std::size_t size, std::uint64_t h = 0xcbf29ce484222325ULL);
std::uint64_t fnv1a64(std::string_view s, std::uint64_t h = 0xcbf29ce484222325ULL);

}  // namespace swarmmap

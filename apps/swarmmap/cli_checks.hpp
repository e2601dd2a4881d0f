// CLI11 validators for numeric flags. Unlike CLI::Range and CLI::NonNegativeNumber they reject
// nan and inf (which compare false against any bound and so passed), and state the bound as a
// person writes it ("a number >= 0", never DBL_MAX's 309 digits). The flag's value is quoted
// with escapes (core/text.hpp).
#pragma once

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include <charconv>
#include <cmath>
#include <limits>
#include <string>

#include "core/text.hpp"

namespace swarmmap::cli {

/// A finite number in [lo, hi]; either bound may be infinite (then it is not mentioned).
/// `strict_lo`: the number must be above lo, not equal to it.
inline CLI::Validator number_in(double lo, double hi, bool strict_lo = false) {
  const bool has_lo = std::isfinite(lo), has_hi = std::isfinite(hi);
  std::string want = "a number";
  if (has_lo && has_hi)
    want = fmt::format("a number {} {} and <= {}", strict_lo ? ">" : ">=", lo, hi);
  else if (has_lo)
    want = fmt::format("a number {} {}", strict_lo ? ">" : ">=", lo);
  else if (has_hi)
    want = fmt::format("a number <= {}", hi);
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        double v = 0;
        const char* end = text.data() + text.size();
        const auto [p, ec] = std::from_chars(text.data(), end, v);
        const bool ok = ec == std::errc() && p == end && std::isfinite(v) &&
                        (strict_lo ? v > lo : v >= lo) && v <= hi;
        return ok ? std::string() : fmt::format("{} is not {}", quote_text(text), want);
      },
      want);
}

/// A number > 0 (finite).
inline CLI::Validator positive_number() {
  return number_in(0.0, std::numeric_limits<double>::infinity(), true);
}

/// A whole number in lo..hi.
inline CLI::Validator integer_in(long long lo, long long hi) {
  const std::string want = fmt::format("an integer in {}..{}", lo, hi);
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        long long v = 0;
        const char* end = text.data() + text.size();
        const auto [p, ec] = std::from_chars(text.data(), end, v);
        const bool ok = ec == std::errc() && p == end && v >= lo && v <= hi;
        return ok ? std::string() : fmt::format("{} is not {}", quote_text(text), want);
      },
      want);
}

}  // namespace swarmmap::cli

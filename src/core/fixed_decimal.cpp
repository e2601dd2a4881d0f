#include "core/fixed_decimal.hpp"

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>

namespace swarmmap {

namespace {
__extension__ typedef unsigned __int128 U128;  // GCC and Clang's 128-bit integer
}  // namespace

// v = m * 2^e exactly (m < 2^53). For |v| < 1e9 < 2^30, e < 0, and v * 10^6 = m * 10^6 / 2^-e
// with m * 10^6 < 2^73: in 128-bit integers the quotient and the remainder are exact, so the
// rounding (to nearest, ties to even) is decided on the exact value, as std::to_chars does.
// libstdc++'s to_chars with a precision formats through Ryu's printf path and was 5 % of a
// thesis study (120,000 trajectory rows of nine numbers per 60-minute run).
char* to_chars_fixed6(char* first, char* last, double v) {
  if (!(std::abs(v) < 1e9)) return std::to_chars(first, last, v, std::chars_format::fixed, 6).ptr;
  const std::uint64_t bits = std::bit_cast<std::uint64_t>(v);
  const bool negative = bits >> 63;
  const auto biased = static_cast<int>((bits >> 52) & 0x7ff);
  const std::uint64_t fraction = bits & ((std::uint64_t{1} << 52) - 1);
  const std::uint64_t m = biased == 0 ? fraction : fraction | (std::uint64_t{1} << 52);
  const int shift = biased == 0 ? 1074 : 1075 - biased;  // -e, at least 23 here
  std::uint64_t q = 0;                                   // v * 10^6 rounded, below 10^15 + 1
  if (shift <= 73) {
    const U128 n = static_cast<U128>(m) * 1000000u;
    const U128 whole = n >> shift;
    const U128 rest = n - (whole << shift);
    const U128 half = static_cast<U128>(1) << (shift - 1);
    q = static_cast<std::uint64_t>(whole);
    if (rest > half || (rest == half && (q & 1))) ++q;
  }  // else n < 2^73 <= 2^(shift - 1): below half a unit, 0
  char* p = first;
  if (negative) *p++ = '-';
  std::uint64_t integer = q / 1000000;
  std::uint32_t decimals = static_cast<std::uint32_t>(q % 1000000);
  char digits[20];
  int n = 0;
  do {
    digits[n++] = static_cast<char>('0' + integer % 10);
    integer /= 10;
  } while (integer != 0);
  while (n > 0) *p++ = digits[--n];
  *p++ = '.';
  for (int i = 5; i >= 0; --i) {
    p[i] = static_cast<char>('0' + decimals % 10);
    decimals /= 10;
  }
  return p + 6;
}

}  // namespace swarmmap

#include "core/text.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace swarmmap {
namespace {

// Length of the well-formed UTF-8 sequence at s[i] (RFC 3629, Unicode table 3-7), 0 if none.
std::size_t utf8_sequence(std::string_view s, std::size_t i) {
  const auto b = [&](std::size_t k) { return static_cast<unsigned char>(s[i + k]); };
  const unsigned char c = b(0);
  if (c < 0x80) return 1;
  std::size_t n = 0;
  unsigned char lo = 0x80, hi = 0xBF;  // the allowed range of the second byte
  if (c >= 0xC2 && c <= 0xDF) {
    n = 2;
  } else if (c >= 0xE0 && c <= 0xEF) {
    n = 3;
    if (c == 0xE0) lo = 0xA0;  // overlong
    if (c == 0xED) hi = 0x9F;  // surrogates
  } else if (c >= 0xF0 && c <= 0xF4) {
    n = 4;
    if (c == 0xF0) lo = 0x90;  // overlong
    if (c == 0xF4) hi = 0x8F;  // above U+10FFFF
  } else {
    return 0;
  }
  if (i + n > s.size()) return 0;
  if (b(1) < lo || b(1) > hi) return 0;
  for (std::size_t k = 2; k < n; ++k)
    if (b(k) < 0x80 || b(k) > 0xBF) return 0;
  return n;
}

std::string escape(std::string_view text, std::size_t max_chars, bool backslash) {
  std::string out;
  std::size_t chars = 0;
  for (std::size_t i = 0; i < text.size();) {
    if (chars == max_chars) {
      out += "...";
      break;
    }
    const unsigned char c = static_cast<unsigned char>(text[i]);
    const std::size_t n = utf8_sequence(text, i);
    if (n > 1) {
      out.append(text.substr(i, n));
      i += n;
    } else {
      switch (c) {
        case '\n':
          out += "\\n";
          break;
        case '\r':
          out += "\\r";
          break;
        case '\t':
          out += "\\t";
          break;
        case '\\':
          out += backslash ? "\\\\" : "\\";
          break;
        default:
          if (n == 1 && c >= 0x20 && c != 0x7F)
            out += static_cast<char>(c);
          else
            out += fmt::format("\\x{:02x}", c);  // control, DEL, or not UTF-8
      }
      ++i;
    }
    ++chars;
  }
  return out;
}

}  // namespace

std::string escape_text(std::string_view text, std::size_t max_chars) {
  return escape(text, max_chars, true);
}

std::string quote_text(std::string_view text, std::size_t max_chars) {
  // Appended, not "'" + s + "'": GCC 12 gives a false -Wrestrict on that form (PR 105329).
  std::string out = "'";
  out += escape(text, max_chars, true);
  out += '\'';
  return out;
}

std::string one_line(std::string_view message) {
  return escape(message, std::string_view::npos, false);
}

std::size_t first_invalid_utf8(std::string_view text) {
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t n = utf8_sequence(text, i);
    if (n == 0) return i;
    i += n;
  }
  return text.size();
}

bool is_valid_utf8(std::string_view text) {
  return first_invalid_utf8(text) == text.size();
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

std::string nearest_name(std::string_view name, const std::vector<std::string>& known) {
  const std::size_t limit = name.size() <= 4 ? 1 : name.size() <= 8 ? 2 : 3;
  std::string best;
  std::size_t best_d = limit + 1;
  for (const std::string& k : known) {
    if (k == name) continue;
    const std::size_t d = edit_distance(name, k);
    if (d < best_d) {
      best_d = d;
      best = k;
    }
  }
  return best;
}

std::string did_you_mean(std::string_view name, const std::vector<std::string>& known) {
  const std::string n = nearest_name(name, known);
  if (n.empty()) return {};
  std::string out = " (did you mean ";
  out += quote_text(n);
  out += "?)";
  return out;
}

}  // namespace swarmmap

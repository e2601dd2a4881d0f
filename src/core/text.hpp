// Text from input files and flags, made safe to show in one line of a message, checked as
// UTF-8, and compared with the names a reader knows (for "did you mean").
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace swarmmap {

/// Longest excerpt of input a message quotes, in characters (longer text is cut, with "...").
constexpr std::size_t kQuoteMaxChars = 60;

/// `text` as a message may show it: control characters (newline, CR, ESC, DEL, ...) and bytes
/// that are not UTF-8 become C-style escapes (\n, \r, \t, \xNN), a backslash is doubled, and
/// text longer than max_chars characters is cut to its first max_chars, followed by "...".
/// Valid UTF-8 beyond ASCII is kept as it is.
std::string escape_text(std::string_view text, std::size_t max_chars = kQuoteMaxChars);
/// escape_text in single quotes: the one way every message quotes input ('caf\xe9').
std::string quote_text(std::string_view text, std::size_t max_chars = kQuoteMaxChars);
/// A whole message made one safe line: escape_text without any cut, and with backslashes kept as
/// they are (the message's quotes are escaped already; this is the CLI's last guard).
std::string one_line(std::string_view message);

/// True when text is well-formed UTF-8 (no overlong forms, surrogates or code points above
/// U+10FFFF), which is what JSON and every other text output require.
bool is_valid_utf8(std::string_view text);
/// Byte offset of the first byte that is not well-formed UTF-8 (text.size() when valid).
std::size_t first_invalid_utf8(std::string_view text);

/// Levenshtein distance (insertions, deletions and substitutions of one byte each).
std::size_t edit_distance(std::string_view a, std::string_view b);
/// The known name nearest to `name` when it is close enough to be a misspelling (at most 1 edit
/// for names of up to 4 characters, 2 up to 8, 3 beyond), or "" when none is. Ties: the first.
std::string nearest_name(std::string_view name, const std::vector<std::string>& known);
/// " (did you mean 'x'?)" for nearest_name, or "" when none is near.
std::string did_you_mean(std::string_view name, const std::vector<std::string>& known);

}  // namespace swarmmap

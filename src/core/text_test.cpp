// Escaping, UTF-8 checking and "did you mean" (core/text.hpp) on exact expected strings.
#include "core/text.hpp"

#include <gtest/gtest.h>

namespace swarmmap {
namespace {

TEST(Text, QuotedEscapesControlBytesAndInvalidUtf8) {
  EXPECT_EQ(quote_text("plain"), "'plain'");
  EXPECT_EQ(quote_text("two\nlines\r\tx"), "'two\\nlines\\r\\tx'");
  EXPECT_EQ(quote_text("\x1b[2Jgone\x7f"), "'\\x1b[2Jgone\\x7f'");  // ESC and DEL
  EXPECT_EQ(quote_text(std::string("a\0b", 3)), "'a\\x00b'");
  EXPECT_EQ(quote_text("caf\xe9"), "'caf\\xe9'");         // Latin-1 byte, not UTF-8
  EXPECT_EQ(quote_text("caf\xc3\xa9"), "'caf\xc3\xa9'");  // valid UTF-8 kept
  EXPECT_EQ(quote_text("back\\slash"), "'back\\\\slash'");
}

TEST(Text, QuotedCutsLongInputToAnExcerpt) {
  const std::string long_text(500, 'x');
  const std::string q = quote_text(long_text);
  EXPECT_EQ(q, "'" + std::string(kQuoteMaxChars, 'x') + "...'");
  EXPECT_EQ(quote_text("abcdef", 3), "'abc...'");
  EXPECT_EQ(quote_text("abc", 3), "'abc'");
  // A multi-byte character counts once and is never split.
  EXPECT_EQ(quote_text("\xc3\xa9\xc3\xa9\xc3\xa9", 2), "'\xc3\xa9\xc3\xa9...'");
  EXPECT_EQ(one_line(std::string(200, 'y') + "\n"), std::string(200, 'y') + "\\n");
  EXPECT_EQ(one_line("f:1: got 'a\\nb'\x1b"), "f:1: got 'a\\nb'\\x1b");  // escapes kept
}

TEST(Text, Utf8Validation) {
  EXPECT_TRUE(is_valid_utf8("ascii"));
  EXPECT_TRUE(is_valid_utf8("\xe2\x82\xac \xf0\x9f\x98\x80"));  // euro sign, emoji
  EXPECT_FALSE(is_valid_utf8("caf\xe9"));
  EXPECT_EQ(first_invalid_utf8("caf\xe9"), 3u);
  EXPECT_FALSE(is_valid_utf8("\xc0\xaf"));          // overlong '/'
  EXPECT_FALSE(is_valid_utf8("\xed\xa0\x80"));      // surrogate U+D800
  EXPECT_FALSE(is_valid_utf8("\xf4\x90\x80\x80"));  // above U+10FFFF
  EXPECT_FALSE(is_valid_utf8("\xe2\x82"));          // truncated
}

TEST(Text, EditDistanceAndDidYouMean) {
  EXPECT_EQ(edit_distance("free_tresh", "free_thresh"), 1u);
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
  EXPECT_EQ(edit_distance("", "abc"), 3u);
  const std::vector<std::string> keys{"image",           "resolution", "origin", "free_thresh",
                                      "occupied_thresh", "negate",     "mode"};
  EXPECT_EQ(nearest_name("free_tresh", keys), "free_thresh");
  EXPECT_EQ(nearest_name("orign", keys), "origin");
  EXPECT_EQ(nearest_name("wrld", {"world", "robots", "seed"}), "world");
  EXPECT_EQ(nearest_name("radus_m", {"radius_m", "center"}), "radius_m");
  EXPECT_EQ(nearest_name("zzzz", keys), "");  // nothing near: no suggestion
  EXPECT_EQ(did_you_mean("bfs", {"dijkstra", "astar", "jps"}), "");
  EXPECT_EQ(did_you_mean("astr", {"dijkstra", "astar", "jps"}), " (did you mean 'astar'?)");
}

}  // namespace
}  // namespace swarmmap

#include "core/config.hpp"

#include <gtest/gtest.h>

namespace swarmmap {
namespace {

TEST(ConfigNode, ReadsValuesAndDefaults) {
  auto c = ConfigNode::parse("a: 1.5\nb: hello\nn: 3\n", "t.yaml");
  EXPECT_DOUBLE_EQ(c.get<double>("a"), 1.5);
  EXPECT_EQ(c.get<std::string>("b"), "hello");
  EXPECT_EQ(c.get<int>("n"), 3);
  EXPECT_EQ(c.get<int>("missing", 7), 7);
  EXPECT_NO_THROW(c.finish());
}

TEST(ConfigNode, UnknownKeyNamesFileLineAndKey) {
  auto c = ConfigNode::parse("a: 1\nspeeed: 2\n", "scen.yaml");
  c.get<int>("a");
  try {
    c.finish();
    FAIL() << "expected an Error";
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), "scen.yaml");
    EXPECT_EQ(e.line(), 2);
    EXPECT_NE(std::string(e.what()).find("speeed"), std::string::npos);
  }
}

TEST(ConfigNode, TypeAndRangeErrorsNameTheLine) {
  auto c = ConfigNode::parse("x: abc\ny: 5\n", "f.yaml");
  try {
    c.get<double>("x");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.line(), 1);
    EXPECT_NE(std::string(e.what()).find("expected a number"), std::string::npos);
  }
  try {
    c.get_in_range("y", 0.0, 0.0, 1.0);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.line(), 2);
    EXPECT_NE(std::string(e.what()).find("out of range"), std::string::npos);
  }
}

TEST(ConfigNode, SyntaxErrorHasLine) {
  try {
    ConfigNode::parse("a: 1\nb: [1, 2\n", "bad.yaml");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), "bad.yaml");
    EXPECT_GE(e.line(), 2);
  }
}

TEST(ConfigNode, AKeyThatIsAListOrAMappingIsRefusedAtItsLine) {
  // Found by fuzzing the world loader: `{name: a,  [2.4, 1]: 3}` made a reader's key conversion
  // throw a yaml-cpp exception past every error handler (exit 1, "internal error").
  for (const char* text : {"a: 1\nb: {name: w,  [2.4, 1]: 3}\n", "a: 1\n? {x: 1}\n: 2\n",
                           "a:\n  - ok: 1\n  - ? [k]\n    : v\n"}) {
    try {
      ConfigNode::parse(text, "w.yaml");
      FAIL() << "expected an Error for " << text;
    } catch (const Error& e) {
      EXPECT_EQ(e.file(), "w.yaml");
      EXPECT_GE(e.line(), 2) << text;
      EXPECT_NE(std::string(e.what()).find("a key must be a plain name"), std::string::npos);
    }
  }
}

TEST(ConfigNode, AliasesThatExpandTooFarAreRefused) {
  // 10 levels of 10 aliases each: a 600-byte file that is a tree of 10^10 nodes.
  std::string text = "l0: &l0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int i = 1; i <= 10; ++i) {
    text += "l" + std::to_string(i) + ": &l" + std::to_string(i) + " [";
    for (int k = 0; k < 10; ++k) text += (k ? ", *l" : "*l") + std::to_string(i - 1);
    text += "]\n";
  }
  try {
    ConfigNode::parse(text, "bomb.yaml");
    FAIL() << "expected an Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("aliases"), std::string::npos) << e.what();
  }
}

TEST(ConfigNode, MissingFileIsAnError) {
  EXPECT_THROW(ConfigNode::load_file("/nonexistent/x.yaml"), Error);
}

TEST(ApplyOverride, SetsNestedAndIndexedKeys) {
  YAML::Node root = YAML::Load("a: {b: 1}\nl: [1, 2, 3]\n");
  apply_override(root, "a.b=2.5");
  apply_override(root, "l.1=9");
  apply_override(root, "new.key=true");
  EXPECT_DOUBLE_EQ(root["a"]["b"].as<double>(), 2.5);
  EXPECT_EQ(root["l"][1].as<int>(), 9);
  EXPECT_TRUE(root["new"]["key"].as<bool>());
  EXPECT_THROW(apply_override(root, "novalue"), Error);
  EXPECT_THROW(apply_override(root, "l.7=1"), Error);
}

}  // namespace
}  // namespace swarmmap

namespace swarmmap {
namespace {

// The Error a callable throws (an empty one when it throws none, which the caller's checks fail).
template <typename F>
Error error_of(F f) {
  try {
    f();
  } catch (const Error& e) {
    return e;
  }
  ADD_FAILURE() << "expected an Error";
  return Error("");
}

TEST(ConfigNode, DuplicateKeyIsAnErrorAtItsSecondLine) {
  const Error e =
      error_of([] { ConfigNode::parse("duration_s: 10\nduration_s: 99999\n", "s.yaml"); });
  EXPECT_EQ(e.line(), 2);
  EXPECT_EQ(e.message(), "duplicate key 'duration_s' (first given at line 1)");
  // In nested and flow mappings too; equal keys in different mappings are fine.
  const Error f = error_of([] { ConfigNode::parse("a:\n  b: 1\n  c: {x: 1, x: 2}\n", "n.yaml"); });
  EXPECT_EQ(f.line(), 3);
  EXPECT_NE(f.message().find("duplicate key 'x'"), std::string::npos);
  EXPECT_NO_THROW(ConfigNode::parse("a: {x: 1}\nb: {x: 1}\nl: [{x: 1}, {x: 2}]\n", "ok.yaml"));
  // A value that is a mapping does not confuse keys with values.
  EXPECT_NO_THROW(ConfigNode::parse("k: {k: k}\nv: k\n", "ok.yaml"));
}

TEST(ConfigNode, MisspeltRequiredKeyIsReportedAtItsOwnLine) {
  auto c = ConfigNode::parse("image: m.pgm\nresolution: 0.05\nfree_tresh: 0.2\n", "map.yaml");
  const Error e = error_of([&] { c.get<double>("free_thresh"); });
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(e.message(), "unknown key 'free_tresh' (did you mean 'free_thresh'?)");
  // Nothing near: still "missing required key", at the mapping.
  auto d = ConfigNode::parse("a: 1\n", "d.yaml");
  EXPECT_EQ(error_of([&] { d.get<double>("free_thresh"); }).message(),
            "missing required key 'free_thresh'");
}

TEST(ConfigNode, UnknownKeySuggestsAKeyTheReaderAskedFor) {
  auto c = ConfigNode::parse("seed: 1\nduraton_s: 5\n", "s.yaml");
  c.get<int>("seed");
  c.get<double>("duration_s", 300.0);
  const Error e = error_of([&] { c.finish(); });
  EXPECT_EQ(e.line(), 2);
  EXPECT_EQ(e.message(), "unknown key 'duraton_s' (did you mean 'duration_s'?)");
  auto k = ConfigNode::parse("kind: vxel\n", "k.yaml");
  EXPECT_EQ(error_of([&] {
              k.get_choice("kind", "points", {"points", "voxel"});
            }).message(),
            "kind: 'vxel' is not one of: points, voxel (did you mean 'voxel'?)");
}

TEST(ConfigNode, TextMustBeUtf8AndMessagesEscapeIt) {
  auto c = ConfigNode::parse("name: \"caf\\xe9\"\nraw: caf\xe9\n", "w.yaml");
  // "\xe9" in a double-quoted YAML scalar is U+00E9, valid UTF-8 once decoded.
  EXPECT_EQ(c.get<std::string>("name"), "caf\xc3\xa9");
  const Error e = error_of([&] { c.get<std::string>("raw"); });
  EXPECT_EQ(e.line(), 2);
  EXPECT_EQ(e.message(), "raw: text 'caf\\xe9' is not valid UTF-8 (byte 4)");
  auto n = ConfigNode::parse("n: \"a\\nb\\e[2J\"\n", "x.yaml");
  EXPECT_EQ(error_of([&] { n.get<double>("n"); }).message(),
            "n: expected a number, got 'a\\nb\\x1b[2J'");
}

TEST(ConfigNode, RangeErrorsNeverPrintAnInfiniteBound) {
  auto c = ConfigNode::parse("a: -5\n", "r.yaml");
  EXPECT_EQ(error_of([&] { c.get_in_range("a", 0.0, 0.0, 1.7976931348623157e308); }).message(),
            "a: value -5 is out of range (must be >= 0)");
}

TEST(ConfigNode, ValuesFromAFlagAreBlamedOnTheFlag) {
  YAML::Node tree = YAML::Load("duration_s: 10\nrobots:\n  - {name: a}\n");
  ConfigNode root(tree, "s.yaml", "");
  root.set_origin(apply_override(tree, "duration_s=-3"), "--duration -3");
  root.set_origin(apply_override(tree, "robots.0.name=[1]"), "--set robots.0.name=[1]");
  const Error e = error_of([&] { root.get_in_range("duration_s", 0.0, 0.0, 1e7); });
  EXPECT_EQ(e.file(), "");
  EXPECT_EQ(std::string(e.what()),
            "--duration -3: duration_s: value -3 is out of range [0, 10000000]");
  const Error f = error_of([&] { root.at("robots").item(0).get<std::string>("name"); });
  EXPECT_EQ(std::string(f.what()), "--set robots.0.name=[1]: robots[0].name: expected a string");
}

}  // namespace
}  // namespace swarmmap

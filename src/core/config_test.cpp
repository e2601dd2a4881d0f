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

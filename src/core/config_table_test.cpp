#include "core/config_table.hpp"

#include <gtest/gtest.h>

namespace swarmmap {
namespace {

enum class Side { Left, Right };
struct Inner {
  double gain = 1.5;
};
struct Settings {
  double speed = 2.0;
  int count = 3;
  bool on = true;
  Side side = Side::Left;
  Inner inner;
};

const ConfigTable<Settings>& table() {
  static const ConfigTable<Settings> t = [] {
    ConfigTable<Settings> x;
    x.number(
        "speed", [](auto& c) -> auto& { return c.speed; }, 0.0, 10.0, "m/s");
    x.integer(
        "count", [](auto& c) -> auto& { return c.count; }, 1, 5, "how many");
    x.flag(
        "on", [](auto& c) -> auto& { return c.on; }, "switch");
    x.choice(
        "side", [](auto& c) -> auto& { return c.side; },
        std::vector<std::pair<std::string, Side>>{{"left", Side::Left}, {"right", Side::Right}},
        "which side");
    x.number(
        "gain", [](auto& c) -> auto& { return c.inner.gain; }, 0.0, 1e9, "a nested one");
    return x;
  }();
  return t;
}

TEST(ConfigTable, ReadsGivenKeysKeepsDefaultsAndWritesEveryRowInOrder) {
  auto root = ConfigNode::parse("s: {count: 5, side: right, gain: 7}\n", "t.yaml");
  ConfigNode n = root.at("s");
  Settings s;
  table().read(n, s);
  n.finish();
  EXPECT_EQ(s.speed, 2.0);
  EXPECT_EQ(s.count, 5);
  EXPECT_TRUE(s.on);
  EXPECT_EQ(s.side, Side::Right);
  EXPECT_EQ(s.inner.gain, 7.0);
  YAML::Node y;
  table().write(s, y);
  EXPECT_EQ(to_yaml_text(y), "speed: 2\ncount: 5\non: true\nside: right\ngain: 7\n");
  const std::string md = table().markdown(Settings{}, "p.");
  EXPECT_NE(md.find("| `p.side` | `left` | left \\| right | which side |"), std::string::npos)
      << md;
}

TEST(ConfigTable, BadValuesAreErrorsAtTheirLine) {
  for (const std::string bad :
       {"s:\n  speed: 11\n", "s:\n  count: 0\n", "s:\n  side: up\n", "s:\n  on: maybe\n"}) {
    auto root = ConfigNode::parse(bad, "t.yaml");
    ConfigNode n = root.at("s");
    Settings s;
    try {
      table().read(n, s);
      FAIL() << bad;
    } catch (const Error& e) {
      EXPECT_EQ(e.line(), 2) << bad;
    }
  }
}

}  // namespace
}  // namespace swarmmap

#include "world/wbt_parser.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.hpp"

namespace swarmmap::world::wbt {
namespace {

using ::testing::HasSubstr;

TEST(WbtParser, ReadsNodesFieldsDefUseAndLines) {
  const Document d = parse_wbt(R"(#VRML_SIM R2023a utf8
EXTERNPROTO "https://example.org/Wall.proto"
IMPORTABLE EXTERNPROTO "https://example.org/Box.proto"
# a comment { [ "
DEF wall(1) Wall {
  translation 1.5 -2e-3, +3   # commas are white space
  name "a \"quoted\" name"
  visible TRUE
  url [ "x.png" "y.png" ]
  appearance NULL
}
Solid {
  children [
    USE wall(1)
    Shape { geometry Box { size 1 2 3 } }
  ]
  boundingObject USE wall(1)
}
)",
                               "t.wbt");
  EXPECT_EQ(d.header, "#VRML_SIM R2023a utf8");
  ASSERT_EQ(d.externprotos.size(), 2u);
  ASSERT_EQ(d.nodes.size(), 2u);
  const Node& wall = *d.nodes[0];
  EXPECT_EQ(wall.type, "Wall");
  EXPECT_EQ(wall.def_name, "wall(1)");
  EXPECT_EQ(wall.line, 5);
  const Field* t = wall.field("translation");
  ASSERT_TRUE(t);
  EXPECT_EQ(t->line, 6);
  EXPECT_EQ(t->value.numbers, (std::vector<double>{1.5, -2e-3, 3}));
  EXPECT_EQ(wall.field("name")->value.strings[0], "a \"quoted\" name");
  EXPECT_EQ(wall.field("visible")->value.bools, std::vector<bool>{true});
  EXPECT_EQ(wall.field("url")->value.strings.size(), 2u);
  EXPECT_TRUE(wall.field("appearance")->value.is_null);
  const Node& solid = *d.nodes[1];
  const auto& kids = solid.field("children")->value.nodes;
  ASSERT_EQ(kids.size(), 2u);
  EXPECT_EQ(kids[0].get(), d.nodes[0].get());  // USE shares the DEF node
  EXPECT_EQ(kids[1]->field("geometry")->value.nodes[0]->line, 15);
  EXPECT_EQ(solid.field("boundingObject")->value.nodes[0].get(), d.nodes[0].get());
}

TEST(WbtParser, LaterDefReplacesEarlierForUse) {
  const Document d = parse_wbt(
      "#VRML_SIM R2023a utf8\nDEF A Box { size 1 1 1 }\nDEF A Box { size 2 2 2 }\nSolid { "
      "boundingObject USE A }\n",
      "t.wbt");
  EXPECT_EQ(d.nodes[2]->field("boundingObject")->value.nodes[0]->line, 3);
}

void expect_parse_error(const std::string& text, int line, const std::string& part) {
  try {
    parse_wbt(text, "bad.wbt");
    ADD_FAILURE() << "expected an Error containing '" << part << "'";
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), "bad.wbt");
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_THAT(e.what(), HasSubstr(part));
  }
}

TEST(WbtParser, MalformedFilesNameTheLine) {
  const std::string h = "#VRML_SIM R2023a utf8\n";
  expect_parse_error("Solid {}\n", 1, "not a Webots world");
  expect_parse_error(h + "Solid {\n  translation 0 0 0\n", 4, "end of the file");
  expect_parse_error(h + "Solid {\n  children [ USE nothing ]\n}\n", 3,
                     "USE 'nothing' before any DEF");
  expect_parse_error(h + "Solid {\n  translation 1.2.3 0 0\n}\n", 3, "malformed number");
  expect_parse_error(h + "Solid {\n  name \"open\n}\n", 3, "not closed");
  expect_parse_error(h + "Solid\n{ children [ Box { } \n", 3,
                     "not closed");  // where the list opens
  expect_parse_error(h + "Solid {\n  translation\n}\n", 4,
                     "expected a value for field 'translation'");
  expect_parse_error(h + "EXTERNPROTO Wall\n", 2, "URL");
  expect_parse_error(h + "[ ]\n", 2, "expected a node");
  std::string deep = h;
  for (int i = 0; i < 300; ++i) deep += "Group { children [\n";
  expect_parse_error(deep, 202, "nested more than 200");
}

}  // namespace
}  // namespace swarmmap::world::wbt

#include "world/world_yaml.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "core/error.hpp"
#include "world/footprint.hpp"
#include "world/scratch_dir.hpp"

namespace swarmmap::world {
namespace {

// Expects an Error whose file is `file`, whose line is `line` and whose text contains `part`.
template <typename F>
void expect_error(F f, const std::string& file, int line, const std::string& part) {
  try {
    f();
    ADD_FAILURE() << "expected an Error containing '" << part << "'";
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), file) << e.what();
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
}

TEST(WorldYaml, ThesisMap1MatchesMapsYaml) {
  if (!shared_present()) GTEST_SKIP() << "../shared missing";
  const World w = load_world_yaml(repo_path("worlds/thesis-map1.yaml"));
  const YAML::Node src = YAML::LoadFile(repo_path("../shared/thesis/maps.yaml"));
  ASSERT_TRUE(w.arena);
  EXPECT_DOUBLE_EQ(w.arena->size_x, 5.0);
  EXPECT_DOUBLE_EQ(w.arena->size_y, 5.0);
  EXPECT_DOUBLE_EQ(w.arena->wall_thickness, 0.1);
  const auto walls = src["maps"]["map1"]["walls"];
  ASSERT_EQ(w.walls.size(), 10u);
  for (std::size_t i = 0; i < 10; ++i) {
    EXPECT_EQ(w.walls[i].name, "wall(" + std::to_string(i) + ")");
    EXPECT_DOUBLE_EQ(w.walls[i].center.x, walls[i][0].as<double>());
    EXPECT_DOUBLE_EQ(w.walls[i].center.y, walls[i][1].as<double>());
    EXPECT_DOUBLE_EQ(w.walls[i].yaw, walls[i][2].as<double>());
    EXPECT_DOUBLE_EQ(w.walls[i].length, walls[i][3].as<double>());
    EXPECT_DOUBLE_EQ(w.walls[i].thickness, 0.08);
    EXPECT_DOUBLE_EQ(w.walls[i].surface.height_m, 0.10);
  }
  const auto boxes = src["maps"]["map1"]["boxes"];
  ASSERT_EQ(w.boxes.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_DOUBLE_EQ(w.boxes[i].center.x, boxes[i][0].as<double>());
    EXPECT_DOUBLE_EQ(w.boxes[i].center.y, boxes[i][1].as<double>());
    EXPECT_DOUBLE_EQ(w.boxes[i].yaw, boxes[i][2].as<double>());
    EXPECT_DOUBLE_EQ(w.boxes[i].length, 0.3);
    EXPECT_DOUBLE_EQ(w.boxes[i].thickness, 0.3);
  }
  ASSERT_EQ(w.sections.size(), 9u);
  for (const auto& s : w.sections) {
    const auto r = src["sections_map1"][std::stoi(s.name)];
    ASSERT_TRUE(r) << s.name;
    EXPECT_DOUBLE_EQ(s.polygon[0].x, r[0].as<double>());
    EXPECT_DOUBLE_EQ(s.polygon[0].y, r[1].as<double>());
    EXPECT_DOUBLE_EQ(s.polygon[2].x, r[2].as<double>());
    EXPECT_DOUBLE_EQ(s.polygon[2].y, r[3].as<double>());
  }
  // Section 4's centre (0.52, -0.01) is in 4 and in no other section.
  int hits = 0;
  for (const auto& s : w.sections)
    hits += s.contains({0.52, -0.01}) ? (s.name == "4" ? 1 : 100) : 0;
  EXPECT_EQ(hits, 1);
  const StartSet* s1 = w.find_start("section1");
  ASSERT_TRUE(s1);
  ASSERT_EQ(s1->poses.size(), 1u);
  EXPECT_DOUBLE_EQ(s1->poses[0].x(), -2.31867);
  EXPECT_DOUBLE_EQ(s1->poses[0].y(), -2.11749);
  EXPECT_DOUBLE_EQ(s1->poses[0].yaw, 1.5708);
  ASSERT_TRUE(w.find_start("section6"));
  const StartSet* team = w.find_start("team");
  ASSERT_TRUE(team);
  ASSERT_EQ(team->poses.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_DOUBLE_EQ(team->poses[i].x(), src["starts"]["team"][i][0].as<double>());
    EXPECT_DOUBLE_EQ(team->poses[i].y(), src["starts"]["team"][i][1].as<double>());
  }
  const Goal* cp = w.find_goal("checkpoint");
  ASSERT_TRUE(cp);
  EXPECT_DOUBLE_EQ(cp->center.x, -0.57);
  EXPECT_DOUBLE_EQ(cp->center.y, 1.14);
  EXPECT_DOUBLE_EQ(cp->radius, 0.6);
}

TEST(WorldYaml, EveryThesisMapHasItsGeometryAndFreeStarts) {
  if (!shared_present()) GTEST_SKIP() << "../shared missing";
  const YAML::Node src = YAML::LoadFile(repo_path("../shared/thesis/maps.yaml"));
  for (int m = 1; m <= 5; ++m) {
    const World w = load_world_yaml(repo_path("worlds/thesis-map" + std::to_string(m) + ".yaml"));
    SCOPED_TRACE(w.name);
    EXPECT_EQ(w.name, "thesis-map" + std::to_string(m));
    EXPECT_EQ(w.walls.size(), 10u);
    EXPECT_EQ(w.boxes.size(), 3u);
    const auto walls = src["maps"]["map" + std::to_string(m)]["walls"];
    for (std::size_t i = 0; i < 10; ++i)
      EXPECT_DOUBLE_EQ(w.walls[i].center.x, walls[i][0].as<double>());
    ASSERT_TRUE(w.find_start("section1"));
    for (const auto& s : w.starts)
      for (const auto& p : s.poses) {
        EXPECT_TRUE(w.arena->inner().contains(p.position)) << s.name;
        // The thesis robot's collision disc (0.078 m) fits at every start.
        EXPECT_GE(clearance(w, p.position), 0.078) << s.name;
      }
  }
}

TEST(WorldYaml, RoundTripThroughTheWriter) {
  ScratchDir dir("yaml");
  const std::string text = R"(name: rt
arena: {center: [1, 2], size: [4, 3], wall_thickness: 0.05, wall_height: 0.2}
walls:
  - {from: [0, 0], to: [1, 1], thickness: 0.02, height: 0.3, reflectance: 0.4}
boxes:
  - {center: [1.5, 2.5], yaw: 0.3, size: [0.2, 0.4]}
polygons:
  - {name: tri, vertices: [[0, 0], [0, 1], [1, 0]]}
discs:
  - {center: [2, 2], radius: 0.25}
sections:
  - {name: A, rect: [0, 0, 1, 1]}
  - {name: B, polygon: [[1, 0], [2, 0], [1.5, 1]]}
starts:
  one: [0.5, 0.5, 0.1]
  pair: [[1, 1, 0], [2, 1, 3.14159]]
goals:
  g: {center: [1, 1], radius: 0.3}
)";
  const World a = load_world_yaml(dir.write("rt.yaml", text));
  EXPECT_NEAR(a.walls[0].center.x, 0.5, 1e-12);
  EXPECT_NEAR(a.walls[0].yaw, kPi / 4, 1e-12);
  EXPECT_NEAR(a.walls[0].length, std::sqrt(2.0), 1e-12);
  EXPECT_DOUBLE_EQ(a.walls[0].surface.reflectance, 0.4);
  EXPECT_EQ(a.boxes[0].name, "box0");
  EXPECT_DOUBLE_EQ(a.boxes[0].thickness, 0.4);
  // The clockwise triangle was turned counter-clockwise.
  EXPECT_GT((a.polygons[0].vertices[1] - a.polygons[0].vertices[0])
                .cross(a.polygons[0].vertices[2] - a.polygons[0].vertices[0]),
            0);
  EXPECT_EQ(a.starts[1].poses.size(), 2u);
  const World b = load_world_yaml(dir.write("rt2.yaml", world_to_yaml(a)));
  EXPECT_EQ(b.name, a.name);
  EXPECT_EQ(b.arena->size_y, a.arena->size_y);
  ASSERT_EQ(b.walls.size(), 1u);
  EXPECT_DOUBLE_EQ(b.walls[0].length, a.walls[0].length);
  EXPECT_DOUBLE_EQ(b.walls[0].surface.reflectance, 0.4);
  EXPECT_DOUBLE_EQ(b.boxes[0].yaw, a.boxes[0].yaw);
  EXPECT_EQ(b.polygons[0].vertices, a.polygons[0].vertices);
  EXPECT_DOUBLE_EQ(b.discs[0].radius, 0.25);
  EXPECT_EQ(b.sections[1].polygon, a.sections[1].polygon);
  EXPECT_EQ(b.starts[1].poses, a.starts[1].poses);
  EXPECT_DOUBLE_EQ(b.goals[0].radius, 0.3);
}

TEST(WorldYaml, BadFilesNameFileAndLine) {
  ScratchDir dir("yamlbad");
  const std::string head = "name: bad\narena: {size: [2, 2]}\n";
  struct Case {
    std::string body;
    int line;
    std::string part;
  };
  const std::vector<Case> cases = {
      {"walls:\n  - {center: [0, 0], length: 1, thikness: 0.1}\n", 4, "thikness"},
      {"walls:\n  - {center: [0, 0]}\n", 4, "length"},
      {"walls:\n  - {center: [0, 0], length: -1}\n", 4, "out of range"},
      {"walls:\n  - {center: [0, 0, 1], length: 1}\n", 4, "2 values"},
      {"walls:\n  - {from: [0, 0], to: [0, 0]}\n", 4, "same point"},
      {"boxes:\n  - {center: [0, 0], size: [0.2, 0]}\n", 4, "positive"},
      {"boxes:\n  - {center: [0, 0], size: x}\n", 4, "number"},
      {"polygons:\n  - {vertices: [[0, 0], [1, 1], [2, 2]]}\n", 4, "zero area"},
      {"discs:\n  - {center: [0, 0], radius: 0.1, reflectance: 2}\n", 4, "out of range"},
      {"boxes:\n  - {name: a, center: [0, 0], size: 1}\n  - {name: a, center: [1, 0], size: 1}\n",
       5, "duplicate"},
      {"sections:\n  - {name: s, rect: [0, 0, -1, 1]}\n", 4, "max > min"},
      {"sections:\n  - {name: s, rect: [0, 0, 1, 1], polygon: [[0, 0], [1, 0], [0, 1]]}\n", 4,
       "exactly one"},
      {"starts:\n  s: [1, 2]\n", 4, "3 values"},
      {"starts:\n  s: [[1, 2, 0], [1, 2]]\n", 4, "3 values"},
      {"goals:\n  g: {center: [0, 0]}\n", 4, "radius"},
      {"wals: []\n", 3, "wals"},
      {"walls: [\n", 4, "YAML syntax"},
  };
  for (std::size_t i = 0; i < cases.size(); ++i) {
    SCOPED_TRACE(cases[i].body);
    const std::string p = dir.write("bad" + std::to_string(i) + ".yaml", head + cases[i].body);
    expect_error([&] { load_world_yaml(p); }, p, cases[i].line, cases[i].part);
  }
  expect_error([&] { load_world_yaml(dir.path("missing.yaml")); }, dir.path("missing.yaml"), 0,
               "file does not exist");
}

}  // namespace
}  // namespace swarmmap::world

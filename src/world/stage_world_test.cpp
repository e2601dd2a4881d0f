// Stage worldfiles (stage_world.hpp), stretched and resolution-given bitmaps (bitmap_world.hpp)
// and a scenario's `world:` mapping (load_world.hpp): hand-written files with hand-worked answers,
// and Stage's own cave.png / simple_rooms.png.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include "core/error.hpp"
#include "world/bitmap_world.hpp"
#include "world/load_world.hpp"
#include "world/scratch_dir.hpp"
#include "world/stage_world.hpp"

namespace swarmmap::world {
namespace {

using ::testing::HasSubstr;

template <typename F>
void expect_error(F f, const std::string& file, int line, const std::string& part) {
  try {
    f();
    ADD_FAILURE() << "expected an Error containing '" << part << "'";
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), file) << e.what();
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_THAT(e.what(), HasSubstr(part));
  }
}

int occupied(const SourceGrid& g) {
  int n = 0;
  for (int y = 0; y < g.occupied.height(); ++y)
    for (int x = 0; x < g.occupied.width(); ++x) n += g.occupied(x, y);
  return n;
}

bool has_warning(const std::vector<std::string>& w, const std::string& part) {
  for (const auto& s : w)
    if (s.find(part) != std::string::npos) return true;
  return false;
}

// 4 x 2 pixels: dark at column 1 of the top row only.
const char* kPicture = "P2\n4 2\n255\n255 0 255 255\n255 255 255 255\n";

TEST(StageWorld, FloorplanAndRobotsThroughIncludesAndDefines) {
  ScratchDir dir("stage");
  dir.write("p.pgm", kPicture);
  std::filesystem::create_directories(dir.path("inc"));
  // The include's bitmap is relative to the world file that names it (the property's file).
  dir.write("inc/map.inc",
            "# as Stage's map.inc: a floorplan is a model with a boundary\n"
            "define floorplan model\n(\n  color \"gray30\"\n  boundary 1\n  gui_nose 0\n)\n"
            "define bot position ( size [0.3 0.3 0.2] drive \"diff\" ranger( sensor( range [0 "
            "5] ) ) )\n");
  const std::string path = dir.write("w.world",
                                     "include \"inc/map.inc\"\n"                     // 1
                                     "resolution 0.02\n"                             // 2
                                     "interval_sim 100\n"                            // 3
                                     "window ( size [ 600 700 ] scale 30 )\n"        // 4
                                     "floorplan\n"                                   // 5
                                     "(\n"                                           // 6
                                     "  name \"cave\"\n"                             // 7
                                     "  bitmap \"p.pgm\"\n"                          // 8
                                     "  size [8 4 0.8]\n"                            // 9
                                     "  pose [1 -2 0 0]\n"                           // 10
                                     ")\n"                                           // 11
                                     "bot( pose [ 0.5 -2.5 0 90 ] name \"r0\" )\n"   // 12
                                     "pioneer2dx( pose [ -1 -1 0 -45 ] )\n"          // 13
                                     "define block model ( size [0.5 0.25 0.5] )\n"  // 14
                                     "block( pose [ 2 -1 0 30 ] )\n"                 // 15
                                     "camera( pose [ 0 0 0 0 ] )\n");                // 16
  std::vector<std::string> warnings;
  const World w = load_world(path).world;
  (void)w;
  const World s = load_stage_world(path, {}, warnings);
  EXPECT_EQ(s.name, "w");
  // The picture: 2 m pixels, centred on the pose (1, -2): lower-left corner (-3, -4).
  ASSERT_TRUE(s.source_grid);
  EXPECT_DOUBLE_EQ(s.source_grid->resolution_m, 2.0);
  EXPECT_EQ(s.source_grid->origin, (Vec2{-3.0, -4.0}));
  EXPECT_EQ(occupied(*s.source_grid), 1);
  EXPECT_EQ(s.source_grid->occupied(1, 1), 1);  // top row, column 1
  // boundary 1 from the define: an arena round the picture, walls of the size's z.
  ASSERT_TRUE(s.arena);
  EXPECT_EQ(s.arena->center, (Vec2{1.0, -2.0}));
  EXPECT_DOUBLE_EQ(s.arena->size_x, 8.0);
  EXPECT_DOUBLE_EQ(s.arena->size_y, 4.0);
  EXPECT_DOUBLE_EQ(s.arena->wall_height, 0.8);
  // One grid box (the dark pixel) and the block: 0.5 x 0.25 at (2, -1), yaw 30 deg.
  ASSERT_EQ(s.boxes.size(), 2u);
  EXPECT_EQ(s.boxes[1].name, "block:0");
  EXPECT_EQ(s.boxes[1].center, (Vec2{2.0, -1.0}));
  EXPECT_NEAR(s.boxes[1].yaw, std::numbers::pi / 6, 1e-12);
  EXPECT_DOUBLE_EQ(s.boxes[1].length, 0.5);
  EXPECT_DOUBLE_EQ(s.boxes[1].thickness, 0.25);
  EXPECT_EQ(s.boxes[1].source_line, 15);
  // Robots: named (r0) or by type and count (pioneer2dx:0, known without pioneer.inc); both.
  ASSERT_EQ(s.starts.size(), 3u);
  EXPECT_EQ(s.starts[0].name, "r0");
  EXPECT_DOUBLE_EQ(s.starts[0].poses[0].x(), 0.5);
  EXPECT_DOUBLE_EQ(s.starts[0].poses[0].y(), -2.5);
  EXPECT_NEAR(s.starts[0].poses[0].yaw, std::numbers::pi / 2, 1e-12);
  EXPECT_EQ(s.starts[1].name, "pioneer2dx:0");
  EXPECT_NEAR(s.starts[1].poses[0].yaw, -std::numbers::pi / 4, 1e-12);
  EXPECT_EQ(s.starts[2].name, "robots");
  EXPECT_EQ(s.starts[2].poses.size(), 2u);
  // Notes: resolution and window ignored, the camera skipped; the clock setting silently.
  EXPECT_TRUE(has_warning(warnings, path + ":2: resolution")) << warnings.size();
  EXPECT_TRUE(has_warning(warnings, path + ":4: window"));
  EXPECT_TRUE(has_warning(warnings, path + ":16: camera 'camera'"));
  EXPECT_FALSE(has_warning(warnings, "interval_sim"));
  EXPECT_EQ(warnings.size(), 3u);
}

TEST(StageWorld, WithoutItsIncludeFloorplanIsKnownAndATurnedPictureKeepsNoGrid) {
  ScratchDir dir("stage-noinc");
  dir.write("p.pgm", kPicture);
  const std::string path = dir.write(
      "w.world",
      "include \"map.inc\"\nfloorplan( bitmap \"p.pgm\" size [8 4 0.5] pose [0 0 0 90] )\n");
  std::vector<std::string> warnings;
  const World s = load_stage_world(path, {}, warnings);
  EXPECT_TRUE(has_warning(warnings, path + ":1: include 'map.inc' not found"));
  // Turned by 90 deg: no axis-aligned grid; the dark pixel's box (centre (-1, 1) before the
  // turn) lies at (-1, -1); the boundary (floorplan's default) becomes four walls.
  EXPECT_FALSE(s.source_grid);
  EXPECT_FALSE(s.arena);
  ASSERT_EQ(s.boxes.size(), 1u);
  EXPECT_NEAR(s.boxes[0].center.x, -1.0, 1e-12);
  EXPECT_NEAR(s.boxes[0].center.y, -1.0, 1e-12);
  EXPECT_EQ(s.walls.size(), 4u);
}

TEST(StageWorld, WhatCannotBeReadIsAnErrorWithFileAndLine) {
  ScratchDir dir("stage-bad");
  dir.write("p.pgm", kPicture);
  std::vector<std::string> w;
  const StageOptions o;
  const auto parse = [&](const std::string& text) {
    parse_stage_world(text, dir.path("b.world"), o, w);
  };
  const std::string f = dir.path("b.world");
  expect_error([&] { parse("floorplan\n(\n  bitmap \"p.pgm\"\n"); }, f, 4, "never closed");
  expect_error([&] { parse("pioneer2dx( pose [1 2 x 0] )\n"); }, f, 1, "pose: 'x' is not a number");
  expect_error([&] { parse("pioneer2dx( pose [1 2] )\n"); }, f, 1, "pose: expected [x y z a]");
  expect_error([&] { parse("\n\nname \"open\n"); }, f, 3, "string not closed");
  expect_error([&] { parse("define a b ( )\ndefine b a ( )\na( pose [0 0 0 0] )\n"); }, f, 3,
               "cycle");
  expect_error([&] { parse("floorplan( bitmap \"none.png\" size [1 1 1] )\n"); }, f, 1,
               "does not exist");
  expect_error([&] { parse("pioneer2dx( name \"a\" )\npioneer2dx( name \"a\" )\n"); }, f, 2,
               "used twice (first at line 1)");
  expect_error([&] { parse(")\n"); }, f, 1, "expected include, define");
  expect_error([&] { parse("position( spose[0] [1 2 3] )\n"); }, f, 1, "indexed properties");
}

// Stage's example cave (16 m) and simple_rooms pictures: the counts of docs/world-format.md.
TEST(StageWorld, StageBitmapsAsFloorplans) {
  const std::string cave = repo_path("../shared/datasets/stage/cave.png");
  const std::string rooms = repo_path("../shared/datasets/stage/simple_rooms.png");
  if (!std::filesystem::exists(cave)) GTEST_SKIP() << "../shared is not present";
  ScratchDir dir("stage-cave");
  const std::string path =
      dir.write("cave.world", "floorplan( name \"cave\" bitmap \"" + cave +
                                  "\" size [16 16 0.8] pose [0 0 0 0] )\n"
                                  "position( name \"r0\" pose [-6.675 -5.85 0 45] )\n"
                                  "floorplan( bitmap \"" +
                                  rooms + "\" size [20 15 0.5] pose [30 0 0 0] )\n");
  std::vector<std::string> warnings;
  const World s = load_stage_world(path, {}, warnings);
  // Two pictures: boxes of both, the first's arena as walls beside the second's, no grid.
  EXPECT_FALSE(s.source_grid);
  EXPECT_EQ(s.walls.size(), 8u);
  const std::string one =
      dir.write("one.world", "floorplan( bitmap \"" + cave + "\" size [16 16 0.8] )\n");
  const World c = load_stage_world(one, {}, warnings);
  ASSERT_TRUE(c.source_grid);
  EXPECT_EQ(occupied(*c.source_grid), 5270);
  EXPECT_EQ(c.boxes.size(), 486u);
  EXPECT_DOUBLE_EQ(c.source_grid->resolution_m, 0.032);
  ASSERT_TRUE(c.arena);
  EXPECT_EQ(
      s.boxes.size(), c.boxes.size() + [&] {
        BitmapOptions bo;
        bo.width_m = 20;
        bo.height_m = 15;
        return load_bitmap_world(rooms, bo).boxes.size();
      }());
  ASSERT_EQ(s.starts.size(), 1u);
  EXPECT_NEAR(s.starts[0].poses[0].yaw, std::numbers::pi / 4, 1e-12);
}

// A size of another aspect than the picture's stretches it, as Stage does: resampled onto the
// finer pixel side, with a warning naming the direction and the sizes that keep the aspect.
TEST(BitmapWorld, AStretchedSizeIsResampledWithAWarning) {
  ScratchDir dir("stretch");
  const std::string p = dir.write("p.pgm", kPicture);
  BitmapOptions bo;
  bo.width_m = 2.0;   // 0.5 m per pixel across
  bo.height_m = 2.0;  // 1 m per pixel up: stretched vertically by 2
  std::vector<std::string> warnings;
  const World w = load_bitmap_world(p, bo, &warnings);
  ASSERT_TRUE(w.source_grid);
  EXPECT_DOUBLE_EQ(w.source_grid->resolution_m, 0.5);
  ASSERT_EQ(w.source_grid->occupied.width(), 4);
  ASSERT_EQ(w.source_grid->occupied.height(), 4);
  // The dark pixel (column 1, top row) covers the top two cell rows of column 1.
  EXPECT_EQ(occupied(*w.source_grid), 2);
  EXPECT_EQ(w.source_grid->occupied(1, 3), 1);
  EXPECT_EQ(w.source_grid->occupied(1, 2), 1);
  EXPECT_EQ(w.source_grid->origin, (Vec2{-1.0, -1.0}));
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_THAT(warnings[0], HasSubstr("stretches the 4 x 2 pixel image vertically by 2"));
  EXPECT_THAT(warnings[0], HasSubstr("2x1 or 4x2"));
  // Within 1 %: no stretch, no warning.
  warnings.clear();
  bo.height_m = 1.005;
  EXPECT_EQ(load_bitmap_world(p, bo, &warnings).source_grid->occupied.height(), 2);
  EXPECT_TRUE(warnings.empty());
}

TEST(BitmapWorld, AResolutionInMetresPerPixelGivesTheSize) {
  ScratchDir dir("resolution");
  const std::string p = dir.write("p.pgm", kPicture);
  LoadOptions o;
  o.bitmap_resolution_m = 0.25;
  const World w = load_world(p, o).world;
  ASSERT_TRUE(w.source_grid);
  EXPECT_DOUBLE_EQ(w.source_grid->resolution_m, 0.25);
  EXPECT_EQ(w.source_grid->origin, (Vec2{-0.5, -0.25}));
  o.bitmap_width_m = 1.0;
  o.bitmap_height_m = 0.5;
  expect_error([&] { load_world(p, o); }, p, 0, "not both");
}

// `world:` of a scenario: a path, or a mapping whose keys belong to the world's kind.
TEST(WorldSource, MappingKeysPerKindAndTheResolvedFormRoundTrips) {
  const auto src = [](const std::string& text) {
    return read_world_source(ConfigNode::parse(text, "s.yaml").at("world"), "/base");
  };
  WorldSource a = src("world: {file: cave.png, size_m: [16, 12], boundary: true}\n");
  EXPECT_EQ(a.path, "/base/cave.png");
  EXPECT_DOUBLE_EQ(a.options.bitmap_width_m, 16);
  EXPECT_DOUBLE_EQ(a.options.bitmap_height_m, 12);
  EXPECT_TRUE(a.options.bitmap_boundary);
  WorldSource b = src("world: {file: /m/arena.map, cell_m: 0.25}\n");
  EXPECT_EQ(b.path, "/m/arena.map");
  EXPECT_DOUBLE_EQ(b.options.cell_size_m, 0.25);
  WorldSource c = src("world: {file: c.pgm, resolution_m: 0.05}\n");
  EXPECT_DOUBLE_EQ(c.options.bitmap_resolution_m, 0.05);
  EXPECT_EQ(src("world: x.wbt\n").path, "/base/x.wbt");
  // Round trip: the resolved form reads back to the same options.
  for (const WorldSource& w : {a, b, c}) {
    YAML::Node n;
    n["world"] = world_source_yaml(w);
    const WorldSource back = src(YAML::Dump(n));
    EXPECT_EQ(back.path, w.path);
    EXPECT_EQ(back.options.bitmap_width_m, w.options.bitmap_width_m);
    EXPECT_EQ(back.options.bitmap_height_m, w.options.bitmap_height_m);
    EXPECT_EQ(back.options.bitmap_resolution_m, w.options.bitmap_resolution_m);
    EXPECT_EQ(back.options.bitmap_boundary, w.options.bitmap_boundary);
    EXPECT_EQ(back.options.cell_size_m, w.options.cell_size_m);
  }
  EXPECT_TRUE(world_source_yaml(src("world: x.wbt\n")).IsScalar());
  expect_error([&] { src("world: {file: a.map,\n  size_m: [1, 1]}\n"); }, "s.yaml", 2,
               "applies to bitmap (.png, .pgm) worlds only, not '/base/a.map'");
  expect_error([&] { src("world: {file: a.png,\n  cell_m: 1}\n"); }, "s.yaml", 2,
               "applies to Moving AI .map worlds only");
  expect_error([&] { src("world: {file: a.png}\n"); }, "s.yaml", 1, "needs size_m");
  expect_error([&] { src("world: {file: a.png, size_m: [1, 1], resolution_m: 1}\n"); }, "s.yaml", 1,
               "not both");
  expect_error([&] { src("world: a.png\n"); }, "s.yaml", 1, "needs its size in metres");
  expect_error([&] { src("world: {file: a.wbt, sise_m: 1}\n"); }, "s.yaml", 1, "sise_m");
}

}  // namespace
}  // namespace swarmmap::world

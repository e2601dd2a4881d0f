// Tests of the image-based worlds: PGM and PNG reading, ROS map_server maps, Stage bitmaps, and
// the load_world dispatch.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <png.h>
#include <sys/resource.h>
#include <zlib.h>

#include <cstring>
#include <fstream>
#include <iterator>

#include "core/error.hpp"
#include "world/bitmap_world.hpp"
#include "world/gray_image.hpp"
#include "world/load_world.hpp"
#include "world/ros_map.hpp"
#include "world/scratch_dir.hpp"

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

// A 4 x 3 P5 image, row 0 at the top: black top-left, white elsewhere, mid grey bottom-right.
std::string p5_4x3() {
  std::string px(12, static_cast<char>(254));
  px[0] = 0;
  px[11] = static_cast<char>(128);
  return "P5\n# made by a test\n4 3\n255\n" + px;
}

void write_png_gray(const std::string& path, int w, int h, const std::vector<std::uint8_t>& px) {
  png_image img;
  std::memset(&img, 0, sizeof img);
  img.version = PNG_IMAGE_VERSION;
  img.width = static_cast<png_uint_32>(w);
  img.height = static_cast<png_uint_32>(h);
  img.format = PNG_FORMAT_GRAY;
  ASSERT_TRUE(png_image_write_to_file(&img, path.c_str(), 0, px.data(), 0, nullptr)) << img.message;
}

TEST(GrayImage, ReadsP5AndP2) {
  ScratchDir dir("pgm");
  const GrayImage a = read_pgm(dir.write("a.pgm", p5_4x3()));
  EXPECT_EQ(a.width, 4);
  EXPECT_EQ(a.height, 3);
  EXPECT_EQ(a.at(0, 0), 0);
  EXPECT_EQ(a.at(3, 2), 128);
  EXPECT_EQ(a.at(1, 0), 254);
  const GrayImage b = read_pgm(dir.write("b.pgm", "P2\n3 2\n# c\n15\n0 15 7\n1 2 3\n"));
  EXPECT_EQ(b.max_value, 15);
  EXPECT_EQ(b.gray, (std::vector<std::uint16_t>{0, 15, 7, 1, 2, 3}));
  EXPECT_DOUBLE_EQ(b.value(1, 0), 1.0);
  // 16-bit binary, big-endian.
  const GrayImage c = read_pgm(
      dir.write("c.pgm", std::string("P5 2 1 1000\n") + '\x03' + '\xe8' + '\x00' + '\x01'));
  EXPECT_EQ(c.gray, (std::vector<std::uint16_t>{1000, 1}));
}

TEST(GrayImage, MalformedPgmNamesTheLine) {
  ScratchDir dir("pgmbad");
  const std::string p1 = dir.write("1.pgm", "P3\n1 1\n255\n0\n");
  expect_error([&] { read_pgm(p1); }, p1, 1, "P5 or P2");
  const std::string p2 = dir.write("2.pgm", "P5\n4 3\n255\n" + std::string(5, 'a'));
  expect_error([&] { read_pgm(p2); }, p2, 4, "5 of 12 pixels");
  const std::string p3 = dir.write("3.pgm", "P2\n2 2\n10\n1 2\n3 11\n");
  expect_error([&] { read_pgm(p3); }, p3, 5, "above the maximum");
  const std::string p4 = dir.write("4.pgm", "P2\n2 2\n10\n1 2\n3\n");
  expect_error([&] { read_pgm(p4); }, p4, 6, "3 of 4 pixels");
  const std::string p5 = dir.write("5.pgm", "P5\n# only a comment\n");
  expect_error([&] { read_pgm(p5); }, p5, 3, "width");
  const std::string p6 = dir.write("6.pgm", "P5\n0 3\n255\n");
  expect_error([&] { read_pgm(p6); }, p6, 2, "empty");
  const std::string p7 = dir.write("7.pgm", "P5\n2 x\n255\n");
  expect_error([&] { read_pgm(p7); }, p7, 2, "height");
  const std::string p8 = dir.write("8.pgm", "P5\n2 2\n70000\n");
  expect_error([&] { read_pgm(p8); }, p8, 3, "1..65535");
}

// Peak resident memory of this process so far (bytes).
long long peak_rss_bytes() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<long long>(u.ru_maxrss) * 1024;
}

// A header claiming far more pixels than the file holds is refused before the raster is
// allocated (issue 14 item 30): one Error naming the file, and the process's peak memory grows
// by far less than the 0.8 GB (PGM) or 1.6 GB (PNG) the header claims.
TEST(GrayImage, AShortFileWithAHugeHeaderIsRefusedBeforeAllocating) {
  ScratchDir dir("hugeheader");
  const long long before = peak_rss_bytes();
  const std::string pgm = dir.write("huge.pgm", "P5\n20000 20000\n255\n" + std::string(8, 'x'));
  expect_error([&] { read_pgm(pgm); }, pgm, 4, "pixel data ends after 8 of 400000000 pixels");
  const std::string pgm2 = dir.write("huge2.pgm", "P2\n20000 20000\n255\n1 2 3\n");
  expect_error([&] { read_pgm(pgm2); }, pgm2, 5, "pixel data ends after 3 of 400000000 pixels");
  // A valid 3 x 2 PNG whose IHDR is rewritten to 20000 x 20000 (its CRC made right again).
  const std::string small = dir.path("small.png");
  write_png_gray(small, 3, 2, {0, 100, 255, 255, 255, 7});
  std::string bytes;
  {
    std::ifstream in(small, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  ASSERT_EQ(bytes.substr(12, 4), "IHDR");
  for (int k : {16, 20}) {  // width, height: big-endian 32-bit
    const std::uint32_t v = 20000;
    for (int b = 0; b < 4; ++b) bytes[k + b] = static_cast<char>(v >> (24 - 8 * b));
  }
  const auto crc =
      static_cast<std::uint32_t>(crc32(0L, reinterpret_cast<const Bytef*>(bytes.data() + 12), 17));
  for (int b = 0; b < 4; ++b) bytes[29 + b] = static_cast<char>(crc >> (24 - 8 * b));
  const std::string png = dir.write("huge.png", bytes);
  try {
    read_png(png);
    ADD_FAILURE() << "read a 20000 x 20000 PNG from " << bytes.size() << " bytes";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("cannot be held in a"));
  }
  EXPECT_LT(peak_rss_bytes() - before, 200LL << 20);
}

TEST(GrayImage, ReadsPngAndRejectsBrokenOnes) {
  ScratchDir dir("png");
  const std::string p = dir.path("g.png");
  write_png_gray(p, 3, 2, {0, 100, 255, 255, 255, 7});
  const GrayImage g = read_png(p);
  EXPECT_EQ(g.width, 3);
  EXPECT_EQ(g.gray, (std::vector<std::uint16_t>{0, 100, 255, 255, 255, 7}));
  EXPECT_TRUE(g.alpha.empty());
  const std::string bad = dir.write("bad.png", "\x89PNG\r\n\x1a\n garbage");
  expect_error([&] { read_png(bad); }, bad, 0, "PNG");
  const std::string gif = dir.write("x.gif", "GIF89a");
  expect_error([&] { read_gray_image(gif); }, gif, 0, "unsupported image type");
}

TEST(RosMap, CellsFollowMapServerSemantics) {
  ScratchDir dir("ros");
  dir.write("m.pgm", p5_4x3());
  const std::string y = dir.write("m.yaml",
                                  "image: m.pgm\nresolution: 0.05\norigin: [-1.0, 2.0, 0.0]\n"
                                  "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n");
  std::vector<std::string> warnings;
  const World w = load_ros_map(y, {}, warnings);
  EXPECT_TRUE(warnings.empty());
  ASSERT_TRUE(w.source_grid);
  const auto& g = *w.source_grid;
  EXPECT_DOUBLE_EQ(g.resolution_m, 0.05);
  EXPECT_EQ(g.origin, (Vec2{-1.0, 2.0}));
  // Black top-left pixel (p = 1) is occupied: image row 0 is grid row 2 (north). Grey 128 has
  // p = 0.498, below 0.65: not occupied.
  Grid<std::uint8_t> want(4, 3, 0);
  want(0, 2) = 1;
  EXPECT_EQ(g.occupied, want);
  ASSERT_EQ(w.boxes.size(), 1u);
  EXPECT_DOUBLE_EQ(w.boxes[0].center.x, -1.0 + 0.025);
  EXPECT_DOUBLE_EQ(w.boxes[0].center.y, 2.0 + 2.5 * 0.05);
  // negate: white is occupied, black free; the grey 128 (p = 0.502) still below 0.65.
  const std::string n = dir.write("n.yaml",
                                  "image: m.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 1\n"
                                  "occupied_thresh: 0.65\nfree_thresh: 0.196\nmode: trinary\n");
  const World wn = load_ros_map(n, {}, warnings);
  std::size_t occ = 0;
  for (auto c : wn.source_grid->occupied.cells()) occ += c;
  EXPECT_EQ(occ, 10u);
  EXPECT_EQ(wn.source_grid->occupied(0, 2), 0);
  EXPECT_EQ(wn.source_grid->occupied(3, 0), 0);
}

TEST(RosMap, OriginYawRotatesTheBoxesAndSaysSo) {
  ScratchDir dir("rosyaw");
  dir.write("m.pgm", p5_4x3());
  const std::string y =
      dir.write("m.yaml",
                "image: m.pgm\nresolution: 1\norigin: [0, 0, 1.5707963267948966]\n"
                "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n");
  std::vector<std::string> warnings;
  const World w = load_ros_map(y, {}, warnings);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_THAT(warnings[0], HasSubstr(":3: origin yaw"));
  EXPECT_FALSE(w.source_grid);
  ASSERT_EQ(w.boxes.size(), 1u);
  // Cell (0, 2) centre (0.5, 2.5) turned 90 degrees about the origin: (-2.5, 0.5).
  EXPECT_NEAR(w.boxes[0].center.x, -2.5, 1e-12);
  EXPECT_NEAR(w.boxes[0].center.y, 0.5, 1e-12);
}

TEST(RosMap, BadYamlNamesFileAndLine) {
  ScratchDir dir("rosbad");
  dir.write("m.pgm", p5_4x3());
  const std::string good =
      "image: m.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\n"
      "occupied_thresh: 0.65\nfree_thresh: 0.196\n";
  struct Case {
    std::string text;
    int line;
    std::string part;
  };
  const std::vector<Case> cases = {
      {"image: m.pgm\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.1\n", 1,
       "resolution"},
      {good + "colour: 1\n", 7, "colour"},
      {"image: m.pgm\nresolution: -1\norigin: [0, 0, 0]\noccupied_thresh: 0.65\nfree_thresh: 0.1\n",
       2, "out of range"},
      {"image: m.pgm\nresolution: 1\norigin: [0, 0]\noccupied_thresh: 0.65\nfree_thresh: 0.1\n", 3,
       "3 values"},
      {"image: m.pgm\nresolution: 1\norigin: [0, 0, 0]\nnegate: 2\noccupied_thresh: "
       "0.65\nfree_thresh: 0.1\n",
       4, "negate"},
      {"image: m.pgm\nresolution: 1\norigin: [0, 0, 0]\noccupied_thresh: 0.2\nfree_thresh: 0.5\n",
       1, "free_thresh"},
      {"image: m.pgm\nresolution: 1\norigin: [0, 0, 0]\noccupied_thresh: 0.6\nfree_thresh: "
       "0.1\nmode: fancy\n",
       6, "fancy"},
      {"image: none.pgm\nresolution: 1\norigin: [0, 0, 0]\noccupied_thresh: 0.6\nfree_thresh: "
       "0.1\n",
       1, "does not exist"},
  };
  for (std::size_t i = 0; i < cases.size(); ++i) {
    SCOPED_TRACE(cases[i].text);
    const std::string p = dir.write("bad" + std::to_string(i) + ".yaml", cases[i].text);
    std::vector<std::string> warnings;
    expect_error([&] { load_ros_map(p, {}, warnings); }, p, cases[i].line, cases[i].part);
  }
}

TEST(BitmapWorld, DarkPixelsAreWallsCentredOnTheOrigin) {
  ScratchDir dir("bmp");
  const std::string p = dir.path("b.png");
  // 4 x 2: the top-right pixel is dark, one grey pixel at 0.5 exactly is not.
  write_png_gray(p, 4, 2, {255, 255, 255, 10, 128, 255, 255, 255});
  BitmapOptions opt;
  opt.width_m = 2.0;
  opt.height_m = 1.0;
  const World w = load_bitmap_world(p, opt);
  ASSERT_TRUE(w.source_grid);
  EXPECT_DOUBLE_EQ(w.source_grid->resolution_m, 0.5);
  EXPECT_EQ(w.source_grid->origin, (Vec2{-1.0, -0.5}));
  Grid<std::uint8_t> want(4, 2, 0);
  want(3, 1) = 1;
  EXPECT_EQ(w.source_grid->occupied, want);
  opt.height_m = 2.0;  // another aspect: stretched as Stage does (stage_world_test.cpp), warned
  std::vector<std::string> warnings;
  EXPECT_EQ(load_bitmap_world(p, opt, &warnings).source_grid->occupied.height(), 4);
  EXPECT_EQ(warnings.size(), 1u);
  opt.width_m = 0;
  expect_error([&] { load_bitmap_world(p, opt); }, p, 0, "--size");
}

TEST(LoadWorld, DispatchesOnExtensionAndKeys) {
  ScratchDir dir("dispatch");
  dir.write("m.pgm", p5_4x3());
  const std::string ros = dir.write("ros.yaml",
                                    "image: m.pgm\nresolution: 0.5\norigin: [0, 0, 0]\n"
                                    "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n");
  EXPECT_TRUE(load_world(ros).world.source_grid);
  const std::string yw = dir.write("w.yml", "name: w\ndiscs: [{center: [0, 0], radius: 1}]\n");
  EXPECT_EQ(load_world(yw).world.discs.size(), 1u);
  LoadOptions opt;
  opt.bitmap_width_m = opt.bitmap_height_m = 0;
  expect_error([&] { load_world(dir.path("m.pgm"), opt); }, dir.path("m.pgm"), 0, "size in metres");
  opt.bitmap_width_m = 4;
  opt.bitmap_height_m = 3;
  EXPECT_EQ(load_world(dir.path("m.pgm"), opt).world.source_grid->occupied.width(), 4);
  const std::string txt = dir.write("w.txt", "x");
  expect_error([&] { load_world(txt); }, txt, 0, "unknown world type");
  expect_error([&] { load_world(dir.path("none.wbt")); }, dir.path("none.wbt"), 0,
               "does not exist");
  const std::string list = dir.write("l.yaml", "- 1\n- 2\n");
  expect_error([&] { load_world(list); }, list, 1, "expected a world");
  if (shared_present()) {
    const auto lw = load_world(repo_path("../shared/thesis/RobotDiferencial.wbt"));
    EXPECT_EQ(lw.world.robots.size(), 3u);
    EXPECT_EQ(lw.warnings.size(), 1u);
  }
}

TEST(LoadWorld, ParseSize) {
  double w = 0, h = 0;
  parse_size("16x12.5", w, h);
  EXPECT_DOUBLE_EQ(w, 16);
  EXPECT_DOUBLE_EQ(h, 12.5);
  for (const char* bad : {"16", "x16", "16x", "16x-1", "axb", "16x16x", "0x1", "nanx1"})
    EXPECT_THROW(parse_size(bad, w, h), Error) << bad;
}

}  // namespace
}  // namespace swarmmap::world

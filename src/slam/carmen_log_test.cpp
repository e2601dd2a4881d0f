// The CARMEN reader on logs written by the test (every kind, bad lines, bzip2 made with libbz2,
// truncated and corrupt bzip2) and on the checked-in slice of the Intel Research Lab log.
#include "slam/carmen_log.hpp"

#include <bzlib.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "core/error.hpp"

namespace swarmmap::slam {
namespace {

std::string temp_path(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / "swarmmap_carmen_test";
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

std::string write_text(const std::string& name, const std::string& text) {
  const std::string p = temp_path(name);
  std::ofstream(p, std::ios::binary) << text;
  return p;
}

std::string flaser(int n, double r, double x, double t, const char* kind = "FLASER") {
  std::ostringstream s;
  s << kind << ' ' << n;
  for (int i = 0; i < n; ++i) s << ' ' << (i == 3 ? 81.83 : r);
  s << ' ' << x << " 0 0 " << x << " 0 0 " << std::fixed << t << " nohost " << t - 100 << '\n';
  return s.str();
}

std::string small_log() {
  std::string s = "# a comment\n\nPARAM robot_front_laser_offset 0.0 nohost 0\n";
  s += "ODOM 1.5 -2 0.25 0.3 0.01 0 1000.5 nohost 0.5\n";
  s += flaser(180, 2.0, 1.5, 1000.6);
  s += "SYNC tag 1000.7 nohost 0.7\n";
  s += flaser(180, 3.0, 1.6, 1000.55, "RLASER");  // a stamp that steps backwards
  s += "TRUEPOS 1 2 3 1 2 3 1000.8 nohost 0.8\n";
  // ROBOTLASER1: type start fov res maxrange accuracy remission_mode n ranges m remissions ...
  s += "ROBOTLASER1 0 -1.5 3.0 0.5 8.0 0.01 0 7 1 2 3 4 8.5 6 7 2 0.1 0.2 "
       "0.1 0.2 0.3 0.4 0.5 0.6 0.7 0.8 0.9 1.0 1.1 1001.0 host 1.0\n";
  s += "ODOM 1.6 -2 0.26 0.3 0.01 0 1001.5 nohost 1.5\n";
  return s;
}

TEST(CarmenReader, ReadsEveryKindAndCountsTheRest) {
  const CarmenLog log = read_carmen_log(write_text("kinds.clf", small_log()));
  ASSERT_EQ(log.odometry.size(), 2u);
  ASSERT_EQ(log.lasers.size(), 3u);
  EXPECT_EQ(log.stats.lines, 10);
  EXPECT_EQ(log.stats.comments, 2);
  EXPECT_EQ(log.stats.skipped.at("PARAM"), 1);
  EXPECT_EQ(log.stats.skipped.at("SYNC"), 1);
  EXPECT_EQ(log.stats.skipped.at("TRUEPOS"), 1);
  EXPECT_EQ(log.stats.front_laser, 1);
  EXPECT_EQ(log.stats.rear_laser, 1);
  EXPECT_EQ(log.stats.robot_laser, 1);
  EXPECT_EQ(log.stats.laser_stamps_backwards, 1);

  const OdometryRecord& o = log.odometry[0];
  EXPECT_DOUBLE_EQ(o.pose.x(), 1.5);
  EXPECT_DOUBLE_EQ(o.pose.y(), -2.0);
  EXPECT_DOUBLE_EQ(o.pose.yaw, 0.25);
  EXPECT_DOUBLE_EQ(o.tv_m_s, 0.3);
  EXPECT_DOUBLE_EQ(o.timestamp_s, 1000.5);
  EXPECT_EQ(o.line, 4);

  const LaserRecord& f = log.lasers[0];
  EXPECT_EQ(f.source, LaserSource::Front);
  ASSERT_EQ(f.ranges_m.size(), 180u);
  EXPECT_NEAR(f.start_angle_rad, -kPi / 2, 1e-12);
  EXPECT_NEAR(f.angle_step_rad, deg2rad(1.0), 1e-12);
  EXPECT_NEAR(f.bearing(179), deg2rad(89.0), 1e-12);
  EXPECT_DOUBLE_EQ(f.max_range_m, 80.0);
  EXPECT_TRUE(f.is_return(0));
  EXPECT_FALSE(f.is_return(3));  // 81.83 m: nothing seen
  EXPECT_DOUBLE_EQ(f.timestamp_s, 1000.6);
  EXPECT_DOUBLE_EQ(f.odom_pose.x(), 1.5);
  EXPECT_EQ(f.line, 5);
  // Stamps stay in file order: the rear scan's is earlier than the front scan's.
  EXPECT_LT(log.lasers[1].timestamp_s, log.lasers[0].timestamp_s);
  EXPECT_EQ(log.lasers[1].source, LaserSource::Rear);

  const LaserRecord& r = log.lasers[2];
  EXPECT_EQ(r.source, LaserSource::Robot);
  ASSERT_EQ(r.ranges_m.size(), 7u);
  EXPECT_DOUBLE_EQ(r.start_angle_rad, -1.5);
  EXPECT_DOUBLE_EQ(r.angle_step_rad, 0.5);
  EXPECT_DOUBLE_EQ(r.max_range_m, 8.0);
  EXPECT_FALSE(r.is_return(4));  // 8.5 >= 8 m
  EXPECT_TRUE(r.is_return(5));
  EXPECT_DOUBLE_EQ(r.laser_pose.x(), 0.1);
  EXPECT_DOUBLE_EQ(r.odom_pose.x(), 0.4);
  EXPECT_DOUBLE_EQ(r.odom_pose.yaw, 0.6);
  EXPECT_DOUBLE_EQ(r.timestamp_s, 1001.0);
  EXPECT_EQ(log.stats.no_returns, 2 + 1);
}

TEST(CarmenReader, MaximumRangeFromParam) {
  std::string s = "PARAM robot_front_laser_max 2.5 nohost 0\n" + flaser(180, 2.6, 0, 5.0) +
                  flaser(180, 2.4, 0, 5.2);
  const CarmenLog log = read_carmen_log(write_text("param.clf", s));
  ASSERT_EQ(log.lasers.size(), 2u);
  EXPECT_DOUBLE_EQ(log.lasers[0].max_range_m, 2.5);
  EXPECT_FALSE(log.lasers[0].is_return(0));
  EXPECT_TRUE(log.lasers[1].is_return(0));
  EXPECT_FALSE(log.lasers[1].is_return(3));
}

void expect_error(const std::string& text, int line, const std::string& needle) {
  const std::string p = write_text("bad.clf", text);
  try {
    read_carmen_log(p);
    FAIL() << "no error for: " << text;
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), p);
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

TEST(CarmenReader, MalformedLinesNameFileLineAndField) {
  const std::string good = "ODOM 0 0 0 0 0 0 1.0 nohost 0\n";
  expect_error(good + "ODOM 0 0 0 0 0 0 1.0\n", 2, "ODOM: 8 fields, expected at least 10");
  expect_error(good + good + "ODOM 0 0 zero 0 0 0 1.0 nohost 0\n", 3, "field 3 (theta): 'zero'");
  std::string cut = flaser(180, 1.0, 0, 2.0);
  cut = cut.substr(0, cut.size() / 2) + "\n";
  expect_error(good + cut, 2, "FLASER:");
  expect_error(good + cut, 2, "180 readings");
  expect_error("FLASER abc 1 2\n", 1, "field 1 (num_readings)");
  std::string nan = flaser(180, 1.0, 0, 2.0);
  nan.replace(nan.find(" 1 "), 3, " x1 ");
  expect_error(nan, 1, "range reading");
}

std::string write_bz2(const std::string& name, const std::string& text) {
  const std::string p = temp_path(name);
  std::FILE* f = std::fopen(p.c_str(), "wb");
  int e = 0;
  BZFILE* bz = BZ2_bzWriteOpen(&e, f, 9, 0, 0);
  EXPECT_EQ(e, BZ_OK);
  BZ2_bzWrite(&e, bz, const_cast<char*>(text.data()), static_cast<int>(text.size()));
  EXPECT_EQ(e, BZ_OK);
  BZ2_bzWriteClose(&e, bz, 0, nullptr, nullptr);
  std::fclose(f);
  return p;
}

TEST(CarmenReader, Bzip2RoundTripGivesTheSameRecords) {
  std::string text = small_log();
  for (int i = 0; i < 400; ++i) text += flaser(180, 1.0 + 0.01 * i, 0.01 * i, 2000.0 + i);
  const CarmenLog plain = read_carmen_log(write_text("round.clf", text));
  const std::string bz = write_bz2("round.clf.bz2", text);
  const CarmenLog packed = read_carmen_log(bz);
  ASSERT_EQ(packed.lasers.size(), plain.lasers.size());
  ASSERT_EQ(packed.odometry.size(), plain.odometry.size());
  EXPECT_EQ(packed.lasers.size(), 403u);
  for (std::size_t i = 0; i < plain.lasers.size(); ++i) {
    EXPECT_EQ(packed.lasers[i].ranges_m, plain.lasers[i].ranges_m);
    EXPECT_EQ(packed.lasers[i].timestamp_s, plain.lasers[i].timestamp_s);
    EXPECT_EQ(packed.lasers[i].line, plain.lasers[i].line);
  }
  EXPECT_EQ(packed.stats.lines, plain.stats.lines);
  EXPECT_EQ(packed.stats.skipped, plain.stats.skipped);
  EXPECT_LT(std::filesystem::file_size(bz), text.size() / 4);

  // Two concatenated bzip2 streams (as pbzip2 writes them) read as one log.
  const std::string a = write_bz2("a.bz2", text), b = write_bz2("b.bz2", text);
  std::ofstream(temp_path("ab.clf.bz2"), std::ios::binary)
      << std::ifstream(a, std::ios::binary).rdbuf() << std::ifstream(b, std::ios::binary).rdbuf();
  EXPECT_EQ(read_carmen_log(temp_path("ab.clf.bz2")).lasers.size(), 2 * plain.lasers.size());
}

TEST(CarmenReader, TruncatedOrCorruptBzip2IsOneError) {
  std::string text;
  for (int i = 0; i < 2000; ++i) text += flaser(180, 1.0 + 0.001 * i, 0.01 * i, 2000.0 + i);
  const std::string bz = write_bz2("whole.clf.bz2", text);
  std::string bytes;
  {
    std::ifstream in(bz, std::ios::binary);
    std::ostringstream ss;
    ss << in.rdbuf();
    bytes = ss.str();
  }
  const std::string cut = write_text("cut.clf.bz2", bytes.substr(0, bytes.size() / 2));
  try {
    read_carmen_log(cut);
    FAIL() << "a truncated bzip2 file read without error";
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), cut);
    EXPECT_NE(std::string(e.what()).find("truncated bzip2"), std::string::npos) << e.what();
  }
  std::string flipped = bytes;
  for (std::size_t i = 100; i < 140; ++i) flipped[i] = static_cast<char>(flipped[i] ^ 0x5a);
  const std::string bad = write_text("bad.clf.bz2", flipped);
  try {
    read_carmen_log(bad);
    FAIL() << "a corrupt bzip2 file read without error";
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), bad);
    EXPECT_NE(std::string(e.what()).find("bzip2"), std::string::npos) << e.what();
  }
  EXPECT_THROW(read_carmen_log(temp_path("does-not-exist.clf")), Error);
}

TEST(CarmenReader, IntelSlice) {
  // tests/data/intel-slice.clf: lines 1-11 and 600-960 of the Intel Research Lab log
  // (counts below are from awk over the same file).
  const CarmenLog log = read_carmen_log(std::string(SWARMMAP_ROOT) + "/tests/data/intel-slice.clf");
  EXPECT_EQ(log.stats.lines, 372);
  EXPECT_EQ(log.lasers.size(), 122u);
  EXPECT_EQ(log.odometry.size(), 239u);
  EXPECT_EQ(log.stats.comments, 9);
  EXPECT_EQ(log.stats.skipped.at("PARAM"), 2);
  EXPECT_EQ(log.stats.laser_stamps_backwards, 7);
  EXPECT_EQ(log.stats.no_returns, 1559);
  for (const auto& l : log.lasers) {
    ASSERT_EQ(l.ranges_m.size(), 180u);
    EXPECT_NEAR(l.angle_step_rad, deg2rad(1.0), 1e-12);
  }
  EXPECT_DOUBLE_EQ(log.lasers.front().timestamp_s, 976052896.334553);
  EXPECT_DOUBLE_EQ(log.lasers.back().timestamp_s, 976052920.804520);
}

}  // namespace
}  // namespace swarmmap::slam

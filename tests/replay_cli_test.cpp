// `swarmmap replay` as a user runs it, on the checked-in slice of the Intel Research Lab log
// (tests/data/intel-slice.clf, its 8 relations in tests/data/intel-slice.relations): every
// output, the relation metrics against the odometry's, and bad input exiting 2 with nothing
// written.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "cli_harness.hpp"

namespace swarmmap::test {
namespace {

const std::string kSlice = "tests/data/intel-slice.clf";
const std::string kRelations = "tests/data/intel-slice.relations";

struct Pose {
  double x, y, yaw;
};

Pose relative(const Pose& a, const Pose& b) {
  const double c = std::cos(a.yaw), s = std::sin(a.yaw), dx = b.x - a.x, dy = b.y - a.y;
  return {c * dx + s * dy, -s * dx + c * dy, std::remainder(b.yaw - a.yaw, 2 * M_PI)};
}

// Mean Kummerle translational error (m) of trajectory.csv's columns (1: SLAM, 4: odometry).
double mean_translation_error(const std::string& csv, int col) {
  std::map<std::string, Pose> at;
  std::istringstream in(slurp(csv));
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string w; std::getline(ss, w, ',');) f.push_back(w);
    at[f[0]] = {std::stod(f[col]), std::stod(f[col + 1]), std::stod(f[col + 2])};
  }
  std::istringstream rel(slurp(repo_root() + "/" + kRelations));
  double sum = 0;
  int n = 0;
  std::string t1, t2;
  double x, y, z, roll, pitch, yaw;
  while (rel >> t1 >> t2 >> x >> y >> z >> roll >> pitch >> yaw) {
    // The relations' stamps carry six decimals, as trajectory.csv writes them.
    const Pose est = relative(at.at(t1), at.at(t2));
    const Pose err = relative({x, y, yaw}, est);
    sum += std::hypot(err.x, err.y);
    ++n;
  }
  EXPECT_EQ(n, 8);
  return sum / n;
}

TEST(ReplayCli, IntelSliceWritesEveryOutputAndBeatsOdometry) {
  const std::string dir = make_temp_dir("replay");
  const auto r = run_cli({"replay", kSlice, "--relations", kRelations, "--out", dir});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");  // no progress bar when stderr is not a terminal
  for (const char* f : {"trajectory.csv", "trajectory.tum", "map.pgm", "map.yaml", "map.png",
                        "report/figure.png", "metrics.json"})
    EXPECT_TRUE(std::filesystem::exists(dir + "/" + f)) << f;
  const auto m = read_metrics(dir);
  EXPECT_EQ(m["scans"], 122);
  EXPECT_EQ(m["reader"]["front_laser"], 122);
  EXPECT_EQ(m["reader"]["odometry"], 239);
  EXPECT_EQ(m["reader"]["laser_stamps_backwards"], 7);
  EXPECT_EQ(m["reader"]["skipped"]["PARAM"], 2);
  const auto& rel = m["relations"];
  EXPECT_EQ(rel["relations"], 8);
  EXPECT_EQ(rel["used"], 8);
  EXPECT_EQ(rel["unmatched"], 0);
  EXPECT_EQ(rel["stamps_exact"], 16);
  EXPECT_EQ(rel["stamps_interpolated"], 0);
  for (const char* k : {"translation_m", "translation_sq_m2", "rotation_deg", "rotation_sq_deg2"})
    for (const char* s : {"mean", "std", "max"}) EXPECT_TRUE(rel[k].contains(s)) << k << s;

  // metrics.json agrees with the metric recomputed here from trajectory.csv, and the SLAM
  // trajectory beats the logged odometry on the same relations.
  const double slam = mean_translation_error(dir + "/trajectory.csv", 1);
  const double odom = mean_translation_error(dir + "/trajectory.csv", 4);
  EXPECT_NEAR(rel["translation_m"]["mean"].get<double>(), slam, 1e-5);
  EXPECT_LT(slam, 0.06);
  EXPECT_LT(slam, odom);

  // TUM: t x y z qx qy qz qw, one line per scan.
  std::istringstream tum(slurp(dir + "/trajectory.tum"));
  int lines = 0;
  for (std::string l; std::getline(tum, l);) ++lines;
  EXPECT_EQ(lines, 122);
  EXPECT_NE(slurp(dir + "/map.yaml").find("resolution: 0.05"), std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(ReplayCli, SameLogSameOutputs) {
  const std::string a = make_temp_dir("replay_a"), b = make_temp_dir("replay_b");
  ASSERT_EQ(run_cli({"replay", kSlice, "--out", a}).exit_code, 0);
  ASSERT_EQ(run_cli({"replay", kSlice, "--out", b}).exit_code, 0);
  for (const char* f : {"trajectory.csv", "trajectory.tum", "map.pgm"})
    EXPECT_EQ(slurp(a + "/" + f), slurp(b + "/" + f)) << f;
  std::filesystem::remove_all(a);
  std::filesystem::remove_all(b);
}

TEST(ReplayCli, BadInputExitsTwoAndWritesNothing) {
  const std::string dir = make_temp_dir("replay_bad");
  // A FLASER line cut short, at line 3.
  std::ofstream(dir + "/bad.clf")
      << "ODOM 0 0 0 0 0 0 1.0 nohost 0\nODOM 0 0 0 0 0 0 1.1 nohost 0\n"
      << "FLASER 180 1.0 1.0 1.0\n";
  auto r = run_cli({"replay", dir + "/bad.clf", "--out", dir + "/out1"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("bad.clf:3: FLASER"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/out1"));

  // Relations of another log: stamps outside the slice's time span.
  std::ofstream(dir + "/other.relations") << "100.0 101.0 0 0 0 0 0 0\n";
  r = run_cli({"replay", kSlice, "--relations", dir + "/other.relations", "--out", dir + "/out2"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("other.relations:1:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("outside the log's time span"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/out2"));

  // A malformed relations file fails before the replay starts.
  std::ofstream(dir + "/short.relations") << "976052896.784509 976052905.167303 0.1\n";
  r = run_cli({"replay", kSlice, "--relations", dir + "/short.relations", "--out", dir + "/out3"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("short.relations:1: 3 fields, expected 8"), std::string::npos) << r.err;

  r = run_cli({"replay", dir + "/missing.clf"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("missing.clf: file does not exist"), std::string::npos) << r.err;
  std::filesystem::remove_all(dir);
}

TEST(ReplayCli, HelpHasAnExample) {
  const auto r = run_cli({"replay", "--help"});
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("swarmmap replay ../shared/datasets/radish/intel.clf.bz2"),
            std::string::npos);
  EXPECT_NE(r.out.find("--relations"), std::string::npos);
}

}  // namespace
}  // namespace swarmmap::test

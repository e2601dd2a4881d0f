// swarmmap study: the thesis study writes its table with the thesis's figures beside ours; the
// controller study scores every follower on the same routes.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "cli_harness.hpp"

namespace swarmmap::test {
namespace {

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  for (std::string l; std::getline(ss, l);) out.push_back(l);
  return out;
}

TEST(StudyThesis, OneShortExperimentWritesTableCsvAndRunDirectory) {
  const std::string out = make_temp_dir("study");
  const auto r = run_cli({"study", "thesis", "--out", out, "--only", "p1-laser-s1-5min", "--set",
                          "duration_s=20", "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto csv = lines(slurp(out + "/study.csv"));
  // The literal reading and prototype 1's named alternatives: ring-60, dead-end-70cm, mixed-30,
  // 32ms, friction (a laser row has no hcsr04).
  ASSERT_EQ(csv.size(), 7u);
  EXPECT_NE(csv[1].find(",literal"), std::string::npos) << csv[1];
  EXPECT_NE(csv[2].find(",ring-60"), std::string::npos) << csv[2];
  EXPECT_NE(csv[5].find(",32ms"), std::string::npos) << csv[5];
  EXPECT_NE(csv[6].find(",friction"), std::string::npos) << csv[6];
  EXPECT_EQ(
      csv[0].rfind(
          "experiment,prototype,sensor,start_section,minutes,thesis_sections,ours_sections", 0),
      0u);
  // The thesis row: prototype 1, laser, section 1, 5 minutes, 8 sections, bound < 1 %.
  EXPECT_EQ(csv[1].rfind("p1-laser-s1-5min,1,laser,1,5,8,", 0), 0u) << csv[1];
  // 20 s from the end of the corridor: the robot is still in section 1.
  EXPECT_NE(csv[1].find(",1,1,"), std::string::npos) << csv[1];
  const std::string md = slurp(out + "/study.md");
  EXPECT_NE(md.find("| p1-laser-s1-5min | literal | 1 | laser | 1 | 5 | 8 (all but 7) |"),
            std::string::npos)
      << md;
  // The row table: the thesis's sections with the seed lines, then a verdict (20 s: differs).
  EXPECT_NE(md.find("| p1-laser-s1-5min | 1, 2, 3, 4, 8, 9, 5, 6 (8); no collision; < 1 % "
                    "(l.1049-1051, l.1065) |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| differs | never enters 2, 3, 4, 8, 9, 5, 6"), std::string::npos) << md;
  EXPECT_NE(md.find("## Summary"), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(out + "/p1-laser-s1-5min/metrics.json"));
  EXPECT_TRUE(std::filesystem::exists(out + "/p1-laser-s1-5min/report.html"));
  EXPECT_TRUE(std::filesystem::exists(out + "/p1-laser-s1-5min--ring-60/metrics.json"));
  std::filesystem::remove_all(out);
}

TEST(StudyThesis, ReadingsRunsOnlyTheNamedAlternativesBesideTheLiteralOne) {
  const std::string out = make_temp_dir("study-readings");
  const auto r = run_cli({"study", "thesis", "--out", out, "--only", "p1-laser-s1-5min", "--set",
                          "duration_s=5", "--readings", "friction", "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto csv = lines(slurp(out + "/study.csv"));
  ASSERT_EQ(csv.size(), 3u);
  EXPECT_NE(csv[1].find(",literal"), std::string::npos) << csv[1];
  EXPECT_NE(csv[2].find(",friction"), std::string::npos) << csv[2];
  EXPECT_TRUE(std::filesystem::exists(out + "/p1-laser-s1-5min--friction/metrics.json"));
  std::filesystem::remove_all(out);
}

TEST(StudyThesis, UnknownExperimentAndBadOverrideAreBadInput) {
  auto r = run_cli({"study", "thesis", "--only", "p9-laser", "--quiet"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("p9-laser"), std::string::npos) << r.err;
  r = run_cli(
      {"study", "thesis", "--set", "duration_s=-5", "--quiet", "--out", make_temp_dir("bad")});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("duration_s"), std::string::npos) << r.err;
}

TEST(StudyControllers, EveryControllerReachesEveryGoalWithoutCollision) {
  const std::string out = make_temp_dir("ctl");
  const auto r = run_cli({"study", "controllers", "--out", out, "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto csv = lines(slurp(out + "/study.csv"));
  ASSERT_GE(csv.size(), 1u + 3 * 3);  // at least three routes x three controllers
  for (std::size_t i = 1; i < csv.size(); ++i) {
    std::vector<std::string> f;
    std::string cur;
    bool quoted = false;
    for (char c : csv[i]) {
      if (c == '"')
        quoted = !quoted;
      else if (c == ',' && !quoted) {
        f.push_back(cur);
        cur.clear();
      } else
        cur += c;
    }
    f.push_back(cur);
    ASSERT_EQ(f.size(), 11u) << csv[i];
    EXPECT_EQ(f[4], "true") << csv[i];           // reached
    EXPECT_LT(std::stod(f[7]), 0.02) << csv[i];  // tracking RMSE (m)
    EXPECT_LT(std::stod(f[9]), 0.05) << csv[i];  // final error (m)
    EXPECT_EQ(f[10], "0") << csv[i];             // collisions
  }
  std::filesystem::remove_all(out);
}

// Another robot (issue 14 item 12): the report names the profile driven, not thesis-webots, and
// gives the factors by which thesis_pid's figures were rescaled to it; with them every
// controller, thesis_pid too, reaches every goal (thesis_pid unscaled reached none). A trial that
// never arrived has an empty time_to_goal_s (ControllerStudyReport.ATrialThatNeverArrived...).
TEST(StudyControllers, ReportForAnotherRobotNamesItAndEveryControllerArrives) {
  const std::string out = make_temp_dir("ctl3pi");
  const auto r =
      run_cli({"study", "controllers", "--robot", "pololu-3pi-plus", "--out", out, "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string md = slurp(out + "/study.md");
  EXPECT_NE(md.find("profile pololu-3pi-plus"), std::string::npos) << md.substr(0, 600);
  EXPECT_EQ(md.find("profile thesis-webots"), std::string::npos) << md.substr(0, 600);
  EXPECT_NE(md.find("thesis_pid's gains and speeds are the thesis's, rescaled"), std::string::npos);
  const auto csv = lines(slurp(out + "/study.csv"));
  ASSERT_EQ(csv.size(), 1u + 4 * 3);
  for (std::size_t i = 1; i < csv.size(); ++i) {
    const auto f = csv_fields(csv[i]);
    ASSERT_EQ(f.size(), 11u) << csv[i];
    EXPECT_EQ(f[4], "true") << csv[i];
    EXPECT_GT(std::stod(f[6]), 0.0) << csv[i];  // time_to_goal_s
  }
  std::filesystem::remove_all(out);
}

}  // namespace
}  // namespace swarmmap::test

// swarmmap study: the thesis study writes its table with the thesis's figures beside ours; the
// controller study scores every follower on the same routes.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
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

// A study writes viewer.jsonl only with --viewer; the run's other files are the same either way.
TEST(StudyThesis, ViewerRecordingOnlyOnRequest) {
  const std::string out = make_temp_dir("study-viewer");
  const std::vector<std::string> args{"study",   "thesis",       "--only",     "p1-laser-s1-5min",
                                      "--set",   "duration_s=5", "--readings", "friction",
                                      "--quiet", "--out"};
  auto without = args;
  without.push_back(out + "/a");
  auto with = args;
  with.insert(with.end(), {out + "/b", "--viewer"});
  ASSERT_EQ(run_cli(without).exit_code, 0);
  ASSERT_EQ(run_cli(with).exit_code, 0);
  for (const char* run : {"p1-laser-s1-5min", "p1-laser-s1-5min--friction"}) {
    const std::string a = out + "/a/" + run, b = out + "/b/" + run;
    EXPECT_FALSE(std::filesystem::exists(a + "/viewer.jsonl")) << a;
    ASSERT_TRUE(std::filesystem::exists(b + "/viewer.jsonl")) << b;
    // 5 s at 10 Hz: a rays record per period (51 with the one at t = 0), plus points.
    EXPECT_GE(lines(slurp(b + "/viewer.jsonl")).size(), 51u);
    for (const char* f : {"trajectory.csv", "events.jsonl", "points_r0.csv", "nodes_r0.csv"})
      EXPECT_EQ(slurp(a + "/" + f), slurp(b + "/" + f)) << run << "/" << f;
  }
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

// Issue 15 s. 5: a section-6 row over sampled starts. Run twice, the same starts and outcomes;
// the outcome table's runs add up to the sample and agree with starts.csv; a start rerun on its
// own with `swarmmap run` gives the same sections, contacts and error.
TEST(StudyThesis, Section6StartsDistributionAddsUpAndReproducesItsRuns) {
  const std::string a = make_temp_dir("starts-a"), b = make_temp_dir("starts-b");
  for (const auto& out : {a, b}) {
    const auto r = run_cli({"study", "thesis", "--out", out, "--only", "p1-sonar-s6-5min--starts",
                            "--starts", "4", "--set", "duration_s=120", "--quiet", "--jobs", "2"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("study thesis: 4 runs, 8 simulated minutes"), std::string::npos) << r.out;
  }
  const std::string csv_text = slurp(a + "/starts.csv");
  EXPECT_EQ(csv_text, slurp(b + "/starts.csv"));
  // study.md: identical but for its wall-time line.
  auto without_wall = [](const std::string& md) {
    std::string out;
    for (const auto& l : lines_of(md))
      if (l.find("s of wall time") == std::string::npos) out += l + "\n";
    return out;
  };
  const std::string md = slurp(a + "/study.md");
  EXPECT_EQ(without_wall(md), without_wall(slurp(b + "/study.md")));
  // The distribution's runs write no run directory and no row of study.csv.
  EXPECT_FALSE(std::filesystem::exists(a + "/p1-sonar-s6-5min"));
  EXPECT_EQ(lines_of(slurp(a + "/study.csv")).size(), 1u);

  const auto rows = lines_of(csv_text);
  ASSERT_EQ(rows.size(), 5u);
  EXPECT_EQ(rows[0].rfind("experiment,sample,x_m,y_m,yaw_rad,sections_list,collisions,grazes,", 0),
            0u);
  // Outcomes recomputed from starts.csv: sections in order, collided, error within the bound.
  std::map<std::string, int> outcomes;
  int matching = 0;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const auto f = csv_fields(rows[i]);
    ASSERT_EQ(f.size(), 13u) << rows[i];
    EXPECT_EQ(f[0], "p1-sonar-s6-5min");
    EXPECT_EQ(f[1], std::to_string(i - 1));
    // Inside Figure 61's box: (-1.40, -1.90) +- 0.15 m, 90 +- 10 deg.
    EXPECT_LE(std::abs(std::stod(f[2]) + 1.40), 0.15 + 1e-9) << rows[i];
    EXPECT_LE(std::abs(std::stod(f[3]) + 1.90), 0.15 + 1e-9) << rows[i];
    EXPECT_LE(std::abs(std::stod(f[4]) - 1.5708), 10 * std::numbers::pi / 180 + 1e-9) << rows[i];
    EXPECT_EQ(std::stoi(f[6]), std::stoi(f[7]) + std::stoi(f[8])) << rows[i];
    std::string sections = f[5];
    for (char& c : sections)
      if (c == ' ') c = ',';
    const bool crashed = std::stoi(f[8]) > 0, grazed = std::stoi(f[7]) > 0;
    // The thesis's conclusion for this row: sections 6 and 7, collisions seen (crashes).
    EXPECT_EQ(f[11] == "true", f[5] == "6 7" && crashed) << rows[i];
    matching += f[11] == "true" ? 1 : 0;
    // The thesis's bound: > 20 %.
    EXPECT_EQ(f[12] == "true", std::stod(f[9]) > 20.0) << rows[i];
    ++outcomes[sections + (crashed ? "|yes" : "|no") + (grazed ? "|yes" : "|no") +
               (f[12] == "true" ? "|yes" : "|no")];
  }
  EXPECT_NE(md.find(fmt::format("from {} of 4 starts", matching)), std::string::npos) << md;
  int total = 0;
  for (const auto& [key, n] : outcomes) {
    total += n;
    // The outcome's row of the table: "| 6, 7 | yes | no | no | 4 | 100 % |".
    std::string sec = key.substr(0, key.find('|')), rest = key.substr(key.find('|'));
    std::string listed;
    for (char c : sec) listed += c == ',' ? std::string(", ") : std::string(1, c);
    std::string cells = rest;
    for (std::size_t p = 0; (p = cells.find('|', p)) != std::string::npos; p += 3)
      cells.replace(p, 1, " | ");
    const std::string row =
        fmt::format("| {}{} | {} | {:.0f} % |", listed, cells, n, 100.0 * n / 4);
    EXPECT_NE(md.find(row), std::string::npos) << row << "\n" << md;
  }
  EXPECT_EQ(total, 4);

  // Sample 1 rerun on its own from its start as written in starts.csv: the same outcome.
  const auto f = csv_fields(rows[2]);
  const std::string run_dir = make_temp_dir("starts-run");
  const auto r = run_cli({"run", "scenarios/thesis/p1-sonar-s6-5min.yaml", "--out", run_dir,
                          "--force", "--set", "duration_s=120", "--set",
                          fmt::format("robots.0.start=[{}, {}, {}]", f[2], f[3], f[4])});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto m = read_metrics(run_dir)["robots"][0];
  std::string sections;
  for (const auto& e : m["sections_entered"]) {
    if (!sections.empty()) sections += ' ';
    sections += e["section"].get<std::string>();
  }
  EXPECT_EQ(sections, f[5]);
  EXPECT_EQ(m["collisions"].get<int>(), std::stoi(f[6]));
  EXPECT_EQ(m["grazes"].get<int>(), std::stoi(f[7]));
  EXPECT_EQ(m["crashes"].get<int>(), std::stoi(f[8]));
  EXPECT_EQ(fmt::format("{:.6f}", m["thesis_error_pct_max"].get<double>()), f[9]);

  // A section-1 row has no distribution.
  const auto bad = run_cli({"study", "thesis", "--only", "p1-sonar-s1-5min--starts", "--quiet",
                            "--out", make_temp_dir("starts-bad")});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("p1-sonar-s1-5min--starts"), std::string::npos) << bad.err;
  for (const auto& d : {a, b, run_dir}) std::filesystem::remove_all(d);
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

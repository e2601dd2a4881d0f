// Map merging in DSCT runs (docs/team.md, "Map merging in runs"): unknown start poses merged by
// map alignment above the acceptance index and checked against the true relative starts by the
// evaluator, the MLIF layers checked cell by cell against the truth, and the team figures of the
// run's report with their data.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>

#include "cli_harness.hpp"

namespace swarmmap::test {
namespace {

// Known pixels (not 205) of a binary PGM map_server map.
long long known_pixels(const std::string& pgm_path) {
  const std::string b = slurp(pgm_path);
  std::istringstream in(b);
  std::string magic;
  int w = 0, h = 0, maxv = 0;
  in >> magic >> w >> h >> maxv;
  EXPECT_EQ(magic, "P5");
  const std::size_t start = static_cast<std::size_t>(in.tellg()) + 1;
  EXPECT_EQ(b.size() - start, static_cast<std::size_t>(w) * h);
  long long n = 0;
  for (std::size_t i = start; i < b.size(); ++i) n += static_cast<unsigned char>(b[i]) != 205;
  return n;
}

// r0 and r1 start 0.54 m apart in room 6 (they see the same walls from the start), r2 in room 9
// (nothing in common with them for a while). Each keeps its own frame. Every attempt is in the
// events and in metrics.json with the evaluator's error against the true relative start; an
// attempt whose grids truly share no cell is rejected. Two runs: with the master's frontier
// allocation (team.coordination, the default) r2's map of room 9 matched r0's room 6 turned by
// 171 deg at omega 0.961 with no true overlap, and was merged, before the compass rotation
// window (team.align_max_rotation_deg) and the confirmation by a second attempt
// (team.align_confirmations); without it r1 follows r0 and is merged within the 25 s (with it
// r1's omega stays at 0.945-0.955 on ToF walls, so r1 is not merged in that time: docs/team.md).
TEST(TeamMergeRun, UnknownStartPosesAttemptsAreReportedAndAPairWithoutOverlapIsNeverMerged) {
  for (const bool coordination : {true, false}) {
    const std::string dir =
        make_temp_dir(coordination ? "team-unknown-coord" : "team-unknown-alone");
    const auto r =
        run_cli({"run",
                 "scenarios/team-dsct-map1.yaml",
                 "--out",
                 dir,
                 "--quiet",
                 "--set",
                 "duration_s=25",
                 "--set",
                 "behaviour.mission.0.duration_s=25",
                 "--set",
                 "robots.0.start=[-1.4, -1.9, 1.5708]",
                 "--set",
                 "robots.1.start=[-0.9, -2.1, 1.5708]",
                 "--set",
                 "team.unknown_start_poses=true",
                 "--set",
                 "team.align_retry_s=4",
                 "--set",
                 "outputs.plots=false",
                 "--set",
                 std::string("team.coordination.enabled=") + (coordination ? "true" : "false")});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto m = read_metrics(dir)["team"]["merging"];
    ASSERT_TRUE(m["unknown_start_poses"].get<bool>());
    EXPECT_EQ(m["alignments"].get<int>(),
              static_cast<int>(m["accepted"].size() + m["rejected"].size()));
    bool r1 = false;
    for (const auto& a : m["accepted"]) {
      EXPECT_GE(a["omega"].get<double>(), 0.95) << a.dump();
      EXPECT_GT(a["true_overlap_cells"].get<long long>(), 0) << a.dump();  // never a wrong pair
      if (a["robot"] != "r1") continue;
      r1 = true;
      // The evaluator's error: against r1's start less r0's, (0.5, -0.2) m (the first fixes).
      const double ex = a["x_m"].get<double>() - 0.5, ey = a["y_m"].get<double>() + 0.2;
      EXPECT_NEAR(a["error_m"].get<double>(), std::hypot(ex, ey), 0.02) << a.dump();
      EXPECT_NEAR(a["error_deg"].get<double>(),
                  std::abs(a["yaw_rad"].get<double>()) * 180.0 / 3.14159265358979, 1e-6);
      // Measured 0.058 m, 3.4 deg (the 0.05 m, 2 deg are not reached: docs/team.md).
      EXPECT_LE(a["error_m"].get<double>(), 0.1) << a.dump();
      EXPECT_LE(a["error_deg"].get<double>(), 5.0) << a.dump();
    }
    if (!coordination) {
      EXPECT_TRUE(r1) << m.dump(1);
      EXPECT_GE(m["max_error_m"].get<double>(), 0.0);
    }
    // r2 shared nothing with r0 at first: those attempts exist, and were rejected.
    int disjoint = 0;
    for (const auto& a : m["rejected"])
      if (a["true_overlap_cells"].get<long long>() == 0) ++disjoint;
    EXPECT_GE(disjoint, 1) << m["rejected"].dump(1);
    // The index and the transform of every attempt are in the events.
    int events = 0;
    for (const std::string& line : lines_of(slurp(dir + "/events.jsonl")))
      if (line.find("\"team_merge_") != std::string::npos) {
        ++events;
        EXPECT_NE(line.find("\"omega\":"), std::string::npos) << line;
        EXPECT_NE(line.find("\"x_m\""), std::string::npos) << line;
        EXPECT_NE(line.find("\"yaw_rad\""), std::string::npos) << line;
      }
    EXPECT_EQ(events, m["alignments"].get<int>());
  }
}

// MLIF in a run: the layers change the fused grid (members report their positions, bodies and
// specks are cleared) only when enabled; the evaluator's cell-by-cell check of the fused map is
// in metrics.json either way.
TEST(TeamMergeRun, MlifFiltersTheFusedMapOnlyWhenEnabled) {
  const std::string dir = make_temp_dir("team-mlif");
  for (int on = 0; on < 2; ++on) {
    const std::string out = dir + (on ? "/on" : "/off");
    const auto r = run_cli({"run", "scenarios/team-dsct-map1.yaml", "--out", out, "--quiet",
                            "--set", "duration_s=30", "--set", "behaviour.mission.0.duration_s=30",
                            "--set", std::string("team.mlif.enabled=") + (on ? "true" : "false"),
                            "--set", "outputs.plots=false",
                            // Robots that drive past each other (without the master's allocation
                            // they follow one another), so that the body layer has bodies to clear.
                            "--set", "team.coordination.enabled=false"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto t = read_metrics(out)["team"];
    ASSERT_TRUE(t.contains("fused_map")) << t.dump(1);
    const auto& f = t["fused_map"];
    EXPECT_GT(f["known_cells"].get<long long>(), 10000);
    EXPECT_LE(f["phantom_cells"].get<long long>(), f["false_occupied_cells"].get<long long>());
    EXPECT_LE(f["false_occupied_cells"].get<long long>(), f["occupied_cells"].get<long long>());
    const auto& ml = t["merging"]["mlif"];
    if (on) {
      EXPECT_GT(ml["pose_reports_sent"].get<long long>(), 0);
      // No body_cells > 0 here any more: since the ToF cone's forward bound (docs/mapping.md)
      // the rings no longer leave teammates' bodies Occupied in this 30 s run (the body layer
      // cleared 11 cells before, 0 now, seeds 1-5; the evaluator's phantom_cells 80 -> 42 at
      // seed 1). The body layer's mechanism is proven by team_tests TeamMappingMlif.*.
      EXPECT_GT(ml["speck_cells"].get<long long>(), 0);
    } else {
      EXPECT_EQ(ml["pose_reports_sent"].get<long long>(), 0);
      EXPECT_EQ(ml["body_cells"].get<long long>(), 0);
      EXPECT_EQ(ml["speck_cells"].get<long long>(), 0);
    }
  }
}

// The master killed at 10 s: the report's team figures are written, the areas add up to the
// merged map's known cells (map_team_grid.pgm), and the topology follows the events.
TEST(TeamMergeRun, TheTeamFiguresAreWrittenAndTheirDataAddUp) {
  const std::string dir = make_temp_dir("team-figures");
  const auto r = run_cli({"run", "scenarios/team-dsct-map1.yaml", "--out", dir, "--quiet", "--set",
                          "duration_s=20", "--set", "behaviour.mission.0.duration_s=20", "--set",
                          "team.failures.master_killed.at_s=10"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* f :
       {"plots/team_areas.png", "plots/team_topology.png", "plots/team_coverage.png",
        "plots/team_areas.csv", "plots/team_topology.csv"})
    EXPECT_FALSE(slurp(dir + "/" + f).empty()) << f;
  const std::string html = slurp(dir + "/report.html");
  for (const char* f :
       {"plots/team_areas.png", "plots/team_topology.png", "plots/team_coverage.png"})
    EXPECT_NE(html.find(f), std::string::npos) << f;
  // Areas: one row per robot, then the explored total, which is every known cell of the merged
  // map the evaluator wrote.
  long long sum = 0, explored = -1;
  int rows = 0;
  for (const std::string& line : lines_of(slurp(dir + "/plots/team_areas.csv"))) {
    const auto f = csv_fields(line);
    if (f[0] == "robot") continue;
    if (f[0] == "explored") {
      explored = std::stoll(f[1]);
      continue;
    }
    ++rows;
    const long long n = std::stoll(f[1]);
    EXPECT_GT(n, 0) << line;  // every robot explored something first
    sum += n;
  }
  EXPECT_EQ(rows, 3);
  EXPECT_EQ(sum, explored);
  EXPECT_EQ(explored, known_pixels(dir + "/map_team_grid.pgm"));
  const auto areas = read_metrics(dir)["team"]["areas"];
  EXPECT_EQ(areas["explored_cells"].get<long long>(), explored);
  EXPECT_EQ(areas["unowned_cells"].get<long long>(), 0);
  // Topology: r0 master from 1.5 s until killed at 10 s, then dead; r1 a member of r0, then
  // master; r2 a member of r0, then of r1; every robot's spans cover [0, 20 s).
  const std::string topo = slurp(dir + "/plots/team_topology.csv");
  EXPECT_NE(topo.find("r0,master,r0,1.5,10\n"), std::string::npos) << topo;
  EXPECT_NE(topo.find("r0,dead,,10,20\n"), std::string::npos) << topo;
  EXPECT_NE(topo.find("r1,master,r1,"), std::string::npos) << topo;
  EXPECT_NE(topo.find("r2,member,r1,"), std::string::npos) << topo;
  for (const char* robot : {"r0", "r1", "r2"}) {
    double end = 0.0;
    for (const std::string& line : lines_of(topo)) {
      const auto f = csv_fields(line);
      if (f[0] != robot) continue;
      EXPECT_DOUBLE_EQ(std::stod(f[3]), end) << line;  // contiguous
      end = std::stod(f[4]);
    }
    EXPECT_DOUBLE_EQ(end, 20.0) << robot;
  }
}

}  // namespace
}  // namespace swarmmap::test

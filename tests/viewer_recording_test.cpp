// viewer.jsonl (src/runner/viewer_recording.hpp) as a run writes it: deterministic, its points
// add up to the brain's final obstacle points (points_<robot>.csv), its rays start on the robot,
// the topology is the radio's, the merged map is the fusion event's, the routes the route files'.
#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli_harness.hpp"

namespace swarmmap::test {
namespace {

TEST(ViewerRecording, DeterministicAndConsistentWithTheRunFiles) {
  // Past the fusion (at 120 s), so that the merged map and the routes are recorded.
  const double duration_s = 130;
  const std::string a = make_temp_dir("viewer-a"), b = make_temp_dir("viewer-b");
  for (const auto& out : {a, b})
    ASSERT_EQ(
        run_cli({"run", "scenarios/team-map1.yaml", "--duration", "130", "--out", out, "--quiet"})
            .exit_code,
        0);
  expect_identical_runs(a, b, {"viewer.jsonl", "trajectory.csv"});

  std::map<std::string, std::vector<std::array<double, 2>>> points;
  std::map<std::string, double> last_t;
  std::istringstream in(slurp(a + "/viewer.jsonl"));
  std::string line;
  std::map<std::string, std::vector<double>> ray_times;
  int topologies = 0;
  std::vector<std::pair<double, std::size_t>> merged;  // (t, points)
  std::map<std::string, nlohmann::json> routes;        // the last route record per robot
  while (std::getline(in, line)) {
    const auto j = nlohmann::json::parse(line);
    const std::string robot = j["robot"];
    const double t = j["t_s"];
    EXPECT_GE(t, last_t[robot]);
    last_t[robot] = t;
    if (j["kind"] == "points") {
      auto& p = points[robot];
      ASSERT_LE(j["from"].get<std::size_t>(), p.size());
      p.resize(j["from"].get<std::size_t>());
      for (const auto& q : j["points"]) p.push_back({q[0].get<double>(), q[1].get<double>()});
    } else if (j["kind"] == "topology") {
      // team-map1's radio has no range: every pair of r0, r1, r2 and the fusion node, once.
      ++topologies;
      EXPECT_EQ(t, 0.0);
      EXPECT_EQ(j["nodes"], nlohmann::json::parse(R"(["r0","r1","r2","fusion"])"));
      EXPECT_EQ(j["links"], nlohmann::json::parse("[[0,1],[0,2],[0,3],[1,2],[1,3],[2,3]]"));
    } else if (j["kind"] == "merged") {
      merged.push_back({t, j["points"].size()});
    } else if (j["kind"] == "route") {
      routes[robot] = j;
    } else {
      ASSERT_EQ(j["kind"], "rays");
      ASSERT_EQ(j["rays"].size(), 6u);  // thesis-webots: six distance sensors
      for (const auto& r : j["rays"]) {
        ASSERT_EQ(r.size(), 5u);
        EXPECT_TRUE(r[4] == 0 || r[4] == 1);
      }
      ray_times[robot].push_back(t);
    }
  }
  // Every round(0.1 s / dt) steps from t = 0, for each robot, over the run.
  ASSERT_EQ(ray_times.size(), 3u);
  for (const auto& [robot, ts] : ray_times) {
    ASSERT_GE(ts.size(), 1300u) << robot;
    EXPECT_EQ(ts.front(), 0.0);
    const double period = ts[1] - ts[0];
    EXPECT_NEAR(period, 0.1, 0.005);
    for (std::size_t i = 1; i < ts.size(); ++i) EXPECT_NEAR(ts[i] - ts[i - 1], period, 1e-5);
    EXPECT_GT(ts.back() + period, duration_s - 1e-6);
  }
  EXPECT_EQ(topologies, 1);
  // The merged map: once, when the fusion event says, with the points it says.
  if (duration_s > 120.1) {
    ASSERT_EQ(merged.size(), 1u);
    const std::string events = slurp(a + "/events.jsonl");
    const auto at = events.find("\"kind\":\"fusion\"");
    ASSERT_NE(at, std::string::npos);
    const auto line_start = events.rfind('\n', at) + 1;
    const auto e =
        nlohmann::json::parse(events.substr(line_start, events.find('\n', at) - line_start));
    EXPECT_NEAR(merged[0].first, e["t_s"].get<double>(), 1e-6);
    EXPECT_EQ(e["detail"].get<std::string>(),
              "merged " + std::to_string(merged[0].second) + " points from 3 robots");
    // Each robot's last route record holds route_<robot>.csv's routes.
    for (const std::string robot : {"r0", "r1", "r2"}) {
      ASSERT_TRUE(routes.count(robot)) << robot;
      std::istringstream csv(slurp(a + "/route_" + robot + ".csv"));
      std::getline(csv, line);  // header
      std::map<std::string, std::vector<std::array<double, 2>>> want;
      while (std::getline(csv, line)) {
        const auto c1 = line.find(','), c2 = line.rfind(',');
        want[line.substr(0, c1)].push_back(
            {std::stod(line.substr(c1 + 1, c2 - c1 - 1)), std::stod(line.substr(c2 + 1))});
      }
      for (const auto& [key, rec] :
           {std::pair<std::string, std::string>{"first", "first"}, {"last", "route"}}) {
        const auto& got = routes[robot][rec];
        ASSERT_EQ(got.size(), want[key].size()) << robot << " " << key;
        for (std::size_t i = 0; i < got.size(); ++i) {
          EXPECT_NEAR(got[i][0].get<double>(), want[key][i][0], 1e-6);
          EXPECT_NEAR(got[i][1].get<double>(), want[key][i][1], 1e-6);
        }
      }
    }
  }
  for (const std::string robot : {"r0", "r1", "r2"}) {
    std::istringstream csv(slurp(a + "/points_" + robot + ".csv"));
    std::getline(csv, line);  // header
    std::vector<std::array<double, 2>> want;
    while (std::getline(csv, line)) {
      const auto c = line.find(',');
      want.push_back({std::stod(line.substr(0, c)), std::stod(line.substr(c + 1))});
    }
    const auto& got = points[robot];
    ASSERT_EQ(got.size(), want.size()) << robot;
    for (std::size_t i = 0; i < want.size(); ++i) {
      EXPECT_NEAR(got[i][0], want[i][0], 1e-9) << robot << " point " << i;
      EXPECT_NEAR(got[i][1], want[i][1], 1e-9) << robot << " point " << i;
    }
  }
}

// An occupancy-grid robot (the lidar frontier explorer): `grid` records at most once per
// simulated second, and the last one, decoded, is the robot's final grid: map_r0.pgm/.yaml cell
// by cell (254 free, 0 occupied, 205 unknown; the PGM's first row is the north one).
TEST(ViewerRecording, GridRecordsEndAsTheRobotsFinalGrid) {
  const std::string a = make_temp_dir("viewer-grid");
  ASSERT_EQ(run_cli({"run", "scenarios/explore-frontier-lidar-map1.yaml", "--duration", "20",
                     "--out", a, "--quiet"})
                .exit_code,
            0);
  std::istringstream in(slurp(a + "/viewer.jsonl"));
  std::string line;
  std::vector<nlohmann::json> grids;
  while (std::getline(in, line)) {
    if (line.find("\"kind\":\"grid\"") == std::string::npos) continue;
    grids.push_back(nlohmann::json::parse(line));
  }
  ASSERT_GE(grids.size(), 10u);  // 20 s of mapping: a changed grid nearly every second
  for (std::size_t g = 1; g + 1 < grids.size(); ++g) {
    const double t = grids[g]["t_s"].get<double>();
    EXPECT_NEAR(t, std::round(t), 1e-6) << "grid " << g;  // on whole seconds, but the last
    EXPECT_GE(t - grids[g - 1]["t_s"].get<double>(), 1.0 - 1e-6);
  }
  const nlohmann::json& last = grids.back();
  EXPECT_EQ(last["robot"], "r0");
  const int w = last["width"], h = last["height"];
  const std::string rle = last["rle"];
  std::vector<char> cells;
  for (std::size_t p = 0; p < rle.size();) {
    std::size_t q = p + 1;
    while (q < rle.size() && std::isdigit(static_cast<unsigned char>(rle[q]))) ++q;
    cells.insert(cells.end(), std::stoul(rle.substr(p + 1, q - p - 1)), rle[p]);
    p = q;
  }
  ASSERT_EQ(cells.size(), static_cast<std::size_t>(w) * h);

  const std::string yaml = slurp(a + "/map_r0.yaml");
  const auto o = yaml.find("origin: [");
  ASSERT_NE(o, std::string::npos);
  const double ox = std::stod(yaml.substr(o + 9));
  const double oy = std::stod(yaml.substr(yaml.find(',', o) + 1));
  EXPECT_NEAR(last["origin"][0].get<double>(), ox, 1e-5);
  EXPECT_NEAR(last["origin"][1].get<double>(), oy, 1e-5);
  EXPECT_NEAR(last["cell_m"].get<double>(), 0.025, 1e-12);
  const std::string pgm = slurp(a + "/map_r0.pgm");
  const std::string header = "P5\n" + std::to_string(w) + " " + std::to_string(h) + "\n255\n";
  ASSERT_EQ(pgm.substr(0, header.size()), header);
  ASSERT_EQ(pgm.size(), header.size() + cells.size());
  int counts[3] = {0, 0, 0};
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const auto v = static_cast<unsigned char>(pgm[header.size() + (h - 1 - y) * w + x]);
      const char c = cells[static_cast<std::size_t>(y) * w + x];
      ASSERT_EQ(v, c == 'f' ? 254 : c == 'o' ? 0 : 205) << x << "," << y;
      ++counts[c == 'f' ? 0 : c == 'o' ? 1 : 2];
    }
  EXPECT_GT(counts[0], 1000);  // the lidar has cleared free floor
  EXPECT_GT(counts[1], 50);    // and seen walls
}

}  // namespace
}  // namespace swarmmap::test

// The live frames of a run (viewer_recording.hpp): a viewer that refuses frames (a full queue)
// loses no point, no trajectory sample and no event: what the frames it took carry adds up to
// what a viewer that took every frame got, sample for sample.
#include "runner/viewer_recording.hpp"

#include <gtest/gtest.h>

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "runner/run.hpp"
#include "runner/scenario.hpp"

namespace swarmmap::runner {
namespace {

struct Received {
  std::vector<std::string> poses, events;                                // the lines, in order
  std::map<std::string, std::vector<std::pair<double, double>>> points;  // per robot, rebuilt
  int frames = 0, refused = 0, topologies = 0;
};

Received run_live(int refuse_every) {
  const Scenario s =
      load_scenario(std::string(SWARMMAP_ROOT) + "/scenarios/team-map1.yaml", {"duration_s=30"});
  Received got;
  int offered = 0;
  RunOptions opt;  // no run directory: only the live frames
  opt.live = [&](ViewerFrame&& f) {
    ++offered;
    if (refuse_every > 0 && offered % refuse_every == 0) {
      ++got.refused;
      return false;
    }
    ++got.frames;
    for (const std::string& line : f.lines) {
      const auto j = nlohmann::json::parse(line);
      const std::string kind = j["kind"];
      if (kind == "pose") got.poses.push_back(line);
      if (kind == "event") got.events.push_back(line);
      if (kind == "topology") ++got.topologies;
      if (kind == "points") {
        auto& p = got.points[j["robot"]];
        EXPECT_LE(j["from"].get<std::size_t>(), p.size());
        p.resize(j["from"].get<std::size_t>());
        for (const auto& q : j["points"]) p.emplace_back(q[0].get<double>(), q[1].get<double>());
      }
    }
    return true;
  };
  (void)run_scenario(s, opt);
  return got;
}

TEST(ViewerRecordingLive, RefusedFramesLoseNothingCumulative) {
  const Received all = run_live(0);
  const Received some = run_live(3);  // every third frame refused
  EXPECT_EQ(all.refused, 0);
  EXPECT_GT(some.refused, 90);  // 30 s at 10 Hz: 301 frames offered
  EXPECT_EQ(all.frames, some.frames + some.refused);
  // Every trajectory sample (30 s, every 10 steps of 3 ms, 3 robots) and event, once, in order.
  EXPECT_EQ(all.poses.size(), 3u * 1000u);
  EXPECT_EQ(some.poses, all.poses);
  EXPECT_FALSE(all.events.empty());
  EXPECT_EQ(some.events, all.events);
  // The points rebuilt from the deltas end the same.
  ASSERT_EQ(all.points.size(), 3u);
  EXPECT_EQ(some.points, all.points);
  for (const auto& [robot, p] : all.points) EXPECT_GT(p.size(), 100u) << robot;
  // The topology (it never changes here) is sent once, and again after each refused frame.
  EXPECT_EQ(all.topologies, 1);
  EXPECT_GT(some.topologies, 1);
}

}  // namespace
}  // namespace swarmmap::runner

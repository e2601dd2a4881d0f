// The section-6 start box and its sample: the same starts for the same seed, every start in the
// box and clear of every obstacle, one start per stratum of each dimension, and outcome groups
// that add up.
#include "runner/thesis_study_starts.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "core/angle.hpp"
#include "core/error.hpp"
#include "world/load_world.hpp"

namespace swarmmap::runner {
namespace {

constexpr double kBody = 0.078;  // the thesis robot's collision cylinder (FACTS.md s. 2)

world::World map1() {
  return world::load_world(std::string(SWARMMAP_ROOT) + "/worlds/thesis-map1.yaml").world;
}

TEST(ThesisStarts, Section6BoxIsTheWorldsStartWithThePlateAndTenDegrees) {
  const StartBox box = section6_start_box(map1());
  EXPECT_DOUBLE_EQ(box.nominal.x(), -1.4);
  EXPECT_DOUBLE_EQ(box.nominal.y(), -1.9);
  EXPECT_DOUBLE_EQ(box.nominal.yaw, 1.5708);
  EXPECT_DOUBLE_EQ(box.half_x_m, 0.15);
  EXPECT_DOUBLE_EQ(box.half_y_m, 0.15);
  EXPECT_NEAR(rad2deg(box.half_yaw_rad), 10.0, 1e-12);
  // The whole box lies inside section 6 ([-2.09, 0.26] x [-2.5, -0.52]) with the body's room:
  // no start of it needs a redraw.
  const world::World w = map1();
  const sim::StaticGeometry g(w);
  const world::Region* six = nullptr;
  for (const auto& r : w.sections)
    if (r.name == "6") six = &r;
  ASSERT_NE(six, nullptr);
  for (double sx : {-1.0, 1.0})
    for (double sy : {-1.0, 1.0}) {
      const Vec2 c{box.nominal.x() + sx * box.half_x_m, box.nominal.y() + sy * box.half_y_m};
      EXPECT_TRUE(six->contains(c)) << c.x << ", " << c.y;
      EXPECT_FALSE(g.overlapping_obstacle(c, kBody + kStartClearance_m)) << c.x << ", " << c.y;
    }
  world::World none = w;
  none.starts.clear();
  EXPECT_THROW(section6_start_box(none), Error);
}

TEST(ThesisStarts, SampleIsDeterministicInsideTheBoxAndOnePerStratum) {
  const world::World w = map1();
  const sim::StaticGeometry g(w);
  const StartBox box = section6_start_box(w);
  const int n = 24;
  const auto a = sample_starts(box, n, 1, g, kBody);
  const auto b = sample_starts(box, n, 1, g, kBody);
  ASSERT_EQ(a.size(), 24u);
  ASSERT_EQ(b.size(), 24u);
  for (int i = 0; i < n; ++i) {
    EXPECT_EQ(a[i].x(), b[i].x());  // bit for bit
    EXPECT_EQ(a[i].y(), b[i].y());
    EXPECT_EQ(a[i].yaw, b[i].yaw);
  }
  const auto c = sample_starts(box, n, 2, g, kBody);
  int same = 0;
  for (int i = 0; i < n; ++i) same += a[i].x() == c[i].x() ? 1 : 0;
  EXPECT_EQ(same, 0);  // another seed, other starts
  // Latin hypercube: each dimension's n equal strata hold one start each.
  std::set<int> sx, sy, syaw;
  for (const Pose2& p : a) {
    EXPECT_TRUE(box.contains(p)) << p.x() << ", " << p.y() << ", " << p.yaw;
    auto stratum = [&](double v, double mid, double half) {
      return static_cast<int>(std::floor((v - (mid - half)) / (2 * half) * n));
    };
    sx.insert(stratum(p.x(), box.nominal.x(), box.half_x_m));
    sy.insert(stratum(p.y(), box.nominal.y(), box.half_y_m));
    syaw.insert(stratum(p.yaw, box.nominal.yaw, box.half_yaw_rad));
  }
  EXPECT_EQ(sx.size(), 24u);
  EXPECT_EQ(sy.size(), 24u);
  EXPECT_EQ(syaw.size(), 24u);
  EXPECT_EQ(*sx.begin(), 0);
  EXPECT_EQ(*sx.rbegin(), 23);
  // The first n starts of a larger sample are not the smaller sample (the strata differ), but a
  // sample of one is the same whatever is asked after it.
  EXPECT_EQ(sample_starts(box, 1, 1, g, kBody)[0].x(), sample_starts(box, 1, 1, g, kBody)[0].x());
  EXPECT_THROW(sample_starts(box, 0, 1, g, kBody), Error);
}

TEST(ThesisStarts, StartsAcrossAWallAreDrawnAgainClearOfIt) {
  // A box across wall(1) (centre x -2.13, 0.08 m thick: faces at -2.17 and -2.09) and, to the
  // west, reaching the arena's inner face at x = -2.5.
  const world::World w = map1();
  const sim::StaticGeometry g(w);
  const StartBox box{{-2.13, -1.0, 1.5708}, 0.35, 0.3, deg2rad(10)};
  const auto s = sample_starts(box, 40, 7, g, kBody);
  ASSERT_EQ(s.size(), 40u);
  const double room = kBody + kStartClearance_m;  // 0.098 m
  int west = 0, east = 0;
  for (const Pose2& p : s) {
    EXPECT_TRUE(box.contains(p));
    // The wall's faces and the arena's, by hand: the body's disc touches none of them.
    const bool in_corridor = p.x() <= -2.17 - room + 1e-12 && p.x() >= -2.5 + room - 1e-12;
    const bool in_open = p.x() >= -2.09 + room - 1e-12;
    EXPECT_TRUE(in_corridor || in_open) << p.x();
    EXPECT_FALSE(g.overlapping_obstacle(p.position, room));
    (in_corridor ? west : east) += 1;
  }
  // Both sides are free: redrawn starts land on either (section 1's corridor is 0.33 m wide,
  // leaving a 0.134 m band for the body's centre; the east side's band in the box is 0.212 m).
  EXPECT_GT(west, 0);
  EXPECT_GT(east, west);
  // A box wholly inside BOX_2 (0.3 m square at (1.767, -1.752)) has no free place.
  const StartBox inside{{1.76719, -1.75155, 0.0}, 0.05, 0.05, 0.0};
  EXPECT_THROW(sample_starts(inside, 3, 1, g, kBody), Error);
}

StartRun run_with(std::vector<std::string> sections, std::int64_t grazes, std::int64_t crashes,
                  double err, bool matches, bool within) {
  StartRun r;
  for (auto& s : sections) r.ours.sections_entered.push_back({s, 0.0});
  r.ours.grazes = grazes;
  r.ours.crashes = crashes;
  r.ours.collisions = grazes + crashes;
  r.ours.thesis_error_pct_max = err;
  r.matches = matches;
  r.within_bound = within;
  return r;
}

TEST(ThesisStarts, OutcomesGroupRunsAndAddUp) {
  const std::vector<StartRun> runs{
      run_with({"6", "7"}, 0, 0, 0.01, false, true),  //
      run_with({"6", "7", "5"}, 0, 0, 0.02, false, true),
      run_with({"6", "7"}, 0, 1, 3.5, false, false),  // crashed: another outcome
      run_with({"6", "7"}, 0, 0, 0.03, false, true),
      run_with({"6", "5", "8", "9"}, 0, 0, 0.5, true, true),
      run_with({"7", "6"}, 0, 0, 0.04, false, true),  // another order: another outcome
      run_with({"6", "7"}, 0, 0, 0.005, false, true),
      run_with({"6", "7"}, 0, 3, 4.5, false, false),
      run_with({"6", "7"}, 1, 2, 4.0, false, false),  // grazed as well: another outcome
  };
  const auto o = start_outcomes(runs);
  ASSERT_EQ(o.size(), 6u);
  int total = 0;
  for (const auto& g : o) total += g.runs;
  EXPECT_EQ(total, 9);
  // Most frequent first: 6, 7 without collision (3 runs), then 6, 7 crashed (2), then the
  // single ones in order of their first run.
  EXPECT_EQ(o[0].sections, (std::vector<std::string>{"6", "7"}));
  EXPECT_FALSE(o[0].crashed);
  EXPECT_EQ(o[0].runs, 3);
  EXPECT_DOUBLE_EQ(o[0].error_min_pct, 0.005);
  EXPECT_DOUBLE_EQ(o[0].error_max_pct, 0.03);
  EXPECT_TRUE(o[1].crashed);
  EXPECT_FALSE(o[1].grazed);
  EXPECT_EQ(o[1].runs, 2);
  EXPECT_EQ(o[1].collisions_min, 1);
  EXPECT_EQ(o[1].collisions_max, 3);
  EXPECT_EQ(o[1].grazes, 0);
  EXPECT_EQ(o[1].crashes, 4);
  EXPECT_FALSE(o[1].within_bound);
  EXPECT_EQ(o[2].sections, (std::vector<std::string>{"6", "7", "5"}));
  EXPECT_EQ(o[3].sections, (std::vector<std::string>{"6", "5", "8", "9"}));
  EXPECT_TRUE(o[3].matches);
  EXPECT_EQ(o[4].sections, (std::vector<std::string>{"7", "6"}));
  EXPECT_TRUE(o[5].crashed);
  EXPECT_TRUE(o[5].grazed);
  EXPECT_EQ(o[5].grazes, 1);
  EXPECT_TRUE(start_outcomes({}).empty());
}

}  // namespace
}  // namespace swarmmap::runner

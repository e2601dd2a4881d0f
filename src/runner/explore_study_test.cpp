// The frontier-vs-thesis verdicts of study.md (docs/study-explore.md): met, not met, and not
// shown when only a lower bound below 2 is known.
#include "runner/explore_study.hpp"

#include <gtest/gtest.h>

#include <optional>
#include <string>

namespace swarmmap::runner {
namespace {

ExploreStudyRun run_of(const std::string& explorer, const std::string& profile, double limit_s,
                       std::optional<double> t90_s) {
  ExploreStudyRun r;
  r.c = {explorer, profile, "thesis-map4", 1, limit_s};
  r.estimator = "ekf";
  r.t90_s = t90_s;
  r.t50_s = t90_s ? std::optional<double>(*t90_s / 2) : std::nullopt;
  r.explored_fraction = t90_s ? 0.95 : 0.75;
  r.end_reason = "time_up";
  r.sim_time_s = limit_s;
  return r;
}

TEST(ExploreStudyMarkdown, ALowerBoundBelowTwoIsNotShownNotMissed) {
  ExploreStudyResult res;
  // thesis-webots: the thesis explorer never reaches 90 % in 600 s, frontier at 129 s: the
  // ratio is above 600 / 129 = 4.65 >= 2, met.
  res.runs.push_back(run_of("thesis-p2", "thesis-webots", 600, std::nullopt));
  res.runs.push_back(run_of("frontier", "thesis-webots", 600, 129.0));
  // pololu-3pi-plus: the thesis explorer never reaches 90 % in 600 s, frontier at 318 s: the
  // ratio is above 600 / 318 = 1.89 only, which neither meets nor misses 2.
  res.runs.push_back(run_of("thesis-p2", "pololu-3pi-plus", 600, std::nullopt));
  res.runs.push_back(run_of("frontier", "pololu-3pi-plus", 600, 318.0));
  // lidar: both reach 90 %, 200 s / 150 s = 1.33 < 2, not met.
  res.runs.push_back(run_of("thesis-p2", "pololu-3pi-plus-lidar", 300, 200.0));
  res.runs.push_back(run_of("frontier", "pololu-3pi-plus-lidar", 300, 150.0));
  const std::string md = explore_study_markdown(res);
  EXPECT_NE(md.find("| thesis-map4 | > 4.65 (met) | > 1.89 (not shown) | 1.33 (not met) |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("Target met in 1 of 3 (world, profile) pairs; not shown in 1 "),
            std::string::npos)
      << md;
}

TEST(ExploreStudyMarkdown, FrontierNotReachingNinetyPercentIsNotMet) {
  ExploreStudyResult res;
  res.runs.push_back(run_of("thesis-p2", "pololu-3pi-plus", 600, std::nullopt));
  res.runs.push_back(run_of("frontier", "pololu-3pi-plus", 600, std::nullopt));
  const std::string md = explore_study_markdown(res);
  EXPECT_NE(md.find("| thesis-map4 | - | frontier did not reach 90 % (not met) | - |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("Target met in 0 of 1 (world, profile) pairs.\n"), std::string::npos) << md;
}

}  // namespace
}  // namespace swarmmap::runner

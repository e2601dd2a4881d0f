#include "runner/estimator_study.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "core/error.hpp"
#include "estimation/estimator_registry.hpp"

namespace swarmmap::runner {
namespace {

TEST(EstimatorStudy, EveryRegisteredKindJoinsByName) {
  const auto names = estimator_study_estimators();
  ASSERT_GE(names.size(), 3u);
  EXPECT_EQ(names[0], "odometry");
  EXPECT_EQ(names[1], "ekf");
  EXPECT_EQ(names[2], "ekf+scan_to_map");
  // The rest: the registry's kinds in its order, less thesis, wheel_odometry (= odometry) and
  // ekf (already in).
  std::vector<std::string> rest;
  for (const auto& k : estimation::estimator_kinds()) {
    const std::string n = k.name;
    if (n != "thesis" && n != "wheel_odometry" && n != "ekf") rest.push_back(n);
  }
  EXPECT_EQ(std::vector<std::string>(names.begin() + 3, names.end()), rest);
}

TEST(EstimatorStudy, CasesInOrderAndBadNamesRejected) {
  EstimatorStudyOptions o;
  o.seeds = 2;
  o.profiles = {"pololu-3pi-plus"};
  o.estimators = {"ekf", "odometry"};  // the study's order, not the option's
  const auto cases = estimator_study_cases(o);
  ASSERT_EQ(cases.size(), 4u);
  EXPECT_EQ(cases[0].estimator, "odometry");
  EXPECT_EQ(cases[0].seed, 1);
  EXPECT_EQ(cases[1].estimator, "odometry");
  EXPECT_EQ(cases[1].seed, 2);
  EXPECT_EQ(cases[2].estimator, "ekf");
  for (const auto& c : cases) {
    EXPECT_EQ(c.world, "thesis-map1");
    EXPECT_EQ(c.time_limit_s, 600.0);
  }
  // Defaults: both profiles, every estimator, one seed.
  EXPECT_EQ(estimator_study_cases({}).size(), 2 * estimator_study_estimators().size());
  EstimatorStudyOptions bad;
  bad.estimators = {"ukf"};
  EXPECT_THROW(estimator_study_cases(bad), Error);
  bad = {};
  bad.worlds = {"cave"};
  EXPECT_THROW(estimator_study_cases(bad), Error);
  bad = {};
  bad.seeds = 0;
  EXPECT_THROW(estimator_study_cases(bad), Error);
  bad = {};
  bad.time_limit_s = 0;
  EXPECT_THROW(estimator_study_cases(bad), Error);
}

}  // namespace
}  // namespace swarmmap::runner

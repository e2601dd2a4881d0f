// Issue 14 item 12: the controller study's report is derived from the profile it drove, and a
// trial that never arrived has no time to goal in study.csv.
#include <gtest/gtest.h>

#include "runner/controller_study.hpp"
#include "sim/robot_profile.hpp"

namespace swarmmap::runner {
namespace {

ControllerStudyResult two_trials(const std::string& profile) {
  ControllerStudyResult r;
  r.profile = profile;
  r.robot = sim::load_robot_profile_named(profile).description;
  ControllerTrial arrived{"thesis-map1", "a -> b", "lqr", 3.25, true, "reached",
                          12.5,          0.01,     0.02,  0.03, 0};
  ControllerTrial blocked{"thesis-map1", "a -> b", "thesis_pid", 3.25, false, "blocked",
                          0.0,           0.1,      0.2,          1.5,  0};
  r.trials = {arrived, blocked};
  return r;
}

TEST(ControllerStudyReport, NamesTheProfileDrivenAndItsWheels) {
  const std::string m = controller_study_markdown(two_trials("pololu-3pi-plus"));
  EXPECT_EQ(m.find("thesis-webots"), std::string::npos) << m;
  EXPECT_EQ(m.find("the thesis robot (profile"), std::string::npos);
  EXPECT_NE(m.find("profile pololu-3pi-plus (body radius 0.0485 m, wheel radius 0.016 m, axle "
                   "0.096 m, wheels up to 93.75 rad/s = 1.5 m/s)"),
            std::string::npos)
      << m;
  // How thesis_pid is rescaled: 0.035 / 0.016 forward, (0.035 / 0.1497) / (0.016 / 0.096) turning.
  EXPECT_NE(m.find("forward wheel speeds x2.188 (same m/s; drive cap 8 rad/s = 0.128 m/s), PID "
                   "gains and turning cap x1.403"),
            std::string::npos)
      << m;
  EXPECT_NE(m.find("(93.75 rad/s, 9.38x the thesis robot's 10; 8 rad/s in this study)"),
            std::string::npos)
      << m;
  const std::string t = controller_study_markdown(two_trials("thesis-webots"));
  EXPECT_NE(t.find("profile thesis-webots (body radius 0.078 m"), std::string::npos) << t;
  EXPECT_EQ(t.find("rescaled"), std::string::npos);  // the thesis robot: its own gains
}

TEST(ControllerStudyReport, ATrialThatNeverArrivedHasAnEmptyTimeToGoal) {
  const std::string c = controller_study_csv(two_trials("pololu-3pi-plus"));
  EXPECT_NE(c.find("thesis-map1,\"a -> b\",3.2500,lqr,true,reached,12.500,0.01000,"),
            std::string::npos)
      << c;
  EXPECT_NE(c.find("thesis-map1,\"a -> b\",3.2500,thesis_pid,false,blocked,,0.10000,"),
            std::string::npos)
      << c;
  EXPECT_EQ(c.find("0.000,"), std::string::npos) << c;
}

}  // namespace
}  // namespace swarmmap::runner

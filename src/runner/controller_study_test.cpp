// Issue 14 item 12: on the Pololu 3pi+ (16 mm wheels, 96 mm axle) thesis_pid, its figures
// rescaled from the thesis robot, reaches the end of every route of the study, as LQR and pure
// pursuit do (with the thesis's wheel-speed figures unscaled it crept at 0.2 rad/s wheels near
// each waypoint and stalled: 0 of 4, "blocked").
#include <gtest/gtest.h>

#include <filesystem>

#include "runner/controller_study.hpp"

namespace swarmmap::runner {
namespace {

TEST(ControllerStudy, ThesisPidReachesEveryRouteOnThePololu3piPlus) {
  ControllerStudyOptions o;
  o.profile = "pololu-3pi-plus";
  o.out_dir = (std::filesystem::temp_directory_path() / "swarmmap-controller-study-3pi").string();
  o.jobs = 2;
  o.progress = false;
  const ControllerStudyResult r = run_controller_study(o);
  int pid = 0, pid_reached = 0;
  for (const auto& t : r.trials) {
    if (t.controller != "thesis_pid") continue;
    ++pid;
    pid_reached += t.reached;
    EXPECT_TRUE(t.reached) << t.map << " " << t.route << ": " << t.end_reason;
    EXPECT_LT(t.final_error_m, 0.05);
    EXPECT_EQ(t.collisions, 0);
  }
  EXPECT_EQ(pid, 4);
  EXPECT_EQ(pid_reached, 4);
  std::filesystem::remove_all(o.out_dir);
}

}  // namespace
}  // namespace swarmmap::runner

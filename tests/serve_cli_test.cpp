// `swarmmap serve` on bad input: one line naming what is wrong, exit status 2, nothing served.
// (The server itself is tested from web/test/ with a real WebSocket client and Chromium.)
#include <gtest/gtest.h>

#include <fstream>

#include "cli_harness.hpp"

namespace swarmmap::test {
namespace {

int lines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

TEST(ServeCli, NotARunDirectory) {
  const CliResult r = run_cli({"serve", "/nonexistent/run"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("/nonexistent/run: not a run directory"), std::string::npos) << r.err;
  EXPECT_EQ(lines(r.err), 1);
}

TEST(ServeCli, MalformedTrajectoryNamesFileAndLine) {
  const std::string dir = make_temp_dir("serve-bad");
  std::ofstream(dir + "/trajectory.csv")
      << "t_s,robot,true_x_m,true_y_m,true_yaw_rad,est_x_m,est_y_m,est_yaw_rad,gps_x_m,gps_y_m\n"
      << "0.0,r0,1,2,3\n";
  const CliResult r = run_cli({"serve", dir});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("trajectory.csv:2: expected at least 8 columns"), std::string::npos)
      << r.err;
}

TEST(ServeCli, BadBindAddress) {
  const std::string dir = make_temp_dir("serve-bind");
  const CliResult r = run_cli({"serve", dir, "--bind", "not-an-address"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--bind: 'not-an-address' is not an IP address"), std::string::npos)
      << r.err;
}

}  // namespace
}  // namespace swarmmap::test

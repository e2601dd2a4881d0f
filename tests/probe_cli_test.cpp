// `swarmmap probe`: JSON values against the geometry of thesis map 1, and bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "cli_harness.hpp"

namespace swarmmap::test {
namespace {

using nlohmann::json;

const std::string kStart = "-2.31867,-2.11749,1.5707963267948966";  // map 1, section 1

TEST(ProbeCli, ThesisRobotAtTheSection1Start) {
  const auto r =
      run_cli({"probe", "worlds/thesis-map1.yaml", "--robot", "thesis-webots", "--pose", kStart});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["robot"], "thesis-webots");
  const auto& s = j["sensors"];
  ASSERT_EQ(s.size(), 6u);
  for (int k = 0; k < 6; ++k) {
    EXPECT_EQ(s[k]["name"], "ds_" + std::to_string(k));
    EXPECT_EQ(s[k]["type"], "laser");
  }
  // ds_0 looks up the corridor: nothing within 2 m.
  EXPECT_EQ(s[0]["value"].get<double>(), 200.0);
  EXPECT_TRUE(s[0]["distance_m"].is_null());
  EXPECT_TRUE(s[0]["hit"].is_null());
  // ds_2 (right, east) to wall(1)'s face x = -2.17 from the ring at x = -2.23867.
  EXPECT_NEAR(s[2]["value"].get<double>(), 6.867, 1e-3);
  EXPECT_NEAR(s[2]["hit"][0].get<double>(), -2.17, 1e-4);
  EXPECT_NEAR(s[2]["hit"][1].get<double>(), -2.11749, 1e-4);
  // ds_3 (back) to the arena's south face: 30.251 cm; ds_4 (left) 10.133 cm rounded to 10.
  EXPECT_NEAR(s[3]["value"].get<double>(), 30.251, 1e-3);
  EXPECT_EQ(s[4]["value"].get<double>(), 10.0);
  EXPECT_NEAR(s[4]["distance_m"].get<double>(), 0.10133, 1e-5);
  // Compass: heading +y; GPS: the pose.
  EXPECT_NEAR(j["compass"][0].get<double>(), 1.0, 1e-12);
  EXPECT_NEAR(j["compass"][1].get<double>(), 0.0, 1e-12);
  EXPECT_NEAR(j["compass_heading_rad"].get<double>(), 1.5707963267948966, 1e-12);
  EXPECT_NEAR(j["gps"][0].get<double>(), -2.31867, 1e-12);
  EXPECT_NEAR(j["gps"][1].get<double>(), -2.11749, 1e-12);
  EXPECT_TRUE(j["lidars"].empty());
}

TEST(ProbeCli, SamplesGiveMeanAndStandardDeviation) {
  // The 3pi+ ToF ring: 3 % noise below 1.2 m. Facing the east wall of section 1 (x = -2.17)
  // from x = -2.3: the ring is at 0.045 m, the wall 0.085 m ahead.
  const auto r = run_cli({"probe", "worlds/thesis-map1.yaml", "--robot", "pololu-3pi-plus",
                          "--pose", "-2.3,-2.0,0", "--samples", "400", "--seed", "5"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  const auto& ds0 = j["sensors"][0];
  EXPECT_EQ(ds0["samples"], 400);
  EXPECT_EQ(ds0["type"], "generic");
  const double mean = ds0["mean"], sd = ds0["std"];
  // Five rays over 25 deg on a wall 0.085 m away: weighted mean distance just above 0.085 m,
  // i.e. about 86 mm, with sigma about 3 % of it (2.6 mm) before 1 mm rounding.
  EXPECT_GT(mean, 84.0);
  EXPECT_LT(mean, 90.0);
  EXPECT_GT(sd, 1.8);
  EXPECT_LT(sd, 3.5);
  // The thesis lasers have no noise: std 0.
  const auto t = run_cli({"probe", "worlds/thesis-map1.yaml", "--pose", kStart, "--samples", "20"});
  ASSERT_EQ(t.exit_code, 0) << t.err;
  const json k = json::parse(t.out);
  EXPECT_EQ(k["sensors"][3]["std"].get<double>(), 0.0);
  EXPECT_NEAR(k["sensors"][3]["mean"].get<double>(), 30.251, 1e-3);
}

TEST(ProbeCli, LidarProfileGivesAFullTurn) {
  const auto r = run_cli({"probe", "worlds/thesis-map1.yaml", "--robot", "pololu-3pi-plus-lidar",
                          "--pose", "1.8,1.5,0"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  ASSERT_EQ(j["lidars"].size(), 1u);
  const auto& l = j["lidars"][0];
  EXPECT_TRUE(l["complete"].get<bool>());
  EXPECT_EQ(l["ranges_m"].size(), 1450u);
  // Straight ahead (index 725, angle 0): the arena's east face x = 2.5, 0.7 m away (1 % noise).
  EXPECT_NEAR(l["ranges_m"][725].get<double>(), 0.7, 0.05);
}

TEST(ProbeCli, BadPosesExitTwoWithOneLine) {
  struct Case {
    std::string pose, needle;
  };
  const Case cases[] = {{"-2.13,-0.5,0", "overlaps obstacle 'wall(1)'"},
                        {"3,0,0", "outside the arena"},
                        {"1,2", "three numbers"},
                        {"1,2,x", "not a number"},
                        {"1,,2", "not a number"},
                        {"-0.632595,-1.325,0", "BOX_0"}};
  for (const auto& c : cases) {
    const auto r = run_cli({"probe", "worlds/thesis-map1.yaml", "--pose", c.pose});
    EXPECT_EQ(r.exit_code, 2) << c.pose;
    EXPECT_NE(r.err.find(c.needle), std::string::npos) << c.pose << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_TRUE(r.out.empty());
  }
}

TEST(ProbeCli, BadRobotWorldOrSamplesExitTwo) {
  auto r =
      run_cli({"probe", "worlds/thesis-map1.yaml", "--robot", "no-such-robot", "--pose", kStart});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("no-such-robot"), std::string::npos) << r.err;
  r = run_cli({"probe", "worlds/no-such-world.yaml", "--pose", kStart});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("no-such-world.yaml"), std::string::npos) << r.err;
  r = run_cli({"probe", "worlds/thesis-map1.yaml", "--pose", kStart, "--samples", "0"});
  EXPECT_EQ(r.exit_code, 2);
  r = run_cli({"probe", "worlds/thesis-map1.yaml"});
  EXPECT_EQ(r.exit_code, 2);
  // A broken profile names its file and line.
  const std::string dir = make_temp_dir("probe");
  const std::string bad = dir + "/bad.yaml";
  std::FILE* f = std::fopen(bad.c_str(), "w");
  std::fputs(
      "body: {radius_m: 0.05}\nwheels: {radius_m: 0.02, axle_m: 0.1, max_speed_rad_s: 5,\n"
      "  max_accel_rad_s2: 10, colour: 1}\n",
      f);
  std::fclose(f);
  r = run_cli({"probe", "worlds/thesis-map1.yaml", "--robot", bad, "--pose", kStart});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("bad.yaml:3"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("colour"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace swarmmap::test

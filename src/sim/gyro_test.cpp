#include "sim/gyro.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/angle.hpp"
#include "sim/robot_profile.hpp"
#include "sim/simulator.hpp"

namespace swarmmap::sim {
namespace {

TEST(Gyro, WhiteNoiseHasTheDensitysSigmaAtTheStep) {
  GyroSpec s;
  s.present = true;
  s.noise_density_rad_s_sqrt_hz = 1.2217e-4;  // 7 mdps/sqrt(Hz)
  Gyro g(s, Rng(3));
  const double dt = 0.01;
  const int n = 50000;
  double sum = 0, sum2 = 0;
  for (int i = 0; i < n; ++i) {
    const double v = g.read(0.5, dt) - 0.5;
    sum += v;
    sum2 += v * v;
  }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  // sigma = N / sqrt(dt) = 1.2217e-3 rad/s (0.07 dps); sample sd within 1 % (1 sigma 0.3 %).
  EXPECT_NEAR(sd, 1.2217e-3, 1.2217e-5);
  EXPECT_LT(std::abs(mean), 4 * 1.2217e-3 / std::sqrt(n));
}

TEST(Gyro, StartBiasAndItsRandomWalkHaveTheConfiguredSigmas) {
  GyroSpec s;
  s.present = true;
  s.bias_sigma_rad_s = 1.745e-3;
  s.bias_drift_rad_s_sqrt_s = 7.1e-5;
  const int units = 4000;
  const double dt = 0.01, t = 100.0;
  double b0 = 0, b02 = 0, db2 = 0;
  for (int u = 0; u < units; ++u) {
    Gyro g(s, Rng::stream(9, "unit/" + std::to_string(u)));
    const double start = g.bias_rad_s();
    for (int i = 0; i < static_cast<int>(t / dt); ++i) g.read(0.0, dt);
    b0 += start;
    b02 += start * start;
    db2 += (g.bias_rad_s() - start) * (g.bias_rad_s() - start);
  }
  // 4000 units: sample sigmas within 5 % (1 sigma 1.1 %).
  EXPECT_NEAR(std::sqrt(b02 / units), 1.745e-3, 0.05 * 1.745e-3);
  EXPECT_LT(std::abs(b0 / units), 4 * 1.745e-3 / std::sqrt(units));
  // After 100 s the walk has sigma 7.1e-5 x 10 = 7.1e-4 rad/s.
  EXPECT_NEAR(std::sqrt(db2 / units), 7.1e-4, 0.05 * 7.1e-4);
}

TEST(Gyro, ReadingsAreClippedAndQuantised) {
  GyroSpec s;
  s.present = true;
  s.resolution_rad_s = 6.109e-4;
  s.range_rad_s = 17.453;
  Gyro g(s, Rng(1));
  EXPECT_EQ(g.read(30.0, 0.01), std::round(17.453 / 6.109e-4) * 6.109e-4);
  EXPECT_EQ(g.read(1.0, 0.01), std::round(1.0 / 6.109e-4) * 6.109e-4);
}

TEST(Gyro, TheSimulatedThreePiReportsItsTurnRate) {
  const RobotDescription d =
      load_robot_profile(std::string(SWARMMAP_ROOT) + "/profiles/pololu-3pi-plus.yaml").description;
  ASSERT_TRUE(d.gyro.present);
  world::World w;
  w.arena = world::Arena{{0, 0}, 2, 2, 0.1, 0.1};
  Simulator sim(w, {0.01, 4});
  sim.add_robot(d, {0, 0, 0});
  EXPECT_TRUE(sim.frame(0).has_gyro);
  sim.set_command(0, {-10, 10});
  double integrated = 0;
  for (int i = 0; i < 300; ++i) {
    sim.step();
    integrated += sim.frame(0).gyro_z_rad_s * 0.01;
  }
  // Over 3 s the integrated gyro follows the true unwrapped turn, within bias x t (0.1 dps
  // sigma: 5e-3 rad at 3 sigma) and the noise (1.2e-4 x sqrt(3) rad).
  double turned = 0;
  {
    Simulator again(w, {0.01, 4});
    again.add_robot(d, {0, 0, 0});
    again.set_command(0, {-10, 10});
    double last = 0;
    for (int i = 0; i < 300; ++i) {
      again.step();
      turned += wrap_angle(again.true_pose(0).yaw - last);
      last = again.true_pose(0).yaw;
    }
  }
  EXPECT_GT(turned, 5.0);  // about 1 turn: 10 rad/s x 0.016 x 2 / (0.096 x 1.02) x 3 s
  EXPECT_NEAR(integrated, turned, 0.02);
}

}  // namespace
}  // namespace swarmmap::sim

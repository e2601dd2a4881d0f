#include "estimation/ekf.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "core/angle.hpp"
#include "core/error.hpp"
#include "core/rng.hpp"

namespace swarmmap::estimation {
namespace {

// A synthetic robot whose errors are exactly the filter's model: each wheel's true travel is
// r dtheta + N(0, k |r dtheta|), the gyro adds a random-walking bias and white noise of
// density N, the compass adds N(0, sigma) to the heading. Encoders are exact.
struct Synthetic {
  EkfConfig config;
  double compass_sigma = 0.02;
  double true_bias0 = 0.0;
  Pose2 truth;
  std::array<double, 2> wheel{0.0, 0.0};
  double bias = 0.0;
  Rng rng;

  explicit Synthetic(std::uint64_t seed) : rng(seed) {}

  // One step of wheel speeds (rad/s) over dt: returns the gyro reading.
  double step(double wl, double wr, double dt) {
    const double r = config.wheel_radius_m, b = config.axle_m,
                 k = config.wheel_travel_variance_m2_per_m;
    wheel[0] += wl * dt;
    wheel[1] += wr * dt;
    double dl = r * wl * dt, dr = r * wr * dt;
    dl += std::sqrt(k * std::abs(dl)) * rng.normal();
    dr += std::sqrt(k * std::abs(dr)) * rng.normal();
    const double ds = 0.5 * (dl + dr), dyaw = (dr - dl) / b;
    const double mid = truth.yaw + 0.5 * dyaw;
    truth = {truth.x() + ds * std::cos(mid), truth.y() + ds * std::sin(mid),
             wrap_angle(truth.yaw + dyaw)};
    bias += config.gyro_bias_drift_rad_s_sqrt_s * std::sqrt(dt) * rng.normal();
    return dyaw / dt + bias +
           config.gyro_noise_density_rad_s_sqrt_hz / std::sqrt(dt) * rng.normal();
  }
  double compass() { return wrap_angle(truth.yaw + compass_sigma * rng.normal()); }
};

// Normalised estimation error squared of (x, y, yaw).
double nees(const Ekf& f, const Pose2& truth) {
  const Pose2 p = f.pose();
  const Eigen::Vector3d e(p.x() - truth.x(), p.y() - truth.y(), wrap_angle(p.yaw - truth.yaw));
  return e.dot(f.covariance().ldlt().solve(e));
}

// Wheel speeds of a lap: 2 s straight at 0.4 m/s, then a quarter turn in place, repeated.
std::array<double, 2> lap_command(int i) {
  const int phase = i % 300;
  if (phase < 200) return {25.0, 25.0};
  return {-7.5, 7.5};
}

TEST(Ekf, OdometryGyroAndCompassAreConsistent) {
  // 50 runs of 60 s (10 ms steps). Average NEES over the runs at 6 checkpoints: the mean of 50
  // chi-square(3) draws lies in [2.36, 3.72] with 95 % probability (chi-square(150) / 50,
  // Wilson-Hilferty), so over the 6 checkpoints the grand mean must lie there too.
  const int runs = 50, steps = 6000;
  const double dt = 0.01;
  double grand = 0;
  int checks = 0;
  for (int run = 0; run < runs; ++run) {
    Synthetic s(1000 + run);
    s.config.wheel_travel_variance_m2_per_m = 1e-5;
    s.bias = s.config.initial_bias_sigma_rad_s * s.rng.normal();
    Ekf f(s.config);
    f.reset(s.truth, Eigen::Matrix3d::Zero(), s.wheel);
    for (int i = 1; i <= steps; ++i) {
      const auto c = lap_command(i);
      const double g = s.step(c[0], c[1], dt);
      f.predict(s.wheel, dt, g);
      if (i % 10 == 0) f.update_compass(s.compass(), s.compass_sigma);
      if (i % 1000 == 0) {
        grand += nees(f, s.truth);
        ++checks;
      }
    }
  }
  const double mean = grand / checks;
  EXPECT_GT(mean, 2.36);
  EXPECT_LT(mean, 3.72);
}

TEST(Ekf, OdometryAloneIsConsistentToo) {
  const int runs = 50, steps = 3000;
  const double dt = 0.01;
  double sum = 0;
  for (int run = 0; run < runs; ++run) {
    Synthetic s(77 + run);
    s.config.wheel_travel_variance_m2_per_m = 1e-5;
    Ekf f(s.config);
    f.reset(s.truth, Eigen::Matrix3d::Zero(), s.wheel);
    for (int i = 1; i <= steps; ++i) {
      const auto c = lap_command(i);
      s.step(c[0], c[1], dt);
      f.predict(s.wheel, dt);
    }
    sum += nees(f, s.truth);
  }
  EXPECT_GT(sum / runs, 2.36);
  EXPECT_LT(sum / runs, 3.72);
}

TEST(Ekf, CompassBoundsTheHeadingError) {
  // Heavy wheel noise, no gyro: without the compass the heading's sigma grows past 0.2 rad in
  // 200 s; with it every 0.1 s it stays below the compass's 0.02 rad, and the true error stays
  // inside 3 sigma.
  const double dt = 0.01;
  auto run = [&](bool compass, double& worst_ratio) {
    Synthetic s(5);
    s.config.wheel_travel_variance_m2_per_m = 1e-4;
    Ekf f(s.config);
    f.reset(s.truth, Eigen::Matrix3d::Zero(), s.wheel);
    worst_ratio = 0;
    int outside = 0, checks = 0;
    for (int i = 1; i <= 20000; ++i) {
      const auto c = lap_command(i);
      s.step(c[0], c[1], dt);
      f.predict(s.wheel, dt);
      if (compass && i % 10 == 0) f.update_compass(s.compass(), s.compass_sigma);
      if (i % 100 == 0) {
        const double e = std::abs(wrap_angle(f.pose().yaw - s.truth.yaw));
        outside += e > 3 * std::sqrt(f.covariance()(2, 2));
        ++checks;
      }
    }
    worst_ratio = static_cast<double>(outside) / checks;
    return std::sqrt(f.covariance()(2, 2));
  };
  double outside_with = 0, outside_without = 0;
  const double without = run(false, outside_without);
  EXPECT_GT(without, 0.2);
  const double with = run(true, outside_with);
  EXPECT_LT(with, 0.02);
  EXPECT_GT(with, 0.002);
  EXPECT_LE(outside_with, 0.02);  // 3 sigma: 0.3 % expected
}

TEST(Ekf, GyroBiasIsLearntWhileStandingStill) {
  // Wheels still: odometry says the yaw does not change (zero travel, zero variance), so the
  // gyro's reading is its bias.
  EkfConfig c;
  Ekf f(c);
  f.reset({0, 0, 0}, Eigen::Matrix3d::Zero(), {0, 0});
  Rng rng(2);
  for (int i = 0; i < 1000; ++i)
    f.predict({0, 0}, 0.01, 0.01 + c.gyro_noise_density_rad_s_sqrt_hz / 0.1 * rng.normal());
  // 10 s of white noise 1.2e-4 / sqrt(Hz): the mean is known to 1.2e-4 / sqrt(10) = 4e-5.
  EXPECT_NEAR(f.gyro_bias_rad_s(), 0.01, 2e-4);
  EXPECT_NEAR(f.pose().yaw, 0.0, 1e-12);
}

TEST(Ekf, ASlowTurnBetweenEncoderCountsIsNotTakenForGyroBias) {
  // The 3pi+'s encoders (358.3 counts per wheel turn) in a slow turn in place at 0.05 rad/s:
  // a wheel moves one count (0.28 mm) every 0.12 s, so most 10 ms steps see no count at all.
  // Odometry alone would call those steps "no rotation, exactly" and blame the gyro's reading
  // on its bias; with the counts' quantisation in the model the gyro carries the turn.
  auto run = [](double resolution_rad) {
    EkfConfig c;
    c.encoder_resolution_rad = resolution_rad;
    Ekf f(c);
    const double q = kTwoPi / 358.3, dt = 0.01, w = 0.05;
    const double wheel_rate = w * c.axle_m / 2 / c.wheel_radius_m;  // rad/s per wheel
    f.reset({0, 0, 0}, Eigen::Matrix3d::Zero(), {0, 0});
    Rng rng(8);
    for (int i = 1; i <= 2000; ++i) {
      const double a = wheel_rate * dt * i;
      const std::array<double, 2> counts{std::round(-a / q) * q, std::round(a / q) * q};
      f.predict(counts, dt, w + c.gyro_noise_density_rad_s_sqrt_hz / std::sqrt(dt) * rng.normal());
    }
    return std::make_pair(f.gyro_bias_rad_s(), wrap_angle(f.pose().yaw - w * 20.0));
  };
  const auto with = run(kTwoPi / 358.3);
  EXPECT_LT(std::abs(with.first), 2e-3);  // the true bias is 0
  EXPECT_LT(std::abs(with.second), 0.01);
  const auto without = run(0.0);
  EXPECT_GT(std::abs(without.first), 5e-3);  // what the quantisation term is there for
}

TEST(Ekf, PoseUpdateIsTheKalmanWeightedMean) {
  EkfConfig c;
  Ekf f(c);
  f.reset({0, 0, 0}, Eigen::Vector3d(0.04, 0.04, 0.01).asDiagonal(), {0, 0});
  f.update_pose({1, 2, 0.1}, Eigen::Vector3d(0.01, 0.01, 0.01).asDiagonal());
  // x = 0.04 / (0.04 + 0.01) * 1, var = 0.04 * 0.01 / 0.05; yaw = 0.01 / 0.02 * 0.1.
  EXPECT_NEAR(f.pose().x(), 0.8, 1e-12);
  EXPECT_NEAR(f.pose().y(), 1.6, 1e-12);
  EXPECT_NEAR(f.pose().yaw, 0.05, 1e-12);
  EXPECT_NEAR(f.covariance()(0, 0), 0.008, 1e-12);
  EXPECT_NEAR(f.covariance()(2, 2), 0.005, 1e-12);
}

TEST(Ekf, CompassInnovationIsWrapped) {
  EkfConfig c;
  Ekf f(c);
  f.reset({0, 0, kPi - 0.05}, Eigen::Vector3d(0, 0, 0.01).asDiagonal(), {0, 0});
  f.update_compass(-kPi + 0.05, 0.1);  // 0.1 rad ahead across the seam, not 6.18 behind
  EXPECT_NEAR(wrap_angle(f.pose().yaw - (kPi - 0.05)), 0.1 * 0.01 / 0.02, 1e-12);
}

TEST(Ekf, RelativePoseIsMeasuredInTheAnchorsFrame) {
  EkfConfig c;
  c.wheel_travel_variance_m2_per_m = 1e-3;
  Ekf f(c);
  f.reset({1, 0, kPi / 2}, Eigen::Matrix3d::Zero(), {0, 0});
  f.set_anchor();
  // 1 m straight on: wheels 1 / 0.016 rad each, in 100 steps.
  for (int i = 1; i <= 100; ++i) f.predict({i * 0.625, i * 0.625}, 0.01);
  EXPECT_NEAR(f.pose().y(), 1.0, 1e-12);
  // Laser odometry says 1.0 m ahead and 0.02 m to the left of the anchor, turned 0.01 rad.
  f.update_relative_pose({1.0, 0.02, 0.01}, Eigen::Vector3d(1e-8, 1e-8, 1e-8).asDiagonal());
  const Pose2 rel = f.anchor().inverse().compose(f.pose());
  EXPECT_NEAR(rel.x(), 1.0, 1e-4);
  EXPECT_NEAR(rel.y(), 0.02, 1e-4);
  EXPECT_NEAR(rel.yaw, 0.01, 1e-4);
  // The anchor was exact, so the world pose is the anchor composed with the measurement:
  // left of a robot facing north is west.
  EXPECT_NEAR(f.pose().x(), 1.0 - 0.02, 1e-4);
  EXPECT_NEAR(f.pose().y(), 1.0, 1e-4);
}

TEST(Ekf, ConfigurationFromAProfileTakesWhatTheBrainMayKnow) {
  RobotDescription d;
  d.wheel_radius_m = 0.016;
  d.axle_length_m = 0.096;
  d.odometry_axle_m = 0.097;
  d.encoders.counts_per_wheel_turn = 358.3;
  d.gyro.present = true;
  d.gyro.noise_density_rad_s_sqrt_hz = 1.2217e-4;
  d.gyro.range_rad_s = 17.453;
  const EkfConfig c = ekf_config_for(d, 2e-6);
  EXPECT_EQ(c.axle_m, 0.097);  // the believed axle, not the true one
  EXPECT_EQ(c.wheel_travel_variance_m2_per_m, 2e-6);
  EXPECT_NEAR(c.encoder_resolution_rad, kTwoPi / 358.3, 1e-15);
  EXPECT_EQ(c.gyro_range_rad_s, 17.453);
  d.gyro.present = false;
  EXPECT_EQ(ekf_config_for(d, 2e-6).gyro_noise_density_rad_s_sqrt_hz, 0.0);  // no gyro updates
}

TEST(Ekf, BadConfigurationIsAnError) {
  EkfConfig c;
  c.axle_m = 0;
  EXPECT_THROW(Ekf{c}, Error);
  c = EkfConfig{};
  c.wheel_travel_variance_m2_per_m = -1;
  EXPECT_THROW(Ekf{c}, Error);
}

}  // namespace
}  // namespace swarmmap::estimation

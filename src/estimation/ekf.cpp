#include "estimation/ekf.hpp"

#include <Eigen/Dense>
#include <cmath>

#include "core/angle.hpp"
#include "core/error.hpp"

namespace swarmmap::estimation {
namespace {
constexpr int kX = 0, kY = 1, kYaw = 2, kBias = 3, kAnchor = 4;
}

EkfConfig ekf_config_for(const RobotDescription& d, double k) {
  EkfConfig c;
  c.wheel_radius_m = d.wheel_radius_m;
  c.axle_m = d.odometry_axle_m;
  c.wheel_travel_variance_m2_per_m = k;
  c.encoder_resolution_rad = d.encoders.counts_per_wheel_turn > 0
                                 ? kTwoPi / d.encoders.counts_per_wheel_turn
                                 : d.encoders.resolution_rad;
  c.gyro_noise_density_rad_s_sqrt_hz = d.gyro.present ? d.gyro.noise_density_rad_s_sqrt_hz : 0.0;
  c.gyro_resolution_rad_s = d.gyro.resolution_rad_s;
  c.gyro_range_rad_s = d.gyro.range_rad_s;
  c.gyro_bias_drift_rad_s_sqrt_s = d.gyro.bias_drift_rad_s_sqrt_s;
  c.initial_bias_sigma_rad_s = d.gyro.bias_sigma_rad_s;
  return c;
}

Ekf::Ekf(const EkfConfig& c) : config_(c) {
  if (!(c.wheel_radius_m > 0) || !(c.axle_m > 0))
    throw Error("EKF: wheel radius and axle must be > 0");
  if (!(c.wheel_travel_variance_m2_per_m >= 0) || !(c.gyro_noise_density_rad_s_sqrt_hz >= 0) ||
      !(c.gyro_bias_drift_rad_s_sqrt_s >= 0) || !(c.initial_bias_sigma_rad_s >= 0) ||
      !(c.gyro_resolution_rad_s >= 0) || !(c.gyro_range_rad_s >= 0) ||
      !(c.encoder_resolution_rad >= 0))
    throw Error("EKF: noise figures must be >= 0");
  reset(Pose2{}, Eigen::Matrix3d::Zero(), {0.0, 0.0});
}

void Ekf::reset(const Pose2& pose, const Eigen::Matrix3d& cov,
                const std::array<double, 2>& wheel_angle_rad) {
  x_.setZero();
  x_(kX) = pose.x();
  x_(kY) = pose.y();
  x_(kYaw) = wrap_angle(pose.yaw);
  P_.setZero();
  P_.topLeftCorner<3, 3>() = cov;
  P_(kBias, kBias) = config_.initial_bias_sigma_rad_s * config_.initial_bias_sigma_rad_s;
  last_wheel_rad_ = wheel_angle_rad;
  clipped_ = 0;
  set_anchor();
}

void Ekf::set_anchor() {
  x_.segment<3>(kAnchor) = x_.head<3>();
  // The anchor is a copy of the pose: its rows and columns are the pose's.
  P_.middleRows<3>(kAnchor) = P_.topRows<3>();
  P_.middleCols<3>(kAnchor) = P_.leftCols<3>();
}

Pose2 Ekf::pose() const {
  return {x_(kX), x_(kY), x_(kYaw)};
}
Pose2 Ekf::anchor() const {
  return {x_(kAnchor), x_(kAnchor + 1), x_(kAnchor + 2)};
}

void Ekf::predict(const std::array<double, 2>& wheel, double dt_s, std::optional<double> gyro) {
  const double r = config_.wheel_radius_m, b = config_.axle_m;
  const double dl = r * (wheel[0] - last_wheel_rad_[0]);
  const double dr = r * (wheel[1] - last_wheel_rad_[1]);
  last_wheel_rad_ = wheel;
  const double ds = 0.5 * (dr + dl), dyaw = (dr - dl) / b;
  const double mid = x_(kYaw) + 0.5 * dyaw, c = std::cos(mid), s = std::sin(mid);

  const bool use_gyro =
      gyro && config_.gyro_noise_density_rad_s_sqrt_hz > 0 && dt_s > 0 &&
      !(config_.gyro_range_rad_s > 0 && std::abs(*gyro) >= 0.999 * config_.gyro_range_rad_s);
  if (gyro && !use_gyro && config_.gyro_range_rad_s > 0 &&
      std::abs(*gyro) >= 0.999 * config_.gyro_range_rad_s)
    ++clipped_;

  // Augmented with the yaw before the step (index kStates) for the gyro update.
  constexpr int N = kStates + 1;
  Eigen::Matrix<double, N, 1> xa;
  xa.head<kStates>() = x_;
  xa(kStates) = x_(kYaw);
  Eigen::Matrix<double, N, N> Pa;
  Pa.topLeftCorner<kStates, kStates>() = P_;
  Pa.block<1, kStates>(kStates, 0) = P_.row(kYaw);
  Pa.block<kStates, 1>(0, kStates) = P_.col(kYaw);
  Pa(kStates, kStates) = P_(kYaw, kYaw);

  // Motion: state Jacobian F (identity but for d(x, y)/d yaw) and wheel-noise Jacobian G.
  xa(kX) += ds * c;
  xa(kY) += ds * s;
  xa(kYaw) += dyaw;
  Eigen::Matrix<double, N, N> F = Eigen::Matrix<double, N, N>::Identity();
  F(kX, kYaw) = -ds * s;
  F(kY, kYaw) = ds * c;
  Eigen::Matrix<double, N, 2> G = Eigen::Matrix<double, N, 2>::Zero();  // columns: dr, dl
  const double h = ds / (2 * b);
  G(kX, 0) = 0.5 * c - h * s;
  G(kX, 1) = 0.5 * c + h * s;
  G(kY, 0) = 0.5 * s + h * c;
  G(kY, 1) = 0.5 * s - h * c;
  G(kYaw, 0) = 1.0 / b;
  G(kYaw, 1) = -1.0 / b;
  const double k = config_.wheel_travel_variance_m2_per_m;
  const Eigen::Vector2d q(k * std::abs(dr), k * std::abs(dl));
  Pa = F * Pa * F.transpose() + G * q.asDiagonal() * G.transpose();
  const double walk = config_.gyro_bias_drift_rad_s_sqrt_s;
  Pa(kBias, kBias) += walk * walk * dt_s;

  if (use_gyro) {
    const double rq = r * config_.encoder_resolution_rad / b;
    Pa(kYaw, kYaw) += rq * rq / 3.0;
    // z = w dt = yaw - yaw_before + b dt + n.
    Eigen::Matrix<double, 1, N> H = Eigen::Matrix<double, 1, N>::Zero();
    H(kYaw) = 1.0;
    H(kStates) = -1.0;
    H(kBias) = dt_s;
    const double nd = config_.gyro_noise_density_rad_s_sqrt_hz;
    const double q_rate = config_.gyro_resolution_rad_s;
    const double R = nd * nd * dt_s + q_rate * q_rate / 12.0 * dt_s * dt_s;
    const double y = *gyro * dt_s - (xa(kYaw) - xa(kStates) + xa(kBias) * dt_s);
    const Eigen::Matrix<double, N, 1> PHt = Pa * H.transpose();
    const double S = (H * PHt)(0) + R;
    const Eigen::Matrix<double, N, 1> K = PHt / S;
    xa += K * y;
    const Eigen::Matrix<double, N, N> IKH = Eigen::Matrix<double, N, N>::Identity() - K * H;
    Pa = IKH * Pa * IKH.transpose() + K * R * K.transpose();
  }
  x_ = xa.head<kStates>();
  x_(kYaw) = wrap_angle(x_(kYaw));
  P_ = Pa.topLeftCorner<kStates, kStates>();
  P_ = 0.5 * (P_ + P_.transpose());
}

template <int M>
void Ekf::update(const Eigen::Matrix<double, M, 1>& y, const Eigen::Matrix<double, M, kStates>& H,
                 const Eigen::Matrix<double, M, M>& R) {
  const Eigen::Matrix<double, kStates, M> PHt = P_ * H.transpose();
  const Eigen::Matrix<double, M, M> S = H * PHt + R;
  const Eigen::Matrix<double, kStates, M> K = PHt * S.inverse();
  x_ += K * y;
  x_(kYaw) = wrap_angle(x_(kYaw));
  x_(kAnchor + 2) = wrap_angle(x_(kAnchor + 2));
  const Covariance IKH = Covariance::Identity() - K * H;
  P_ = IKH * P_ * IKH.transpose() + K * R * K.transpose();
  P_ = 0.5 * (P_ + P_.transpose());
}

void Ekf::update_compass(double heading_rad, double sigma_rad) {
  Eigen::Matrix<double, 1, 1> y(wrap_angle(heading_rad - x_(kYaw)));
  Eigen::Matrix<double, 1, kStates> H = Eigen::Matrix<double, 1, kStates>::Zero();
  H(kYaw) = 1.0;
  Eigen::Matrix<double, 1, 1> R(sigma_rad * sigma_rad);
  update<1>(y, H, R);
}

void Ekf::update_pose(const Pose2& z, const Eigen::Matrix3d& R) {
  const Eigen::Vector3d y(z.x() - x_(kX), z.y() - x_(kY), wrap_angle(z.yaw - x_(kYaw)));
  Eigen::Matrix<double, 3, kStates> H = Eigen::Matrix<double, 3, kStates>::Zero();
  H.leftCols<3>().setIdentity();
  update<3>(y, H, R);
}

void Ekf::update_relative_pose(const Pose2& z, const Eigen::Matrix3d& R) {
  const double ayaw = x_(kAnchor + 2), c = std::cos(ayaw), s = std::sin(ayaw);
  const double dx = x_(kX) - x_(kAnchor), dy = x_(kY) - x_(kAnchor + 1);
  const double h0 = c * dx + s * dy, h1 = -s * dx + c * dy;
  const Eigen::Vector3d y(z.x() - h0, z.y() - h1, wrap_angle(z.yaw - (x_(kYaw) - ayaw)));
  Eigen::Matrix<double, 3, kStates> H = Eigen::Matrix<double, 3, kStates>::Zero();
  H(0, kX) = c;
  H(0, kY) = s;
  H(1, kX) = -s;
  H(1, kY) = c;
  H(2, kYaw) = 1.0;
  H(0, kAnchor) = -c;
  H(0, kAnchor + 1) = -s;
  H(0, kAnchor + 2) = h1;
  H(1, kAnchor) = s;
  H(1, kAnchor + 1) = -c;
  H(1, kAnchor + 2) = -h0;
  H(2, kAnchor + 2) = -1.0;
  update<3>(y, H, R);
}

}  // namespace swarmmap::estimation

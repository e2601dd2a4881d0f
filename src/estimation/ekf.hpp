// An extended Kalman filter for a differential-drive robot (Thrun, Burgard & Fox,
// "Probabilistic Robotics", ch. 3.3 and 5.4; Siegwart & Nourbakhsh, "Introduction to
// Autonomous Mobile Robots", s. 5.2.4 and 5.6.8).
//
// State (world frame, REP-103): x, y (m), yaw (rad), gyro bias b (rad/s), and an anchor pose
// ax, ay, ayaw that relative-pose measurements (laser odometry) refer to. Units everywhere: m,
// rad, s.
//
// - Motion model: wheel odometry. Each wheel's travel ds = r dtheta has variance
//   k |ds| (Siegwart's error model: proportional to the distance the wheel rolled), carried
//   through the arc-midpoint update x += ds cos(yaw + dyaw/2), ... with its Jacobians.
// - Gyro: an update on the yaw change of the step, z = w_gyro dt = (yaw_k - yaw_k-1) + b dt +
//   n, n ~ N(0, N^2 dt) for noise density N. The previous yaw is cloned into the state for
//   the update and marginalised after it, so odometry and gyro are fused exactly as the EKF
//   equations say and the bias becomes observable. b random-walks with the configured sigma.
// - Compass: an update on yaw with the heading's sigma.
// - Pose and relative-pose measurements with a 3x3 covariance: the hooks for scan matching
//   against a map (absolute) and against an earlier scan (relative to the anchor).
// No allocation after construction; no exceptions in predict or the updates.
#pragma once

#include <Eigen/Core>
#include <array>
#include <optional>

#include "core/pose2.hpp"
#include "core/robot_description.hpp"

namespace swarmmap::estimation {

struct EkfConfig {
  double wheel_radius_m = 0.016;  ///< the radius the brain believes (m)
  double axle_m = 0.096;          ///< the axle the brain believes (m)
  /// Variance of each wheel's travel per metre it rolls (m^2/m): Siegwart's k_r = k_l.
  double wheel_travel_variance_m2_per_m = 1e-6;
  /// Encoder quantum (rad of wheel angle; 2 pi / counts per turn); 0 = exact. With a gyro, the
  /// yaw change one step's counts give is uncertain by a count whatever the wheels did: a step
  /// without a new count does not mean the robot did not turn. The gyro update then adds the
  /// quantisation variance of that yaw change, r^2 q^2 / (3 b^2) (two wheels, each the
  /// difference of two readings rounded to q), so a slow turn is not taken for gyro bias.
  double encoder_resolution_rad = 0.0;
  /// Gyro white-noise density (rad/s/sqrt(Hz)); the gyro update needs it > 0.
  double gyro_noise_density_rad_s_sqrt_hz = 1.2217e-4;
  double gyro_resolution_rad_s = 0.0;  ///< quantum (rad/s): adds q^2/12 to the rate variance
  /// Full scale (rad/s): readings at or beyond 99.9 % of it are clipped and skipped; 0 = none.
  double gyro_range_rad_s = 0.0;
  double gyro_bias_drift_rad_s_sqrt_s = 7.1e-5;  ///< bias random walk (rad/s per sqrt(s))
  double initial_bias_sigma_rad_s = 1.745e-3;    ///< prior sigma of the bias (rad/s)
};

/// The configuration a robot's brain can know from its profile: the believed wheel radius and
/// axle (odometry_axle_m), the encoder quantum and the gyro's datasheet figures. The wheel
/// travel variance is the brain's belief, given by the caller (the profile's slip is the
/// simulator's truth and stays there).
EkfConfig ekf_config_for(const RobotDescription& robot, double wheel_travel_variance_m2_per_m);

class Ekf {
 public:
  static constexpr int kStates = 7;  ///< x, y, yaw, bias, anchor x, anchor y, anchor yaw
  using State = Eigen::Matrix<double, kStates, 1>;
  using Covariance = Eigen::Matrix<double, kStates, kStates>;

  /// An Error (swarmmap::Error) unless radius and axle are > 0 and the variances >= 0.
  explicit Ekf(const EkfConfig& config);

  /// Starts at a pose with its covariance (m^2, rad^2), zero bias with the configured prior,
  /// the current wheel angles [left, right] (rad) as the odometry reference, and the anchor at
  /// the start pose.
  void reset(const Pose2& pose, const Eigen::Matrix3d& pose_covariance,
             const std::array<double, 2>& wheel_angle_rad);

  /// One step: the wheel angles [left, right] now (rad, encoder readings), the step (s) and,
  /// when one is available, the gyro's yaw rate averaged over the step (rad/s).
  void predict(const std::array<double, 2>& wheel_angle_rad, double dt_s,
               std::optional<double> gyro_z_rad_s = std::nullopt);
  /// A compass heading (rad, CCW from +x) with its sigma (rad).
  void update_compass(double heading_rad, double sigma_rad);
  /// A measured pose (world frame) with its covariance: an absolute scan match.
  void update_pose(const Pose2& measured, const Eigen::Matrix3d& covariance);
  /// A measured pose relative to the anchor (anchor^-1 * pose, in the anchor's frame) with its
  /// covariance: laser odometry.
  void update_relative_pose(const Pose2& measured_delta, const Eigen::Matrix3d& covariance);
  /// Moves the anchor to the current pose (with the pose's covariance and correlations).
  void set_anchor();

  Pose2 pose() const;
  /// Covariance of (x, y, yaw): m^2, m rad, rad^2.
  Eigen::Matrix3d covariance() const { return P_.topLeftCorner<3, 3>(); }
  const State& state() const { return x_; }
  const Covariance& full_covariance() const { return P_; }
  Pose2 anchor() const;
  double gyro_bias_rad_s() const { return x_(3); }
  /// Gyro updates skipped because the reading was at the gyro's full scale.
  long clipped_gyro_readings() const { return clipped_; }
  const EkfConfig& config() const { return config_; }

 private:
  /// A linear(ised) update with innovation y, Jacobian H (m x kStates) and noise R (Joseph form).
  template <int M>
  void update(const Eigen::Matrix<double, M, 1>& y, const Eigen::Matrix<double, M, kStates>& H,
              const Eigen::Matrix<double, M, M>& R);

  EkfConfig config_;
  State x_ = State::Zero();
  Covariance P_ = Covariance::Zero();
  std::array<double, 2> last_wheel_rad_{0.0, 0.0};
  long clipped_ = 0;
};

}  // namespace swarmmap::estimation

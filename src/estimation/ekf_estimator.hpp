// The EKF behind the Estimator interface (kind `ekf`): estimation::Ekf with wheel odometry as the
// motion model, the gyro's yaw rate fused in each prediction when the robot has one, the compass
// as a heading update, and scan-match poses as pose updates. Robot frame; m, rad, s.
#pragma once

#include "core/robot_description.hpp"
#include "estimation/ekf.hpp"
#include "estimation/estimation_config.hpp"
#include "estimation/estimator.hpp"
#include "estimation/wheel_step.hpp"

namespace swarmmap::estimation {

class EkfEstimator final : public Estimator {
 public:
  EkfEstimator(const RobotDescription& description, const EstimationConfig& config);

  void reset(const Pose2& pose, const std::array<double, 2>& wheel_angle_rad) override;
  void predict(const MotionInput& motion) override;
  void update_heading(const HeadingReading& heading) override;
  bool update_pose(const Pose2& measured, const Covariance3& covariance) override;
  double end_segment() override;

  Pose2 pose() const override { return ekf_.pose(); }
  std::optional<Covariance3> covariance() const override;
  const char* kind() const override { return "ekf"; }

 private:
  Ekf ekf_;
  WheelStep wheel_step_;
  double compass_sigma_rad_;
};

}  // namespace swarmmap::estimation

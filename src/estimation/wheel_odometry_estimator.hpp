// Plain wheel odometry behind the Estimator interface (kind `wheel_odometry`): heading and
// position from the encoders alone (WheelOdometry), the compass ignored. What a robot without a
// heading sensor has, and the motion model a filter starts from. No covariance.
#pragma once

#include "estimation/estimator.hpp"
#include "estimation/wheel_odometry.hpp"

namespace swarmmap::estimation {

class WheelOdometryEstimator final : public Estimator {
 public:
  WheelOdometryEstimator(double wheel_radius_m, double axle_m)
      : odometry_(wheel_radius_m, axle_m) {}

  void reset(const Pose2& pose, const std::array<double, 2>& wheel_angle_rad) override {
    odometry_.reset(pose, wheel_angle_rad);
    at_stop_m_ = 0.0;
  }
  void predict(const MotionInput& motion) override { odometry_.update(motion.wheel_angle_rad); }
  void update_heading(const HeadingReading&) override {}
  double end_segment() override {
    const double d = odometry_.distance_m() - at_stop_m_;
    at_stop_m_ = odometry_.distance_m();
    return d;
  }
  Pose2 pose() const override { return odometry_.pose(); }
  const char* kind() const override { return "wheel_odometry"; }

 private:
  WheelOdometry odometry_;
  double at_stop_m_ = 0.0;  // path length at the previous stop
};

}  // namespace swarmmap::estimation

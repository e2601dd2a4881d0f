// The thesis's estimate behind the Estimator interface (kind `thesis`, the default): while the
// robot explores in straight segments, ThesisDeadReckoning in the configured mode (segment: at
// each node; continuous: every step); once it starts driving curves (begin_free_motion: route
// following), the same equations applied every step, continuing from the last node. Heading
// readings without a compass (the wheel-odometry fallback) are used as the thesis would use its
// compass. No covariance.
#pragma once

#include "estimation/estimator.hpp"
#include "estimation/thesis_dead_reckoning.hpp"

namespace swarmmap::estimation {

class ThesisEstimator final : public Estimator {
 public:
  ThesisEstimator(double wheel_radius_m, DeadReckoningMode mode);

  void reset(const Pose2& pose, const std::array<double, 2>& wheel_angle_rad) override;
  void predict(const MotionInput& motion) override;
  void update_heading(const HeadingReading& heading) override;
  double end_segment() override;
  void begin_free_motion() override;
  Pose2 pose() const override { return free_ ? follow_.pose() : segments_.pose(); }
  const char* kind() const override { return "thesis"; }

 private:
  ThesisDeadReckoning segments_;  // while exploring
  ThesisDeadReckoning follow_;    // continuous, after exploring
  bool free_ = false;
  MotionInput motion_;    // this step's, applied with its heading
  double heading_ = 0.0;  // the last heading applied
};

}  // namespace swarmmap::estimation

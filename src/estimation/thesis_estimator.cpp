#include "estimation/thesis_estimator.hpp"

namespace swarmmap::estimation {

ThesisEstimator::ThesisEstimator(double wheel_radius_m, DeadReckoningMode mode)
    : segments_(wheel_radius_m, mode), follow_(wheel_radius_m, DeadReckoningMode::Continuous) {}

void ThesisEstimator::reset(const Pose2& pose, const std::array<double, 2>& wheels) {
  segments_.reset(pose.position, wheels, pose.yaw);
  free_ = false;
  motion_ = {};
  motion_.wheel_angle_rad = wheels;
  heading_ = pose.yaw;
}

void ThesisEstimator::predict(const MotionInput& motion) {
  // The thesis's equations need the step's heading: the motion is applied with it.
  motion_ = motion;
}

void ThesisEstimator::update_heading(const HeadingReading& h) {
  heading_ = h.heading_rad;
  if (free_)
    follow_.observe(motion_.wheel_angle_rad, h.heading_rad, true);
  else
    segments_.observe(motion_.wheel_angle_rad, h.heading_rad, motion_.straight);
}

double ThesisEstimator::end_segment() {
  return free_ ? follow_.end_segment() : segments_.end_segment();
}

void ThesisEstimator::begin_free_motion() {
  if (free_) return;
  // Close the segment in progress and estimate every step from its end.
  segments_.end_segment();
  follow_.reset(segments_.pose().position, motion_.wheel_angle_rad, heading_);
  free_ = true;
}

}  // namespace swarmmap::estimation

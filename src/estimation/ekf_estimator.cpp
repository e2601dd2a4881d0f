#include "estimation/ekf_estimator.hpp"

#include <algorithm>
#include <cmath>

namespace swarmmap::estimation {

namespace {
// The compass's heading sigma: its noise is added to each component of a unit vector, so near
// the horizontal plane it is (to first order) the heading's sigma in rad. An exact simulated
// compass still gets a floor: a real magnetometer is never exact (calibration, soft iron), and
// a zero measurement variance would make the filter's gain singular.
double compass_sigma(const RobotDescription& d, const EstimationConfig& c) {
  if (c.ekf_compass_sigma_rad > 0) return c.ekf_compass_sigma_rad;
  return std::max(d.compass.noise, kEkfCompassSigmaFloorRad);
}
}  // namespace

EkfEstimator::EkfEstimator(const RobotDescription& d, const EstimationConfig& c)
    : ekf_(ekf_config_for(d, c.ekf_wheel_travel_variance_m2_per_m)),
      wheel_step_(d.wheel_radius_m),
      compass_sigma_rad_(compass_sigma(d, c)) {}

void EkfEstimator::reset(const Pose2& pose, const std::array<double, 2>& wheel_angle_rad) {
  ekf_.reset(pose, Eigen::Matrix3d::Zero(), wheel_angle_rad);
  wheel_step_.reset(wheel_angle_rad);
}

void EkfEstimator::predict(const MotionInput& m) {
  const double dt = wheel_step_.step(m);
  // The gyro's rate is fused with the step it was measured over; a zero-length step (the
  // first frame) has nothing to fuse.
  ekf_.predict(m.wheel_angle_rad, dt, dt > 0 ? m.gyro_z_rad_s : std::nullopt);
}

void EkfEstimator::update_heading(const HeadingReading& h) {
  // A heading the brain derived from its own odometry carries no new information.
  if (h.from_compass) ekf_.update_compass(h.heading_rad, compass_sigma_rad_);
}

bool EkfEstimator::update_pose(const Pose2& measured, const Covariance3& c) {
  Eigen::Matrix3d cov;
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k) cov(r, k) = c[r * 3 + k];
  ekf_.update_pose(measured, cov);
  return true;
}

double EkfEstimator::end_segment() {
  return wheel_step_.end_segment();
}

std::optional<Covariance3> EkfEstimator::covariance() const {
  const Eigen::Matrix3d p = ekf_.covariance();
  Covariance3 c{};
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k) c[r * 3 + k] = p(r, k);
  return c;
}

}  // namespace swarmmap::estimation

#include "estimation/estimator_registry.hpp"

#include "core/kind_registry.hpp"
#include "estimation/ekf_estimator.hpp"
#include "estimation/slam_estimator.hpp"
#include "estimation/thesis_estimator.hpp"
#include "estimation/wheel_odometry_estimator.hpp"

namespace swarmmap::estimation {

const std::vector<EstimatorKind>& estimator_kinds() {
  static const std::vector<EstimatorKind> kinds{
      {"thesis",
       "the thesis dead reckoning: wheel travel along the compass heading, per segment while "
       "exploring, every step once following a route",
       [](const RobotDescription& d, const EstimationConfig& c) -> std::unique_ptr<Estimator> {
         return std::make_unique<ThesisEstimator>(d.wheel_radius_m, c.dead_reckoning);
       }},
      {"wheel_odometry", "differential-drive odometry from the encoders alone (no compass)",
       [](const RobotDescription& d, const EstimationConfig&) -> std::unique_ptr<Estimator> {
         return std::make_unique<WheelOdometryEstimator>(d.wheel_radius_m, believed_axle_m(d));
       }},
      {"ekf",
       "an extended Kalman filter: wheel odometry as the motion model, the gyro fused in each "
       "prediction, the compass as a heading update, the covariance kept (docs/estimation.md)",
       [](const RobotDescription& d, const EstimationConfig& c) -> std::unique_ptr<Estimator> {
         return std::make_unique<EkfEstimator>(d, c);
       }},
      {"slam",
       "graph SLAM on the first lidar: the GraphSlam of `swarmmap replay` fed scan by scan, "
       "an EKF on wheels, gyro and compass as odometry, the compass fixing the frame's heading; "
       "the robot's map is built from its keyframes at their corrected poses (docs/slam.md)",
       [](const RobotDescription& d, const EstimationConfig& c) -> std::unique_ptr<Estimator> {
         return std::make_unique<SlamEstimator>(d, c);
       }},
  };
  return kinds;
}

std::unique_ptr<Estimator> make_estimator(const RobotDescription& d, const EstimationConfig& c) {
  return kind_named(estimator_kinds(), c.kind, "estimation").make(d, c);
}

}  // namespace swarmmap::estimation

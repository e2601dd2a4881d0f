#include "estimation/estimator_registry.hpp"

#include <fmt/format.h>

#include "core/error.hpp"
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
  };
  return kinds;
}

std::unique_ptr<Estimator> make_estimator(const RobotDescription& d, const EstimationConfig& c) {
  for (const EstimatorKind& k : estimator_kinds())
    if (c.kind == k.name) return k.make(d, c);
  throw Error(fmt::format("estimation: unknown kind '{}'", c.kind));
}

}  // namespace swarmmap::estimation

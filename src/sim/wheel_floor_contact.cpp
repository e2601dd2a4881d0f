#include "sim/wheel_floor_contact.hpp"

#include <cmath>

#include "sim/friction_contact.hpp"

namespace swarmmap::sim {

BodyTwist RigidContact::twist(DiffDrive& wheels, const BodyVelocity&, double) {
  return {wheels.linear_m_s(), wheels.angular_rad_s()};
}

SlipContact::SlipContact(double wheel_radius_m, double axle_m, const MotionModelSpec& spec, Rng rng)
    : spec_(spec), axle_m_(axle_m * spec.axle_scale), rng_(rng) {
  // D_R / D_L = Ed with (D_R + D_L) / 2 = D (Borenstein & Feng 1996, eq. for the corrected
  // diameters, read the other way round).
  const double ed = spec.wheel_diameter_ratio;
  radius_m_ = {wheel_radius_m * 2.0 / (ed + 1.0), wheel_radius_m * 2.0 * ed / (ed + 1.0)};
}

double SlipContact::slip_variance_m2(double travel_m, double speed_m_s, double accel_m_s2) const {
  return spec_.slip_variance_m2_per_m * std::abs(travel_m) *
         (1.0 + std::abs(speed_m_s) / spec_.slip_speed_scale_m_s +
          std::abs(accel_m_s2) / spec_.slip_accel_scale_m_s2);
}

BodyTwist SlipContact::twist(DiffDrive& wheels, const BodyVelocity&, double dt_s) {
  for (int i = 0; i < 2; ++i) {
    const double r = radius_m_[i];
    const double travel = r * wheels.step_mean_rad_s[i] * dt_s;
    double s = travel;
    if (travel != 0.0 && spec_.slip_variance_m2_per_m > 0) {
      const double speed = r * wheels.speed_rad_s[i];
      // step_mean = (before + after) / 2, so after - before = 2 (after - mean).
      const double accel = 2.0 * r * (wheels.speed_rad_s[i] - wheels.step_mean_rad_s[i]) / dt_s;
      s += std::sqrt(slip_variance_m2(travel, speed, accel)) * rng_.normal();
    }
    travel_m_[i] = s;
  }
  return {(travel_m_[0] + travel_m_[1]) / (2.0 * dt_s),
          (travel_m_[1] - travel_m_[0]) / (axle_m_ * dt_s)};
}

std::unique_ptr<WheelFloorContact> make_wheel_floor_contact(const RobotDescription& d, Rng rng) {
  if (d.friction.enabled)
    return std::make_unique<FrictionContact>(d.wheel_radius_m, d.axle_length_m, d.friction);
  if (!d.motion.enabled) return std::make_unique<RigidContact>();
  return std::make_unique<SlipContact>(d.wheel_radius_m, d.axle_length_m, d.motion, rng);
}

}  // namespace swarmmap::sim

#include "sim/friction_contact.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace swarmmap::sim {
namespace {
constexpr int kMaxIterations = 60;
constexpr double kTolerance = 1e-13;  // impulse change (N s) below which the solve stops
}  // namespace

FrictionParameters friction_parameters(const FrictionContactSpec& s, double r, double axle_m) {
  constexpr double pi = std::numbers::pi;
  FrictionParameters p;
  const double rb = s.body_cylinder_radius_m;
  const double rc = s.caster_radius_m;
  p.body_mass_kg = s.density_kg_m3 * pi * rb * rb * s.body_cylinder_height_m;
  p.wheel_mass_kg = s.density_kg_m3 * pi * r * r * s.wheel_width_m;
  p.caster_mass_kg = s.density_kg_m3 * 4.0 / 3.0 * pi * rc * rc * rc;
  const double casters = s.casters;
  p.total_mass_kg = p.body_mass_kg + 2.0 * p.wheel_mass_kg + casters * p.caster_mass_kg;
  // ODE's soft contact acts as a spring of stiffness ERP / (h CFM) per contact point, the same
  // for every point (one ContactProperties for all of them), and the hinges and ball joints are
  // a hundred times stiffer (WorldInfo CFM 1e-5 against softCFM 1e-3): the robot rests on its
  // contact points as one rigid body. With the centre of mass over their centroid (the .wbt is
  // symmetric) they sink equally and each carries the same share of the whole weight: a wheel
  // has wheel_contact_points of them (Webots' cylinder-plane collider: one per cap rim), a
  // caster ball one.
  const double points = 2.0 * s.wheel_contact_points + casters;
  const double per_point = p.total_mass_kg * s.gravity_m_s2 / points;
  p.wheel_load_n = per_point * s.wheel_contact_points;
  p.caster_load_n = casters > 0 ? per_point : 0.0;
  // A ball rolling with the body adds I / rc^2 = 2/5 m to the mass it moves.
  p.translation_mass_kg = p.total_mass_kg + casters * 0.4 * p.caster_mass_kg;
  const double b = axle_m / 2.0;
  const double w = s.wheel_width_m;
  const double wheel_about_diameter = p.wheel_mass_kg * (3.0 * r * r + w * w) / 12.0;
  p.yaw_inertia_kg_m2 =
      0.5 * p.body_mass_kg * rb * rb + 2.0 * (p.wheel_mass_kg * b * b + wheel_about_diameter) +
      casters * p.caster_mass_kg * (s.caster_offset_m * s.caster_offset_m + 0.4 * rc * rc);
  p.wheel_inertia_kg_m2 = 0.5 * p.wheel_mass_kg * r * r;
  p.traction_limit_n = s.coulomb_friction * p.wheel_load_n;
  return p;
}

FrictionContact::FrictionContact(double wheel_radius_m, double axle_m,
                                 const FrictionContactSpec& spec)
    : spec_(spec),
      p_(friction_parameters(spec, wheel_radius_m, axle_m)),
      r_(wheel_radius_m),
      half_axle_(axle_m / 2.0) {}

BodyTwist FrictionContact::twist(DiffDrive& wheels, const BodyVelocity& body, double dt_s) {
  const double inv_m = 1.0 / p_.translation_mass_kg;
  const double inv_i = 1.0 / p_.yaw_inertia_kg_m2;
  const double inv_iw = 1.0 / p_.wheel_inertia_kg_m2;
  const double b = half_axle_;
  // sign of the yaw term in each wheel's ground speed v - s b w_z: left +1, right -1.
  constexpr double side[2] = {1.0, -1.0};
  const double cos_yaw = std::cos(body.yaw_rad);
  const double sin_yaw = std::sin(body.yaw_rad);
  const double v0 = body.linear_m_s.x * cos_yaw + body.linear_m_s.y * sin_yaw;
  const double w0 = body.yaw_rate_rad_s;
  // Friction impulse bound along the rolling direction (N s). ODE bounds each contact's friction
  // by mu N along its two tangent directions separately (dContactApprox1's pyramid), and those
  // are the world's x and y (dPlaneSpace of the floor's normal): a force along the heading is
  // feasible up to mu N / max(|cos|, |sin|) of the heading, sqrt(2) mu N on a diagonal.
  const double pyramid =
      spec_.world_axis_pyramid ? 1.0 / std::max(std::abs(cos_yaw), std::abs(sin_yaw)) : 1.0;
  const double bound = p_.traction_limit_n * pyramid * dt_s;
  const double torque_bound = spec_.max_torque_nm * dt_s;
  const std::array<double, 2> target = wheels.speed_rad_s;

  // Per wheel: held at the target (motor within its torque) or driven at +-max torque.
  std::array<bool, 2> limited{false, false};
  std::array<double, 2> motor{0.0, 0.0};  // motor angular impulse when limited (N m s)
  std::array<double, 2> lambda{0.0, 0.0};
  double v = v0, w = w0;
  std::array<double, 2> om{};
  for (int pass = 0; pass < 3; ++pass) {
    // Free wheel speeds before friction: the target when held, else the torque-bound spin-up.
    std::array<double, 2> free{};
    for (int i = 0; i < 2; ++i) free[i] = limited[i] ? speed_[i] + motor[i] * inv_iw : target[i];
    // slip_i = r om_i - v + s_i b w; impulse lambda_i along J_i = [-1, s_i b, r (if free)].
    lambda = {0.0, 0.0};
    v = v0;
    w = w0;
    om = free;
    std::array<double, 2> k{};
    for (int i = 0; i < 2; ++i) k[i] = inv_m + b * b * inv_i + (limited[i] ? r_ * r_ * inv_iw : 0);
    for (int it = 0; it < kMaxIterations; ++it) {
      double change = 0.0;
      for (int i = 0; i < 2; ++i) {
        const double slip = r_ * om[i] - v + side[i] * b * w;
        const double old = lambda[i];
        lambda[i] = std::clamp(old - slip / k[i], -bound, bound);
        const double d = lambda[i] - old;
        v -= d * inv_m;
        w += side[i] * b * d * inv_i;
        if (limited[i]) om[i] += r_ * d * inv_iw;
        change = std::max(change, std::abs(d));
      }
      if (change < kTolerance) break;
    }
    // The torque a held wheel's motor needs: I (target - before) = tau dt + r lambda.
    bool again = false;
    for (int i = 0; i < 2; ++i) {
      if (limited[i]) continue;
      const double need = p_.wheel_inertia_kg_m2 * (target[i] - speed_[i]) - r_ * lambda[i];
      if (std::abs(need) > torque_bound) {
        limited[i] = true;
        motor[i] = std::copysign(torque_bound, need);
        again = true;
      }
    }
    if (!again) break;
  }
  for (int i = 0; i < 2; ++i) {
    speed_[i] = om[i];
    angle_[i] += om[i] * dt_s;  // semi-implicit, as ODE integrates positions
    wheels.speed_rad_s[i] = om[i];
    wheels.step_mean_rad_s[i] = om[i];
    wheels.angle_rad[i] = angle_[i];
    force_n_[i] = -lambda[i] / dt_s;
    slipping_[i] = std::abs(lambda[i]) >= bound * (1.0 - 1e-12);
    torque_limited_[i] = limited[i];
  }
  return {v, w};
}

}  // namespace swarmmap::sim

// FrictionContact: the wheel-floor contact as Webots' ODE world resolves it for the thesis's
// robot (issue 15 s. 4), one implicit step at a time:
// - each wheel touches the floor under its share of the weight N: Webots' cylinder-plane
//   collider makes two contact points per wheel (one per cap rim), a caster ball one, and all of
//   them have the same soft contact (softERP 0.2, softCFM 0.001), so with the centre of mass
//   over their centroid each of the six carries a sixth of the whole robot: a wheel a third;
// - Coulomb friction there, |F| <= mu N along the wheel's rolling direction (Webots'
//   ContactProperties default coulombFriction 1): the wheel's rim speed r w and the contact's
//   ground speed v -+ w_z b / 2 are equal while the force stays inside that bound (sticking) and
//   the wheel slips at the bound otherwise. The bound is ODE's friction pyramid, not a circle:
//   Webots sets dContactApprox1 and no fdir1 on every contact, so ODE bounds the friction by
//   mu N separately along dPlaneSpace's two tangents of the floor's normal, the world's x and
//   y axes (ode/src/joints/contact.cpp, odemath.cpp), and a force along the heading psi can
//   reach mu N / max(|cos psi|, |sin psi|): sqrt(2) mu N on a diagonal (world_axis_pyramid);
// - the motor is a velocity servo limited to max torque (Webots' RotationalMotor with velocity
//   control and acceleration -1: ODE's joint motor with target velocity and fmax = maxTorque);
// - the casters are free balls (no traction; they only carry their load) and the wheels do not
//   slide sideways (their lateral friction is not modelled: the body moves along its heading);
// - the body: forward speed and yaw rate driven by the two wheels' friction forces, mass and
//   yaw inertia from the parts' masses; it starts each step from the velocity Box2D left it
//   (walls and robots included), so a pinned robot spins its wheels at the friction bound.
// The step is the physics step, which for the thesis is ODE's: the .wbt's basicTimeStep, 32 ms
// (the -friction profiles run at it). The impulse bound mu N h per step is what makes a slow
// stop (v < a h) end within one step, as it does in Webots, and a fast one slide
// h sum_k max(v0 - k a h, 0) rather than the continuous v0^2 / (2 a).
// The step solves for the two friction impulses (a 2x2 box-constrained problem, projected
// Gauss-Seidel to convergence) with each wheel held at the servo's target, then checks the
// motor torque this needs; a wheel whose motor would exceed its torque is solved again at the
// torque bound. The encoders count the wheels' angles as this leaves them.
#pragma once

#include <array>

#include "core/robot_description.hpp"
#include "sim/wheel_floor_contact.hpp"

namespace swarmmap::sim {

/// The physical quantities FrictionContact derives from its spec (SI units).
struct FrictionParameters {
  double body_mass_kg = 0.0;    ///< the body cylinder (density x volume)
  double wheel_mass_kg = 0.0;   ///< one wheel cylinder
  double caster_mass_kg = 0.0;  ///< one caster ball
  double total_mass_kg = 0.0;
  double wheel_load_n = 0.0;         ///< normal load on one wheel
  double caster_load_n = 0.0;        ///< normal load on one caster
  double translation_mass_kg = 0.0;  ///< total mass plus the casters' rolling inertia
  double yaw_inertia_kg_m2 = 0.0;    ///< about the vertical through the centre
  double wheel_inertia_kg_m2 = 0.0;  ///< one wheel about its axle
  double traction_limit_n = 0.0;     ///< mu times the wheel load: the most one wheel can push
  /// The body's deceleration (m/s^2) when both wheels slide: 2 mu N_wheel / translation mass.
  double sliding_deceleration_m_s2() const { return 2.0 * traction_limit_n / translation_mass_kg; }
};

/// The parameters of a robot with wheel radius r_m and axle (wheel contact spread) axle_m.
FrictionParameters friction_parameters(const FrictionContactSpec& spec, double wheel_radius_m,
                                       double axle_m);

class FrictionContact final : public WheelFloorContact {
 public:
  FrictionContact(double wheel_radius_m, double axle_m, const FrictionContactSpec& spec);
  /// `wheels` after DiffDrive::advance holds the servo's target speeds; afterwards it holds the
  /// wheels' real speeds and angles.
  BodyTwist twist(DiffDrive& wheels, const BodyVelocity& body, double dt_s) override;

  const FrictionParameters& parameters() const { return p_; }
  /// Friction force (N, + pushes the body forward) on [left, right] over the last step.
  const std::array<double, 2>& last_force_n() const { return force_n_; }
  /// Whether each wheel slipped (its friction at the bound) over the last step.
  const std::array<bool, 2>& last_slipping() const { return slipping_; }
  /// Whether each wheel's motor was at its torque bound over the last step.
  const std::array<bool, 2>& last_torque_limited() const { return torque_limited_; }

 private:
  FrictionContactSpec spec_;
  FrictionParameters p_;
  double r_;
  double half_axle_;
  std::array<double, 2> speed_{0.0, 0.0};  ///< the wheels' real speeds (rad/s)
  std::array<double, 2> angle_{0.0, 0.0};  ///< the wheels' real angles (rad)
  std::array<double, 2> force_n_{0.0, 0.0};
  std::array<bool, 2> slipping_{false, false};
  std::array<bool, 2> torque_limited_{false, false};
};

}  // namespace swarmmap::sim

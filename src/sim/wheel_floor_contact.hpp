// The wheel-floor contact: how far the body moves when the wheels turn. This is the seam a
// physical contact model (friction-limited traction, motor torque limits, issue 15 s. 4)
// replaces: the motor side (DiffDrive::advance: wheel speeds and angles, what the encoders
// count) runs first, then a contact model turns the wheels' turning of the step into the body's
// twist, which Box2D applies against the static geometry. A blocked body therefore stops while
// its wheels, and encoders, keep turning, with any contact model.
//
// Two models:
// - RigidContact: the body moves exactly r times the wheel angle (Siegwart & Nourbakhsh s. 3.2:
//   v = r (wl + wr) / 2, w = r (wr - wl) / axle). The thesis's Webots world; bit-identical to
//   the simulator before this seam existed.
// - SlipContact: Borenstein & Feng's (1996, "Measurement and correction of systematic odometry
//   errors in mobile robots", IEEE T-RA 12(6)) two systematic errors, Ed = D_R / D_L and a true
//   axle that is not the believed one (Eb), and a random slip on each wheel's ground travel
//   whose variance is proportional to the distance rolled (the odometry error model of
//   Siegwart & Nourbakhsh s. 5.2.4, Chong & Kleeman 1997), scaled up with wheel speed and
//   acceleration.
// - FrictionContact (sim/friction_contact.hpp): Coulomb friction under each wheel's load, the
//   motor a torque-limited velocity servo, the body's mass and yaw inertia (issue 15 s. 4).
#pragma once

#include <array>
#include <memory>

#include "core/rng.hpp"
#include "core/robot_description.hpp"
#include "core/vec2.hpp"
#include "sim/diff_drive.hpp"

namespace swarmmap::sim {

/// The body's motion over one step, in the body frame: forward speed (m/s), yaw rate (rad/s).
struct BodyTwist {
  double linear_m_s = 0.0;
  double angular_rad_s = 0.0;
};

/// The body's motion as the last physics step left it (contacts included): what a friction
/// model compares the wheels' rim speeds with. World frame (no trigonometry paid for models
/// that do not look); forward speed = linear . (cos yaw, sin yaw).
struct BodyVelocity {
  Vec2 linear_m_s;  ///< world frame (m/s)
  double yaw_rad = 0.0;
  double yaw_rate_rad_s = 0.0;
};

class WheelFloorContact {
 public:
  virtual ~WheelFloorContact() = default;
  /// The twist the floor gives the body for the wheels' step (`wheels` after DiffDrive::advance
  /// over dt_s; `body` as the previous step left it). A model may also change the wheels' speeds
  /// and angles of the step (a wheel that spins up or locks under its load): the encoders count
  /// whatever `wheels` holds afterwards. Called once per step; no allocation.
  virtual BodyTwist twist(DiffDrive& wheels, const BodyVelocity& body, double dt_s) = 0;
};

class RigidContact final : public WheelFloorContact {
 public:
  BodyTwist twist(DiffDrive& wheels, const BodyVelocity& body, double dt_s) override;
};

class SlipContact final : public WheelFloorContact {
 public:
  /// wheel_radius_m and axle_m: the profile's nominal values; spec: the errors; rng: the
  /// robot's own slip stream (one draw per wheel per step that the wheel moves).
  SlipContact(double wheel_radius_m, double axle_m, const MotionModelSpec& spec, Rng rng);
  BodyTwist twist(DiffDrive& wheels, const BodyVelocity& body, double dt_s) override;

  /// True rolling radii [left, right] (m): mean = nominal, right / left = Ed.
  double radius_m(int wheel) const { return radius_m_[wheel]; }
  double true_axle_m() const { return axle_m_; }
  /// Slip variance (m^2) of one wheel's ground travel `travel_m` rolled at wheel ground speed
  /// v and acceleration a (m/s, m/s^2): k0 |travel| (1 + |v| / v_s + |a| / a_s).
  double slip_variance_m2(double travel_m, double speed_m_s, double accel_m_s2) const;
  /// The ground travel [left, right] of the last step (m), slip included.
  const std::array<double, 2>& last_travel_m() const { return travel_m_; }

 private:
  MotionModelSpec spec_;
  std::array<double, 2> radius_m_;
  double axle_m_;
  Rng rng_;
  std::array<double, 2> travel_m_{0.0, 0.0};
};

/// The contact model a robot description asks for: FrictionContact (sim/friction_contact.hpp)
/// when description.friction is enabled, SlipContact when description.motion is enabled, else
/// RigidContact. `rng`: the robot's slip stream.
std::unique_ptr<WheelFloorContact> make_wheel_floor_contact(const RobotDescription& description,
                                                            Rng rng);

}  // namespace swarmmap::sim

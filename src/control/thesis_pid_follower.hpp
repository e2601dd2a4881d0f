// The thesis's route follower (FACTS.md section 3, "Following a route"): a PID on the heading
// error toward the current waypoint; turn in place while |error| >= 0.03 rad, otherwise drive
// with a wheel speed equal to the distance to the waypoint in cells (capped at 4 rad/s) plus
// the PID correction; the next waypoint is taken within 0.2 cell (2 cm).
// The gains and speeds are the thesis's in wheel rad/s for the thesis robot; on another drive
// they are rescaled so that the body does what the thesis robot's did (docs/control.md,
// "thesis_pid on another robot").
#pragma once

#include "control/path_follower.hpp"

namespace swarmmap::control {

struct ThesisPidParams {
  double kp = 15.0, ki = 0.1, kd = 2.0;  ///< thesis gains (on heading error, rad)
  double turn_threshold_rad = 0.03;      ///< turn in place above this error
  double waypoint_tolerance_m = 0.02;    ///< 0.2 cell of 0.1 m
  double cell_size_m = 0.1;              ///< speed = distance in cells (rad/s)
  double speed_per_cell_rad_s = 1.0;     ///< wheel rad/s per cell of distance (thesis: 1)
  double max_drive_speed_rad_s = 4.0;    ///< cap on the drive wheel speed
  double max_turn_speed_rad_s = 4.0;     ///< cap on each wheel while turning
  double integral_limit = 1.0;           ///< |integral of error| bound (rad s): anti-windup
  /// The drive the gains and speeds above were written for: the thesis robot's wheel radius
  /// and the axle its controllers use (odometry_axle_m of profiles/thesis-webots.yaml).
  double reference_wheel_radius_m = 0.035;
  double reference_axle_m = 0.1497;
};

/// The thesis parameters rescaled to `drive` (identity on the reference drive):
///  - forward speeds (speed_per_cell_rad_s and the drive cap) x r_ref / r, so that the body moves
///    at the same m/s as the thesis robot;
///  - the PID gains and the turning cap x (r_ref / L_ref) / (r / L), so that a heading error
///    gives the same yaw rate (rad/s of body per rad of error) as on the thesis robot.
/// The drive's max_wheel_speed_rad_s stays a ceiling on every wheel command (and a profile too
/// slow for the thesis's speeds saturates, keeping the turn direction). Error unless
/// drive.wheel_radius_m and drive.axle_m are positive.
ThesisPidParams scaled_to_drive(const ThesisPidParams& thesis, const DriveLimits& drive);

class ThesisPidFollower final : public PathFollower {
 public:
  /// params are the thesis's (for its reference drive); they are rescaled to drive.
  ThesisPidFollower(DriveLimits drive, ThesisPidParams params = {});
  /// The parameters in use (after rescaling).
  const ThesisPidParams& params() const { return p_; }
  std::string name() const override { return "thesis_pid"; }

 protected:
  WheelCommand control(const FollowInput& in, bool& reached) override;
  void on_route_set() override;

 private:
  DriveLimits drive_;
  ThesisPidParams p_;
  double integral_ = 0.0;
  double prev_error_ = 0.0;
  bool have_prev_ = false;
};

}  // namespace swarmmap::control

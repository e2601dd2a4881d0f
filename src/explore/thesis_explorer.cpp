#include "explore/thesis_explorer.hpp"

#include <algorithm>
#include <cmath>

#include "core/angle.hpp"
#include "core/error.hpp"

namespace swarmmap::explore {

namespace {
TurnGains gains_of(const ThesisExplorerConfig& c) {
  return {c.turn_kp, c.turn_ki, c.turn_kd, c.turn_clamp_rad_s, c.turn_tolerance_rad};
}
double axle_of(const RobotDescription& d) {
  return d.odometry_axle_m > 0 ? d.odometry_axle_m : d.axle_length_m;
}
}  // namespace

ThesisExplorer::ThesisExplorer(const RobotDescription& description, ThesisExplorerConfig config,
                               Rng rng)
    : config_(config),
      rng_(rng),
      turn_(gains_of(config), axle_of(description), description.wheel_radius_m) {
  validate(config_);
  if (description.distance_sensors.size() < 6)
    throw Error("thesis explorer: robot '" + description.name + "' has " +
                std::to_string(description.distance_sensors.size()) +
                " distance sensors; ds_0..ds_5 are needed");
  for (int k = 0; k < 6; ++k) models_.emplace_back(description.distance_sensors[k]);
}

RingReadingsCm ThesisExplorer::readings_cm(const SensorFrame& frame) const {
  RingReadingsCm d{};
  for (int k = 0; k < 6; ++k) {
    // A missing or non-finite value reads as the far end of the table (nothing seen).
    const double v = k < static_cast<int>(frame.distance_values.size())
                         ? frame.distance_values[k]
                         : std::numeric_limits<double>::quiet_NaN();
    const double m = std::isfinite(v) ? models_[k].distance_m(v) : models_[k].max_range_m();
    d[k] = 100.0 * m + config_.ring_radius_cm;
  }
  return d;
}

void ThesisExplorer::begin_turn(int steps_45) {
  target_k_ = ((target_k_ + steps_45) % 8 + 8) % 8;
  turn_.start(deg2rad(45.0 * target_k_));
  phase_ = ExplorerPhase::Turning;
}

WheelCommand ThesisExplorer::drive(const RingReadingsCm& d, const SensorFrame& frame) {
  const bool brake = emergency_brake(d, config_);
  if (brake || !keep_driving(d, config_) || dead_end_stop(d, config_)) {
    braked_ = brake;
    last_.emergency_brake = brake;
    phase_ = ExplorerPhase::Stopping;
    stop_steps_ = 0;
    prev_wheels_ = frame.wheel_angle_rad;
    return {};
  }
  const double w = config_.base_wheel_speed_rad_s * ramp_c_;
  ramp_c_ = std::min(1.0, ramp_c_ + config_.ramp_step);
  last_.driving = true;
  return {w, w};
}

WheelCommand ThesisExplorer::step(const SensorFrame& frame, double heading_rad) {
  last_ = ExplorerStep{};
  const RingReadingsCm d = readings_cm(frame);
  if (!started_) {
    // Snap the starting heading to the 45 deg lattice the explorer keeps its headings on.
    started_ = true;
    target_k_ = ((static_cast<int>(std::lround(heading_rad / deg2rad(45.0))) % 8) + 8) % 8;
    scan_turns_left_ = config_.start_scan_turns;
    if (scan_turns_left_ > 0) {
      --scan_turns_left_;
      begin_turn(+1);
      phase_ = ExplorerPhase::StartScan;
    } else {
      turn_.start(deg2rad(45.0 * target_k_));
      phase_ = ExplorerPhase::Turning;
    }
  }
  WheelCommand cmd{};
  switch (phase_) {
    case ExplorerPhase::StartScan:
    case ExplorerPhase::Turning:
      cmd = turn_.step(heading_rad);
      if (turn_.done()) {
        if (phase_ == ExplorerPhase::StartScan && scan_turns_left_ > 0) {
          --scan_turns_left_;
          begin_turn(+1);
          phase_ = ExplorerPhase::StartScan;
          cmd = turn_.step(heading_rad);
        } else {
          phase_ = ExplorerPhase::Driving;
          ramp_c_ = config_.ramp_start;
          cmd = drive(d, frame);
        }
      }
      break;
    case ExplorerPhase::Driving:
      cmd = drive(d, frame);
      break;
    case ExplorerPhase::Stopping: {
      const double dl = std::abs(frame.wheel_angle_rad[0] - prev_wheels_[0]);
      const double dr = std::abs(frame.wheel_angle_rad[1] - prev_wheels_[1]);
      prev_wheels_ = frame.wheel_angle_rad;
      ++stop_steps_;
      const bool still =
          dl < config_.stopped_wheel_delta_rad && dr < config_.stopped_wheel_delta_rad;
      if (still || stop_steps_ >= config_.stop_max_steps) {
        ++nodes_;
        last_.node = true;
        const TurnDecision t = config_.prototype == ThesisPrototype::Two
                                   ? decide_turn_prototype2(d, braked_, config_, rng_)
                                   : decide_turn_prototype1(d, config_, rng_);
        last_.decision = t;
        begin_turn(t.steps_45);
        cmd = turn_.step(heading_rad);
      }
      break;
    }
  }
  last_.phase = phase_;
  return cmd;
}

const char* to_string(ExplorerPhase p) {
  switch (p) {
    case ExplorerPhase::StartScan:
      return "start_scan";
    case ExplorerPhase::Driving:
      return "driving";
    case ExplorerPhase::Stopping:
      return "stopping";
    case ExplorerPhase::Turning:
      return "turning";
  }
  return "?";
}

ExplorerOutput ThesisExplorer::explore(const ExplorerInput& in) {
  ExplorerOutput out;
  out.command = step(in.frame, in.heading_rad);
  out.emergency_brake = last_.emergency_brake;
  if (last_.node) {
    out.segment_end = true;
    out.thesis_node =
        ThesisNode{nodes_, last_.decision ? last_.decision->steps_45 : 0,
                   last_.decision ? to_string(last_.decision->reason) : "", readings_cm(in.frame)};
  }
  // Straight motion: commanded driving, or coasting to a stop after it.
  out.straight = last_.driving || last_.phase == ExplorerPhase::Stopping;
  return out;
}

}  // namespace swarmmap::explore

#include "estimation/thesis_dead_reckoning.hpp"

#include <cmath>

#include "core/error.hpp"

namespace swarmmap::estimation {

ThesisDeadReckoning::ThesisDeadReckoning(double wheel_radius_m, DeadReckoningMode mode)
    : r_(wheel_radius_m), mode_(mode) {
  if (!(r_ > 0)) throw Error("dead reckoning: wheel radius must be > 0 m");
}

void ThesisDeadReckoning::reset(Vec2 position, const std::array<double, 2>& wheel_angle_rad,
                                double heading_rad) {
  position_ = position;
  heading_ = heading_rad;
  last_ = segment_start_ = wheel_angle_rad;
  heading_sum_ = {};
  since_node_m_ = distance_m_ = 0.0;
  direction_valid_ = false;
}

void ThesisDeadReckoning::observe(const std::array<double, 2>& wheel_angle_rad, double heading_rad,
                                  bool driving) {
  heading_ = heading_rad;
  if (mode_ == DeadReckoningMode::Continuous) {
    // Equation (13) with both wheels averaged, then (15)-(16) with this step's heading.
    const double d = r_ * 0.5 * ((wheel_angle_rad[0] - last_[0]) + (wheel_angle_rad[1] - last_[1]));
    position_ += Vec2::from_angle(heading_rad) * d;
    since_node_m_ += std::abs(d);
    distance_m_ += std::abs(d);
  } else {
    if (driving) heading_sum_ += Vec2::from_angle(heading_rad);
    // phi is the sum's angle, or this heading while the sum is zero.
    if (driving || !(heading_sum_.squared_norm() > 0)) direction_valid_ = false;
  }
  last_ = wheel_angle_rad;
}

Vec2 ThesisDeadReckoning::segment_direction() const {
  if (!direction_valid_) {
    const double phi = heading_sum_.squared_norm() > 0 ? heading_sum_.angle() : heading_;
    direction_ = Vec2::from_angle(phi);
    direction_valid_ = true;
  }
  return direction_;
}

Pose2 ThesisDeadReckoning::pose() const {
  if (mode_ == DeadReckoningMode::Continuous) return {position_, heading_};
  const double d = r_ * 0.5 * ((last_[0] - segment_start_[0]) + (last_[1] - segment_start_[1]));
  return {position_ + segment_direction() * d, heading_};
}

double ThesisDeadReckoning::end_segment() {
  if (mode_ == DeadReckoningMode::Continuous) {
    const double d = since_node_m_;
    since_node_m_ = 0.0;
    return d;
  }
  const double d = r_ * 0.5 * ((last_[0] - segment_start_[0]) + (last_[1] - segment_start_[1]));
  // Direction of the segment: the compass while driving (circular mean); a segment with no
  // driving sample (a stop right after a turn) uses the current heading.
  const double phi = heading_sum_.squared_norm() > 0 ? heading_sum_.angle() : heading_;
  position_ += Vec2::from_angle(phi) * d;
  distance_m_ += std::abs(d);
  segment_start_ = last_;
  heading_sum_ = {};
  direction_valid_ = false;
  return d;
}

}  // namespace swarmmap::estimation

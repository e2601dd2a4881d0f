// The thesis's position estimate (chapter 9.1.1, equations 13-16): the robot only drives straight,
// so a segment's length is D = dTheta * r from the wheel angles (both wheels averaged), its
// direction phi comes from the compass, and x += D cos phi, y += D sin phi. The text applies it
// per segment, from one stop (node) to the next; `Continuous` applies the same equations at every
// step with the compass heading of that step, which is what a per-step controller loop does.
// The estimate starts at (0, 0) (the thesis's frame); the evaluator adds the start offset.
// Units: m, rad.
#pragma once

#include <array>

#include "core/pose2.hpp"

namespace swarmmap::estimation {

enum class DeadReckoningMode {
  Segment,    ///< update at each node with the circular mean of the compass while driving
  Continuous  ///< update every step with that step's compass heading
};

class ThesisDeadReckoning {
 public:
  /// An Error unless the wheel radius is > 0.
  ThesisDeadReckoning(double wheel_radius_m, DeadReckoningMode mode);

  /// Starts at `position` with the current wheel angles and compass heading (rad).
  void reset(Vec2 position, const std::array<double, 2>& wheel_angle_rad, double heading_rad);
  /// One control step: the wheel angles and compass heading now; `driving` marks straight-line
  /// motion (only those headings enter a segment's direction).
  void observe(const std::array<double, 2>& wheel_angle_rad, double heading_rad, bool driving);
  /// A node: closes the segment (Segment mode applies D and phi here). Returns the segment
  /// length D (m) in Segment mode, the distance since the previous node in Continuous mode.
  double end_segment();

  /// The estimate: yaw from the newest compass reading; position from the closed segments plus,
  /// in Segment mode, the segment in progress (its D and mean heading so far), so that obstacle
  /// points taken while driving sit where the robot is.
  Pose2 pose() const;
  /// Position at the last node (Segment mode) or now (Continuous), m.
  Vec2 committed_position() const { return position_; }
  DeadReckoningMode mode() const { return mode_; }
  /// Sum of |D| over all segments / steps (m).
  double distance_m() const { return distance_m_; }

 private:
  double r_;
  DeadReckoningMode mode_;
  Vec2 position_;
  double heading_ = 0.0;
  std::array<double, 2> last_{0.0, 0.0};           // previous step (Continuous)
  std::array<double, 2> segment_start_{0.0, 0.0};  // wheel angles at the last node (Segment)
  Vec2 heading_sum_;                               // sum of compass unit vectors while driving
  double since_node_m_ = 0.0;
  double distance_m_ = 0.0;
  // The segment's direction (cos phi, sin phi) as pose() last computed it: pose() is read
  // several times a step, and while turning on the spot phi does not change for thousands of
  // steps (an atan2 and a sincos each time otherwise). Dropped whenever phi's inputs change.
  Vec2 segment_direction() const;
  mutable Vec2 direction_;
  mutable bool direction_valid_ = false;
};

}  // namespace swarmmap::estimation

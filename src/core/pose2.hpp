// A planar pose: position in metres, yaw in rad counter-clockwise from +x (REP-103).
#pragma once

#include "core/angle.hpp"
#include "core/vec2.hpp"

namespace swarmmap {

struct Pose2 {
  Vec2 position;     ///< m
  double yaw = 0.0;  ///< rad, counter-clockwise from world +x

  constexpr Pose2() = default;
  constexpr Pose2(double x, double y, double yaw_) : position(x, y), yaw(yaw_) {}
  constexpr Pose2(Vec2 p, double yaw_) : position(p), yaw(yaw_) {}

  double x() const { return position.x; }
  double y() const { return position.y; }

  /// A point given in this pose's frame, expressed in the parent frame.
  Vec2 transform(Vec2 local) const { return position + local.rotated(yaw); }
  /// A point given in the parent frame, expressed in this pose's frame.
  Vec2 inverse_transform(Vec2 world) const { return (world - position).rotated(-yaw); }
  /// Composition: this * other (other given in this frame).
  Pose2 compose(const Pose2& other) const {
    return {transform(other.position), wrap_angle(yaw + other.yaw)};
  }
  Pose2 inverse() const { return {(-position).rotated(-yaw), wrap_angle(-yaw)}; }
  /// Unit vector of the heading.
  Vec2 heading() const { return Vec2::from_angle(yaw); }
  constexpr bool operator==(const Pose2&) const = default;
};

}  // namespace swarmmap

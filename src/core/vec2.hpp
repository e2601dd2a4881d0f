// 2D vectors in metres (or any length unit the caller states). REP-103 axes: x east, y north.
#pragma once

#include <cmath>

namespace swarmmap {

struct Vec2 {
  double x = 0.0;
  double y = 0.0;

  constexpr Vec2() = default;
  constexpr Vec2(double x_, double y_) : x(x_), y(y_) {}

  constexpr Vec2 operator+(Vec2 o) const { return {x + o.x, y + o.y}; }
  constexpr Vec2 operator-(Vec2 o) const { return {x - o.x, y - o.y}; }
  constexpr Vec2 operator-() const { return {-x, -y}; }
  constexpr Vec2 operator*(double s) const { return {x * s, y * s}; }
  constexpr Vec2 operator/(double s) const { return {x / s, y / s}; }
  constexpr Vec2& operator+=(Vec2 o) {
    x += o.x;
    y += o.y;
    return *this;
  }
  constexpr Vec2& operator-=(Vec2 o) {
    x -= o.x;
    y -= o.y;
    return *this;
  }
  constexpr Vec2& operator*=(double s) {
    x *= s;
    y *= s;
    return *this;
  }
  constexpr bool operator==(const Vec2&) const = default;

  constexpr double dot(Vec2 o) const { return x * o.x + y * o.y; }
  /// z component of the 3D cross product (positive when o is counter-clockwise of this).
  constexpr double cross(Vec2 o) const { return x * o.y - y * o.x; }
  constexpr double squared_norm() const { return x * x + y * y; }
  double norm() const { return std::hypot(x, y); }
  /// Angle of the vector from +x, counter-clockwise, in rad, in (-pi, pi].
  double angle() const { return std::atan2(y, x); }
  Vec2 normalized() const {
    const double n = norm();
    return n > 0 ? Vec2{x / n, y / n} : Vec2{};
  }
  /// Rotated counter-clockwise by a (rad).
  Vec2 rotated(double a) const {
    const double c = std::cos(a), s = std::sin(a);
    return {c * x - s * y, s * x + c * y};
  }
  /// Perpendicular, rotated +90 degrees.
  constexpr Vec2 perp() const { return {-y, x}; }

  static Vec2 from_angle(double a) { return {std::cos(a), std::sin(a)}; }
};

constexpr Vec2 operator*(double s, Vec2 v) {
  return v * s;
}
inline double distance(Vec2 a, Vec2 b) {
  return (a - b).norm();
}

}  // namespace swarmmap

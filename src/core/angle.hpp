// Angle helpers; every angle is in radians.
#pragma once

#include <cmath>
#include <numbers>

namespace swarmmap {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kTwoPi = 2.0 * std::numbers::pi;

constexpr double deg2rad(double deg) {
  return deg * kPi / 180.0;
}
constexpr double rad2deg(double rad) {
  return rad * 180.0 / kPi;
}

/// Wraps an angle (rad) into (-pi, pi].
inline double wrap_angle(double a) {
  // Inside (-pi, pi] std::remainder returns its argument exactly (the quotient rounds to 0;
  // at pi it is exactly 0.5 and rounds to even, 0), so most calls skip the libm call (it was
  // 2 % of a thesis study). NaN fails the test and goes through remainder as before.
  if (a > -kPi && a <= kPi) return a;
  a = std::remainder(a, kTwoPi);  // in [-pi, pi]
  return a <= -kPi ? a + kTwoPi : a;
}

/// Smallest signed difference a - b (rad), in (-pi, pi].
inline double angle_diff(double a, double b) {
  return wrap_angle(a - b);
}

}  // namespace swarmmap

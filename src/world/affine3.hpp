// A 3D affine transform (linear part times a point, plus a translation), as the nesting of Webots
// Transform/Solid/Pose nodes composes them: parent * T(translation) * R(axis, angle) * S(scale).
// Units: m and rad.
#pragma once

#include <array>
#include <cmath>

namespace swarmmap::world {

struct Vec3 {
  double x = 0, y = 0, z = 0;
  Vec3 operator+(Vec3 o) const { return {x + o.x, y + o.y, z + o.z}; }
  Vec3 operator-(Vec3 o) const { return {x - o.x, y - o.y, z - o.z}; }
  Vec3 operator*(double s) const { return {x * s, y * s, z * s}; }
  double dot(Vec3 o) const { return x * o.x + y * o.y + z * o.z; }
  Vec3 cross(Vec3 o) const { return {y * o.z - z * o.y, z * o.x - x * o.z, x * o.y - y * o.x}; }
  double norm() const { return std::sqrt(dot(*this)); }
};

struct Affine3 {
  std::array<std::array<double, 3>, 3> m{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
  Vec3 t;

  Vec3 apply(Vec3 p) const { return linear(p) + t; }
  Vec3 linear(Vec3 v) const {
    return {m[0][0] * v.x + m[0][1] * v.y + m[0][2] * v.z,
            m[1][0] * v.x + m[1][1] * v.y + m[1][2] * v.z,
            m[2][0] * v.x + m[2][1] * v.y + m[2][2] * v.z};
  }
  /// Column i: the image of local axis i.
  Vec3 column(int i) const { return {m[0][i], m[1][i], m[2][i]}; }
  Affine3 operator*(const Affine3& o) const {
    Affine3 r;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        r.m[i][j] = m[i][0] * o.m[0][j] + m[i][1] * o.m[1][j] + m[i][2] * o.m[2][j];
    r.t = apply(o.t);
    return r;
  }

  static Affine3 translation(Vec3 p) {
    Affine3 a;
    a.t = p;
    return a;
  }
  /// Rotation of angle (rad) about a unit axis (Rodrigues' formula).
  static Affine3 rotation(Vec3 axis, double angle) {
    const double c = std::cos(angle), s = std::sin(angle), k = 1 - c;
    const double x = axis.x, y = axis.y, z = axis.z;
    Affine3 a;
    a.m = {{{c + x * x * k, x * y * k - z * s, x * z * k + y * s},
            {y * x * k + z * s, c + y * y * k, y * z * k - x * s},
            {z * x * k - y * s, z * y * k + x * s, c + z * z * k}}};
    return a;
  }
  static Affine3 scale(Vec3 s) {
    Affine3 a;
    a.m = {{{s.x, 0, 0}, {0, s.y, 0}, {0, 0, s.z}}};
    return a;
  }
};

}  // namespace swarmmap::world

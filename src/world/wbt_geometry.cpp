#include "world/wbt_geometry.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "world/polygon_ops.hpp"

namespace swarmmap::world::wbt {
namespace {

constexpr double kVerticalTol = 1e-6;  // |xy| of a unit up axis below this is vertical

bool vertical(Vec3 axis) {
  return std::hypot(axis.x, axis.y) <= kVerticalTol * axis.norm();
}
Vec2 xy(Vec3 v) {
  return {v.x, v.y};
}

Footprint hull_footprint(const std::vector<Vec3>& pts, int line) {
  Footprint f;
  f.kind = Footprint::Kind::Polygon;
  f.line = line;
  std::vector<Vec2> p2;
  f.top_z = -1e300;
  f.bottom_z = 1e300;
  for (const auto& p : pts) {
    p2.push_back(xy(p));
    f.top_z = std::max(f.top_z, p.z);
    f.bottom_z = std::min(f.bottom_z, p.z);
  }
  f.polygon.vertices = convex_hull(p2);
  f.polygon.source_line = line;
  return f;
}

void box_footprint(const Node& g, const Affine3& A, const Conventions& conv,
                   std::vector<Footprint>& out, std::vector<std::string>& warnings) {
  const Vec3 s = vec3(g, "size", {2, 2, 2}, conv.path);  // Webots Box default size 2 2 2
  if (s.x <= 0 || s.y <= 0 || s.z <= 0) {
    warnings.push_back(warning_at(conv, g.line, "Box with a non-positive size skipped"));
    return;
  }
  std::vector<Vec3> corners;
  for (int i = 0; i < 8; ++i)
    corners.push_back(A.apply(
        {(i & 1 ? 0.5 : -0.5) * s.x, (i & 2 ? 0.5 : -0.5) * s.y, (i & 4 ? 0.5 : -0.5) * s.z}));
  // The local axis that stays vertical decides which two sides lie on the floor.
  int up = -1;
  for (int k = 0; k < 3; ++k)
    if (vertical(A.column(k))) up = k;
  if (up < 0) {
    warnings.push_back(warning_at(conv, g.line,
                                  "Box is tilted (no vertical axis): footprint is "
                                  "the convex hull of its projection"));
    out.push_back(hull_footprint(corners, g.line));
    return;
  }
  const int a = up == 0 ? 1 : 0, b = up == 2 ? 1 : 2;
  const double sz[3] = {s.x, s.y, s.z};
  Footprint f;
  f.kind = Footprint::Kind::Box;
  f.line = g.line;
  const Vec2 ca = xy(A.column(a)), cb = xy(A.column(b));
  f.box.center = xy(A.t);
  f.box.yaw = ca.angle();
  f.box.length = ca.norm() * sz[a];
  f.box.thickness = cb.norm() * sz[b];
  f.box.source_line = g.line;
  const double half_h = std::abs(A.column(up).z) * sz[up] / 2;
  f.top_z = A.t.z + half_h;
  f.bottom_z = A.t.z - half_h;
  out.push_back(f);
}

// Cylinder and Capsule: axis along the local up axis of the file's era.
void round_footprint(const Node& g, const Affine3& A, const Conventions& conv,
                     std::vector<Footprint>& out, std::vector<std::string>& warnings) {
  const bool sphere = g.type == "Sphere";
  const double r = number(g, "radius", 1.0, conv.path);  // Webots default radius 1 m
  const double h = sphere ? 0.0 : number(g, "height", 2.0, conv.path);
  if (r <= 0 || h < 0) {
    warnings.push_back(warning_at(conv, g.line, g.type + " with a non-positive size skipped"));
    return;
  }
  const int up = conv.up_axis();
  const int a = 0, b = up == 1 ? 2 : 1;  // the two horizontal local axes
  const Vec3 axis = A.column(up);
  const bool upright = vertical(axis);
  const double ra = std::hypot(A.column(a).x, A.column(a).y),
               rb = std::hypot(A.column(b).x, A.column(b).y);
  if (sphere || (upright && std::abs(ra - rb) <= 1e-9 * std::max(ra, rb))) {
    // A sphere under non-uniform scale is an ellipsoid: accept only uniform horizontal scale.
    const double rs = sphere ? std::max(ra, rb) : ra;
    Footprint f;
    f.kind = Footprint::Kind::Disc;
    f.line = g.line;
    f.disc.center = xy(A.t);
    f.disc.radius = r * rs;
    f.disc.source_line = g.line;
    const double cap = g.type == "Capsule" ? r : 0.0;
    const double half_h =
        sphere ? r * std::abs(A.column(up).norm()) : (std::abs(axis.z) * (h / 2 + cap));
    f.top_z = A.t.z + half_h;
    f.bottom_z = A.t.z - half_h;
    if (sphere && std::abs(ra - rb) > 1e-9 * std::max(ra, rb))
      warnings.push_back(warning_at(conv, g.line,
                                    "Sphere under non-uniform scale: footprint is "
                                    "the disc of its largest radius"));
    out.push_back(f);
    return;
  }
  warnings.push_back(warning_at(conv, g.line,
                                g.type + " axis is not vertical: footprint is the "
                                         "convex hull of its projection"));
  std::vector<Vec3> rim;
  const double ext = h / 2 + (g.type == "Capsule" ? r : 0.0);
  for (int i = 0; i < 32; ++i) {
    const double t = 2 * kPi * i / 32;
    for (double e : {-ext, ext}) {
      double loc[3] = {0, 0, 0};
      loc[a] = r * std::cos(t);
      loc[b] = r * std::sin(t);
      loc[up] = e;
      rim.push_back(A.apply({loc[0], loc[1], loc[2]}));
    }
  }
  out.push_back(hull_footprint(rim, g.line));
}

}  // namespace

std::string warning_at(const Conventions& conv, int line, const std::string& text) {
  return fmt::format("{}:{}: {}", conv.path, line, text);
}

void collect_bounding(const Node& n, const Affine3& A, const Conventions& conv,
                      std::vector<Footprint>& out, std::vector<std::string>& warnings) {
  const std::string& t = n.type;
  if (t == "Box") return box_footprint(n, A, conv, out, warnings);
  if (t == "Cylinder" || t == "Capsule" || t == "Sphere")
    return round_footprint(n, A, conv, out, warnings);
  if (t == "Shape") {
    if (const Node* g = child(n, "geometry")) collect_bounding(*g, A, conv, out, warnings);
    return;
  }
  if (t == "Transform" || t == "Pose") {
    const Affine3 B = A * local_transform(n, conv.path);
    for (const Node* c : children(n, "children")) collect_bounding(*c, B, conv, out, warnings);
    return;
  }
  if (t == "Group") {
    for (const Node* c : children(n, "children")) collect_bounding(*c, A, conv, out, warnings);
    return;
  }
  if (t == "Plane") return;  // no thickness: a floor or a marker, never an obstacle
  warnings.push_back(warning_at(conv, n.line,
                                fmt::format("bounding geometry {} is not supported "
                                            "(only Box, Cylinder, Sphere, Capsule): skipped",
                                            describe(n))));
}

}  // namespace swarmmap::world::wbt

#include "world/wbt_robot.hpp"

#include <fmt/format.h>

#include <cmath>
#include <set>

#include "core/error.hpp"
#include "core/text.hpp"
#include "world/wbt_geometry.hpp"

namespace swarmmap::world {
namespace {

using wbt::Node;

// Parts of a robot that do not change its 2D description: skipped silently.
const std::set<std::string> kIgnored{"Shape",   "CadShape",  "Receiver", "Emitter",
                                     "Speaker", "LED",       "Display",  "Pen",
                                     "Physics", "Connector", "Charger"};

struct Wheel {
  Vec3 anchor;  // world
  Vec3 axis;    // world, unit
  double radius = 0.0;
  double max_velocity = 10.0;  // RotationalMotor default (rad/s)
  double sensor_noise = 0.0, sensor_resolution = -1.0;
  int line = 0;
};

struct DeviceAt {
  const Node* node;
  Affine3 world;
};

struct Collector {
  const wbt::Conventions& conv;
  std::vector<std::string>& warnings;
  std::vector<DeviceAt> distance_sensors;
  const Node* compass = nullptr;
  const Node* gps = nullptr;
  std::vector<Wheel> wheels;
  std::vector<wbt::Footprint> body;

  void warn(int line, const std::string& what) {
    warnings.push_back(wbt::warning_at(conv, line, what));
  }

  void bounding(const Node& n, const Affine3& A) {
    if (const Node* bo = wbt::child(n, "boundingObject")) {
      std::vector<std::string> ignored;  // tilted parts are still measured by their hull
      wbt::collect_bounding(*bo, A, conv, body, ignored);
    }
  }

  // The radius of the first Cylinder in a wheel's boundingObject, else in its Shapes.
  static double cylinder_radius(const Node& n, const std::string& path) {
    if (n.type == "Cylinder") return wbt::number(n, "radius", 1.0, path);
    if (n.type == "Shape") {
      const Node* g = wbt::child(n, "geometry");
      return g ? cylinder_radius(*g, path) : 0.0;
    }
    if (const Node* b = wbt::child(n, "boundingObject")) {
      const double r = cylinder_radius(*b, path);
      if (r > 0) return r;
    }
    for (const Node* c : wbt::children(n, "children")) {
      const double r = cylinder_radius(*c, path);
      if (r > 0) return r;
    }
    return 0.0;
  }

  void hinge(const Node& n, const Affine3& A) {
    Wheel w;
    w.line = n.line;
    Vec3 anchor{0, 0, 0}, axis{1, 0, 0};  // HingeJointParameters defaults
    if (const Node* p = wbt::child(n, "jointParameters")) {
      anchor = wbt::vec3(*p, "anchor", anchor, conv.path);
      axis = wbt::vec3(*p, "axis", axis, conv.path);
    }
    const double len = axis.norm();
    if (!(len > 0)) throw Error(conv.path, n.line, "HingeJoint axis must be a non-zero vector");
    w.anchor = A.apply(anchor);
    w.axis = A.linear(axis * (1 / len));
    w.axis = w.axis * (1 / w.axis.norm());
    bool motor = false;
    for (const Node* d : wbt::children(n, "device")) {
      if (d->type == "RotationalMotor") {
        motor = true;
        w.max_velocity = wbt::number(*d, "maxVelocity", 10.0, conv.path);
      } else if (d->type == "PositionSensor") {
        w.sensor_noise = wbt::number(*d, "noise", 0.0, conv.path);
        w.sensor_resolution = wbt::number(*d, "resolution", -1.0, conv.path);
      } else if (d->type != "Brake") {
        warn(d->line,
             fmt::format("{} on a HingeJoint is not understood: skipped", wbt::describe(*d)));
      }
    }
    const Node* end = wbt::child(n, "endPoint");
    if (end) w.radius = cylinder_radius(*end, conv.path);
    if (!motor || w.radius <= 0) {
      warn(n.line, fmt::format("{} has no motor or no Cylinder wheel: not a drive wheel, skipped",
                               wbt::describe(n)));
      return;
    }
    wheels.push_back(w);
  }

  void walk(const Node& n, const Affine3& parent) {
    const std::string& t = n.type;
    if (kIgnored.count(t)) return;
    if (t == "DistanceSensor") {
      distance_sensors.push_back({&n, parent * wbt::local_transform(n, conv.path)});
      return;
    }
    if (t == "Compass") {
      compass = &n;
      return;
    }
    if (t == "GPS") {
      gps = &n;
      return;
    }
    if (t == "HingeJoint") return hinge(n, parent);
    if (t == "BallJoint") return;  // a caster: carries the body, no drive, no footprint of its own
    if (t == "Solid" || t == "Transform" || t == "Pose" || t == "Group") {
      const Affine3 A = t == "Group" ? parent : parent * wbt::local_transform(n, conv.path);
      if (t == "Solid") bounding(n, A);
      for (const Node* c : wbt::children(n, "children")) walk(*c, A);
      return;
    }
    warn(n.line, fmt::format("{} in a Robot is not understood: skipped", wbt::describe(n)));
  }
};

DistanceSensorType sensor_type(const Node& n, const std::string& path) {
  const std::string s = wbt::string(n, "type", "generic", path);
  if (s == "generic") return DistanceSensorType::Generic;
  if (s == "infra-red") return DistanceSensorType::InfraRed;
  if (s == "sonar") return DistanceSensorType::Sonar;
  if (s == "laser") return DistanceSensorType::Laser;
  throw Error(path, n.field("type")->line,
              fmt::format("DistanceSensor type {} is not one of generic, infra-red, sonar, laser",
                          quote_text(s)));
}

}  // namespace

PlacedRobot read_wbt_robot(const Node& robot, const Affine3& A, const wbt::Conventions& conv,
                           std::vector<std::string>& warnings) {
  const std::string& path = conv.path;
  PlacedRobot r;
  r.name = wbt::string(robot, "name", "robot", path);
  r.description.name = r.name;
  Collector col{conv, warnings, {}, nullptr, nullptr, {}, {}};
  col.bounding(robot, A);
  for (const Node* c : wbt::children(robot, "children")) col.walk(*c, A);

  const Vec3 up = A.column(conv.nue ? 1 : 2);
  if (std::hypot(up.x, up.y) > 1e-3 * up.norm())
    col.warn(robot.line,
             fmt::format("{} is tilted: its 2D pose is the projection", wbt::describe(robot)));

  // Forward: the rolling direction of the first drive wheel at positive speed, axis x up.
  double forward = std::atan2(A.column(0).y, A.column(0).x);
  if (!col.wheels.empty()) {
    const Vec3 f = col.wheels[0].axis.cross({0, 0, 1});
    forward = std::atan2(f.y, f.x);
    for (const auto& w : col.wheels) {
      const Vec3 g = w.axis.cross({0, 0, 1});
      if (std::abs(angle_diff(std::atan2(g.y, g.x), forward)) > 1e-3)
        col.warn(w.line,
                 "drive wheels roll in different directions at positive speed: forward "
                 "taken from the first wheel");
    }
  }
  r.pose = Pose2(A.t.x, A.t.y, wrap_angle(forward));
  auto& d = r.description;

  if (col.wheels.size() >= 2) {
    if (col.wheels.size() > 2)
      col.warn(robot.line, fmt::format("{} has {} drive wheels: the first two are used",
                                       wbt::describe(robot), col.wheels.size()));
    const Vec2 a = r.pose.inverse_transform({col.wheels[0].anchor.x, col.wheels[0].anchor.y});
    const Vec2 b = r.pose.inverse_transform({col.wheels[1].anchor.x, col.wheels[1].anchor.y});
    d.axle_length_m = std::abs(a.y - b.y);
    d.odometry_axle_m = d.axle_length_m;
    d.wheel_radius_m = (col.wheels[0].radius + col.wheels[1].radius) / 2;
    d.max_wheel_speed_rad_s = std::min(col.wheels[0].max_velocity, col.wheels[1].max_velocity);
    d.encoders.noise_rad = col.wheels[0].sensor_noise;
    d.encoders.resolution_rad = std::max(0.0, col.wheels[0].sensor_resolution);
    const Vec2 mid = (a + b) * 0.5;
    if (mid.norm() > 1e-3)
      col.warn(robot.line,
               fmt::format("{}: the wheel axle's midpoint is ({:.4g}, {:.4g}) m from the "
                           "robot origin; the description assumes it is at the origin",
                           wbt::describe(robot), mid.x, mid.y));
  } else {
    col.warn(robot.line, fmt::format("{} has {} drive wheel(s): wheel radius and axle keep their "
                                     "defaults",
                                     wbt::describe(robot), col.wheels.size()));
  }

  double radius = 0.0;
  const Vec2 c = r.pose.position;
  for (const auto& f : col.body) {
    switch (f.kind) {
      case wbt::Footprint::Kind::Disc:
        radius = std::max(radius, distance(f.disc.center, c) + f.disc.radius);
        break;
      case wbt::Footprint::Kind::Box:
        for (const auto& p : f.box.corners()) radius = std::max(radius, distance(p, c));
        break;
      case wbt::Footprint::Kind::Polygon:
        for (const auto& p : f.polygon.vertices) radius = std::max(radius, distance(p, c));
        break;
    }
  }
  if (radius > 0)
    d.body_radius_m = radius;
  else
    col.warn(robot.line,
             fmt::format("{} has no bounding object: body radius keeps its default {} m",
                         wbt::describe(robot), d.body_radius_m));

  for (const auto& ds : col.distance_sensors) {
    const Node& n = *ds.node;
    DistanceSensorSpec s;
    s.name = wbt::string(n, "name", "distance sensor", path);
    const Vec3 ray = ds.world.column(0);
    s.mount = Pose2(r.pose.inverse_transform({ds.world.t.x, ds.world.t.y}),
                    wrap_angle(std::atan2(ray.y, ray.x) - r.pose.yaw));
    s.height_m = ds.world.t.z - A.t.z;
    if (std::abs(ray.z) > 1e-3 * ray.norm())
      col.warn(n.line,
               fmt::format("{} does not point horizontally: its ray is projected on the floor",
                           wbt::describe(n)));
    if (n.field("lookupTable")) {
      const auto t = wbt::numbers(n, "lookupTable", path);
      if (t.empty() || t.size() % 3 != 0)
        throw Error(
            path, n.field("lookupTable")->line,
            fmt::format("DistanceSensor lookupTable: expected rows of 3 numbers, got {} numbers",
                        t.size()));
      s.lookup_table.clear();
      for (std::size_t i = 0; i < t.size(); i += 3)
        s.lookup_table.push_back({t[i], t[i + 1], t[i + 2]});
    }
    s.type = sensor_type(n, path);
    s.number_of_rays = wbt::integer(n, "numberOfRays", 1, path);
    if (s.number_of_rays < 1)
      throw Error(path, n.field("numberOfRays")->line,
                  "DistanceSensor numberOfRays must be at least 1");
    s.aperture_rad = wbt::number(n, "aperture", 1.5708, path);
    s.gaussian_width = wbt::number(n, "gaussianWidth", 1.0, path);
    s.resolution = wbt::number(n, "resolution", -1.0, path);
    d.distance_sensors.push_back(std::move(s));
  }
  d.compass.present = col.compass != nullptr;
  d.gps.present = col.gps != nullptr;
  if (col.gps) d.gps.accuracy_m = wbt::number(*col.gps, "accuracy", 0.0, path);
  return r;
}

}  // namespace swarmmap::world

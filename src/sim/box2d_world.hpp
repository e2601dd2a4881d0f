// The Box2D 2.4 adapter: static bodies for the world's obstacles, one dynamic disc per robot,
// and the contacts between them. Box2D is tuned for objects of 0.1-10 units and keeps a
// polygon skin of 0.01 units, so lengths are scaled by kBox2dUnitsPerMetre = 10: the skin is
// then 1 mm and a 3pi+ (radius 0.0485 m) is 0.485 units. Robots are driven kinematically:
// each step the body's velocity is set to what its wheels ask for (no lateral slip) and Box2D
// resolves the contacts, so a robot pushed or blocked moves as the contact allows.
#pragma once

#include <memory>
#include <vector>

#include "core/pose2.hpp"
#include "sim/static_geometry.hpp"

namespace swarmmap::sim {

inline constexpr double kBox2dUnitsPerMetre = 10.0;

/// A contact that began: robot with an obstacle (StaticGeometry index) or another robot.
struct BeganContact {
  int robot = -1;
  int other_robot = -1;  ///< -1 when the other is an obstacle
  int obstacle = -1;     ///< -1 when the other is a robot
  Vec2 point;            ///< world (m)
};

class Box2dWorld {
 public:
  explicit Box2dWorld(const StaticGeometry& geometry);
  ~Box2dWorld();
  Box2dWorld(const Box2dWorld&) = delete;
  Box2dWorld& operator=(const Box2dWorld&) = delete;

  /// A dynamic disc (radius m, mass kg) at a pose; returns its index.
  int add_robot(const Pose2& pose, double radius_m, double mass_kg);
  /// Velocity for the next step: forward speed (m/s) along the current heading, yaw rate (rad/s).
  void drive(int robot, double linear_m_s, double angular_rad_s);
  /// One Box2D step of dt; contacts that began are in began().
  void step(double dt_s);
  const std::vector<BeganContact>& began() const;
  /// Moves every robot by its velocity over dt without a Box2D step, with the same float
  /// arithmetic as Box2D's integrator (x += h v, angle += h w), so the result is identical to
  /// step() whenever no contact can occur. The caller guarantees that: see Simulator::step.
  void advance_free(double dt_s);

  Pose2 pose(int robot) const;
  /// Linear (m/s, world) and angular (rad/s) velocity after the last step.
  Vec2 linear_velocity(int robot) const;
  double angular_velocity(int robot) const;
  /// Nearest hit (m) of a ray against the static obstacles through b2World::RayCast, or a
  /// negative value for none. Not used for sensing (RayCaster is faster and height-aware);
  /// kept to cross-check RayCaster and to measure Box2D's ray cast in the benchmarks.
  double ray_cast_static(Vec2 origin, Vec2 dir, double max_range_m) const;
  /// World points (m) where the robot currently touches something.
  void touching_points(int robot, std::vector<Vec2>& out) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace swarmmap::sim

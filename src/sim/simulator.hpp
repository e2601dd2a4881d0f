// The simulator: a world's static geometry, robots with differential drive and devices, a fixed
// time step. It owns ground truth (true poses, GPS); brains see only SensorFrames.
// Time is an integer step count times dt (never wall-clock).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "core/pose2.hpp"
#include "core/robot_description.hpp"
#include "core/sensor_frame.hpp"
#include "sim/distance_sensor.hpp"
#include "world/world.hpp"

namespace swarmmap::sim {

struct SimulatorConfig {
  double dt_s = 0.003;            ///< fixed step (s); the thesis profile uses 3 ms
  std::uint64_t seed = 0;         ///< run seed; every robot and device derives its own stream
  double ray_grid_cell_m = 0.25;  ///< cell of the ray-casting grid (m); a speed setting only
  /// Integrate directly instead of stepping Box2D when no robot is within reach of anything
  /// (identical results; a speed setting, off only to compare).
  bool skip_contact_free_steps = true;
};

/// Wall: a wall or the arena boundary; Box: a box; Obstacle: a polygon or disc; Robot.
enum class ContactKind { Wall, Box, Obstacle, Robot };

/// A contact that began this step (Box2D BeginContact), with where it happened.
struct CollisionEvent {
  std::int64_t step = 0;
  double time_s = 0.0;
  int robot = 0;  ///< index of the robot
  ContactKind kind = ContactKind::Wall;
  bool arena = false;  ///< the arena boundary (kind Wall)
  int other = -1;      ///< the other robot's index, or the obstacle's index in its World
                       ///< list (walls, boxes, polygons or discs); arena sides 0..3 (S, E, N, W)
  Vec2 point;          ///< world contact point (m)
};

class Simulator {
 public:
  Simulator(const world::World& world, SimulatorConfig config);
  ~Simulator();
  Simulator(const Simulator&) = delete;
  Simulator& operator=(const Simulator&) = delete;

  /// Adds a robot at a pose; returns its index (0, 1, ...). An Error when it overlaps geometry
  /// or another robot, or lies outside the arena (or outside a grid world's picture); a world
  /// of bodies without an arena takes any pose that overlaps nothing (Webots has no bounds).
  int add_robot(const RobotDescription& description, const Pose2& start);
  int robot_count() const;

  /// Wheel speeds to apply from the next step on (clamped to the profile's limits).
  void set_command(int robot, const WheelCommand& command);
  /// Advances one step of dt: commands -> physics -> due sensors.
  void step();

  /// The newest sensor readings of a robot (what its brain receives).
  const SensorFrame& frame(int robot) const;
  /// Ground truth pose (m, rad).
  Pose2 true_pose(int robot) const;
  /// Latest GPS reading (m), none if the robot has no GPS. Evaluation only.
  std::optional<Vec2> gps(int robot) const;
  /// Per distance sensor, the latest reading with its geometry (evaluation and probe).
  const std::vector<DistanceReading>& distance_readings(int robot) const;
  /// Contacts that began during the last step.
  const std::vector<CollisionEvent>& collisions_this_step() const;
  /// Wheel angles (rad, [left, right]) as the wheels really turned (the encoders' truth).
  std::array<double, 2> wheel_angles(int robot) const;
  /// Current wheel speeds (rad/s, [left, right]) after the acceleration limit.
  std::array<double, 2> wheel_speeds(int robot) const;
  const RobotDescription& description(int robot) const;

  /// Samples every device of every robot again at the current state, without stepping (for
  /// probe statistics: each call draws fresh noise).
  void resample_sensors();

  std::int64_t step_index() const;
  double time_s() const;
  double dt_s() const;
  /// A hash of the full dynamic state (poses, velocities, wheel angles, RNG states): equal
  /// hashes mean identical runs.
  std::uint64_t state_hash() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace swarmmap::sim

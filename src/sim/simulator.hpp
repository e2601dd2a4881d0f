// The simulator: a world's static geometry, robots with differential drive and devices, a fixed
// time step. It owns ground truth (true poses, GPS); brains see only SensorFrames.
// Time is an integer step count times dt (never wall-clock).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "core/pose2.hpp"
#include "core/robot_description.hpp"
#include "core/sensor_frame.hpp"
#include "world/world.hpp"

namespace swarmmap::sim {

struct SimulatorConfig {
  double dt_s = 0.003;        ///< fixed step (s); the thesis profile uses 3 ms
  std::uint64_t seed = 0;     ///< run seed; every robot and device derives its own stream
};

enum class ContactKind { Wall, Box, Obstacle, Robot };

/// A contact that began this step (Box2D BeginContact), with where it happened.
struct CollisionEvent {
  std::int64_t step = 0;
  double time_s = 0.0;
  int robot = 0;            ///< index of the robot
  ContactKind kind = ContactKind::Wall;
  int other = -1;           ///< the other robot's index, or the obstacle's index in its list
  Vec2 point;               ///< world contact point (m)
};

/// What a robot's devices measured about the world, with ground truth attached (for probe and
/// tests): the hit point of each distance sensor's chosen ray, or none.
struct DistanceReading {
  double value = 0.0;                ///< the Webots value (sensor units)
  std::optional<double> distance_m;  ///< distance of the chosen/weighted hit (m), none = nothing
  std::optional<Vec2> hit_point;     ///< world point of the nearest ray hit
};

class Simulator {
 public:
  Simulator(const world::World& world, SimulatorConfig config);
  ~Simulator();
  Simulator(const Simulator&) = delete;
  Simulator& operator=(const Simulator&) = delete;

  /// Adds a robot at a pose; returns its index (0, 1, ...). An Error when it overlaps geometry.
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

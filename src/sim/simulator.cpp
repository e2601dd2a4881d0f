#include "sim/simulator.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "core/rng.hpp"
#include "sim/box2d_world.hpp"
#include "sim/compass.hpp"
#include "sim/diff_drive.hpp"
#include "sim/gps.hpp"
#include "sim/gyro.hpp"
#include "sim/lidar.hpp"
#include "sim/position_sensor.hpp"
#include "sim/ray_caster.hpp"
#include "sim/static_geometry.hpp"
#include "sim/wheel_floor_contact.hpp"

namespace swarmmap::sim {
namespace {
constexpr double kContactClearance_m = 0.01;        // Box2D skin 1 mm + slop 0.5 mm, times ~7
constexpr double kBumperOverlapRad = 0.0872664626;  // 5 deg either side of straight ahead
// Steps between samples of a device with the given period (0 = every step).
std::int64_t period_steps(double period_s, double dt_s) {
  if (period_s <= 0) return 1;
  return std::max<std::int64_t>(1, std::llround(period_s / dt_s));
}
// Whether a device with that period samples at this step (most devices sample every step: no
// 64-bit division then).
bool due(std::int64_t step, std::int64_t period) {
  return period == 1 || step % period == 0;
}
}  // namespace

struct SimRobot {
  RobotDescription desc;
  DiffDrive drive;
  std::unique_ptr<WheelFloorContact> contact;  ///< how the wheels' turning moves the body
  WheelCommand command;
  Pose2 pose;
  std::vector<DistanceSensor> sensors;
  std::vector<Rng> sensor_rng;
  std::vector<std::int64_t> sensor_period;
  std::vector<DistanceReading> readings;
  std::vector<Lidar> lidars;
  std::vector<Rng> lidar_rng;
  Rng encoder_rng[2];
  Rng compass_rng, gps_rng;
  std::int64_t encoder_period = 1, compass_period = 1, gps_period = 1;
  std::optional<Vec2> gps;
  Gyro gyro;
  double yaw_before_step = 0.0;  ///< true yaw before the last step (rad), for the gyro
  SensorFrame frame;
  int touching_segment = -1;  ///< the static segment last found within contact reach, or -1
};

struct Simulator::Impl {
  SimulatorConfig config;
  StaticGeometry geometry;
  RayCaster caster;
  Box2dWorld physics;
  std::vector<SimRobot> robots;
  std::vector<Vec2> centers;
  std::vector<double> radii;
  std::vector<CollisionEvent> collisions;
  std::vector<Vec2> touch_scratch;
  std::int64_t step = 0;
  bool bounded = true;  ///< placements limited to the bounds (worlds with a source grid)

  Impl(const world::World& w, SimulatorConfig c)
      : config(c),
        geometry(w),
        caster(geometry, c.ray_grid_cell_m),
        physics(geometry),
        bounded(w.source_grid.has_value()) {}

  double time() const { return static_cast<double>(step) * config.dt_s; }

  BodyVelocity body_velocity(int i) const {
    return {physics.linear_velocity(i), robots[i].pose.yaw, physics.angular_velocity(i)};
  }

  void update_caster() {
    for (std::size_t i = 0; i < robots.size(); ++i) centers[i] = robots[i].pose.position;
    caster.set_robots(centers, radii);
  }

  void sample(int index, bool all) {
    SimRobot& r = robots[index];
    SensorFrame& f = r.frame;
    f.step = step;
    f.time_s = time();
    const double c = std::cos(r.pose.yaw), s = std::sin(r.pose.yaw);
    for (std::size_t k = 0; k < r.sensors.size(); ++k) {
      if (!all && !due(step, r.sensor_period[k])) continue;
      r.readings[k] = r.sensors[k].measure(r.pose.position, c, s, caster, index, r.sensor_rng[k]);
      f.distance_values[k] = r.readings[k].value;
    }
    if (all || due(step, r.encoder_period))
      for (int w = 0; w < 2; ++w)
        f.wheel_angle_rad[w] =
            read_position_sensor(r.drive.angle_rad[w], r.desc.encoders, r.encoder_rng[w]);
    if (r.desc.compass.present && (all || due(step, r.compass_period)))
      f.compass = read_compass(s, c, r.desc.compass, r.compass_rng);
    if (r.desc.gyro.present)
      f.gyro_z_rad_s =
          r.gyro.read(wrap_angle(r.pose.yaw - r.yaw_before_step) / config.dt_s, config.dt_s);
    if (r.desc.gps.present && (all || due(step, r.gps_period)))
      r.gps = read_gps(r.pose.position, r.desc.gps, r.gps_rng);
    for (std::size_t k = 0; k < r.lidars.size(); ++k) {
      const bool done = r.lidars[k].advance(time(), r.pose, caster, index, r.lidar_rng[k]);
      f.lidar_fresh[k] = done;
      if (done) f.lidar_scans[k] = r.lidars[k].latest();
    }
    if (r.desc.bumper.present) {
      f.bumper = {false, false};
      physics.touching_points(index, touch_scratch);
      for (const Vec2& p : touch_scratch) {
        const double a = r.pose.inverse_transform(p).angle();
        if (std::abs(a) > r.desc.bumper.arc_rad / 2) continue;
        // A contact near the middle presses both bumpers, as a head-on bump does on a 3pi+.
        if (a >= -kBumperOverlapRad) f.bumper[0] = true;
        if (a <= kBumperOverlapRad) f.bumper[1] = true;
      }
    }
  }

  CollisionEvent to_event(const BeganContact& c) const {
    CollisionEvent e;
    e.step = step;
    e.time_s = time();
    e.robot = c.robot;
    e.point = c.point;
    if (c.other_robot >= 0) {
      e.kind = ContactKind::Robot;
      e.other = c.other_robot;
      return e;
    }
    const ObstacleInfo& o = geometry.obstacles()[c.obstacle];
    e.other = o.index;
    switch (o.kind) {
      case ObstacleKind::Arena:
        e.kind = ContactKind::Wall;
        e.arena = true;
        break;
      case ObstacleKind::Wall:
        e.kind = ContactKind::Wall;
        break;
      case ObstacleKind::Box:
        e.kind = ContactKind::Box;
        break;
      case ObstacleKind::Polygon:
      case ObstacleKind::Disc:
        e.kind = ContactKind::Obstacle;
        break;
    }
    return e;
  }
};

Simulator::Simulator(const world::World& world, SimulatorConfig config) {
  if (!(config.dt_s > 0) || !std::isfinite(config.dt_s))
    throw Error(fmt::format("simulation step must be > 0 s, got {}", config.dt_s));
  if (!(config.ray_grid_cell_m > 0))
    throw Error(fmt::format("ray grid cell must be > 0 m, got {}", config.ray_grid_cell_m));
  impl_ = std::make_unique<Impl>(world, config);
}

Simulator::~Simulator() = default;

int Simulator::add_robot(const RobotDescription& d, const Pose2& start) {
  Impl& m = *impl_;
  if (!(d.body_radius_m > 0) || !(d.wheel_radius_m > 0) || !(d.axle_length_m > 0))
    throw Error(fmt::format("robot '{}': body radius, wheel radius and axle must be > 0", d.name));
  if (!std::isfinite(start.x()) || !std::isfinite(start.y()) || !std::isfinite(start.yaw))
    throw Error("robot pose is not a finite number");
  const Vec2 p = start.position;
  if (m.geometry.arena()) {
    const world::Bounds in = m.geometry.arena()->inner();
    if (!in.contains(p))
      throw Error(fmt::format("robot pose ({}, {}) is outside the arena [{}, {}] x [{}, {}]", p.x,
                              p.y, in.min.x, in.max.x, in.min.y, in.max.y));
  } else if (m.bounded && !m.geometry.bounds().contains(p)) {
    // A grid world's picture is its extent; a world of bodies without an arena (Webots has no
    // bounds) takes any pose that overlaps nothing.
    const auto& b = m.geometry.bounds();
    throw Error(fmt::format("robot pose ({}, {}) is outside the world [{}, {}] x [{}, {}]", p.x,
                            p.y, b.min.x, b.max.x, b.min.y, b.max.y));
  }
  if (auto o = m.geometry.overlapping_obstacle(p, d.body_radius_m))
    throw Error(fmt::format("robot pose ({}, {}) with body radius {} m overlaps obstacle '{}'", p.x,
                            p.y, d.body_radius_m, m.geometry.obstacles()[*o].name));
  for (std::size_t i = 0; i < m.robots.size(); ++i)
    if (distance(p, m.robots[i].pose.position) < d.body_radius_m + m.radii[i])
      throw Error(fmt::format("robot pose ({}, {}) overlaps robot {}", p.x, p.y, i));

  const int index = static_cast<int>(m.robots.size());
  const Rng base = Rng::stream(m.config.seed, fmt::format("robot/{}", index));
  SimRobot r;
  r.desc = d;
  r.drive = DiffDrive::from(d);
  // Streams derived by name: adding them leaves every other stream's draws as they were.
  r.contact = make_wheel_floor_contact(d, base.derive("wheel_slip"));
  if (d.gyro.present) r.gyro = Gyro(d.gyro, base.derive("gyro"));
  r.pose = {start.position, wrap_angle(start.yaw)};
  for (const auto& s : d.distance_sensors) {
    r.sensors.emplace_back(s);
    r.sensor_rng.push_back(base.derive("distance/" + s.name));
    r.sensor_period.push_back(period_steps(s.sampling_period_s, m.config.dt_s));
  }
  r.readings.resize(d.distance_sensors.size());
  for (const auto& l : d.lidars) {
    r.lidars.emplace_back(l);
    r.lidar_rng.push_back(base.derive("lidar/" + l.name));
  }
  r.encoder_rng[0] = base.derive("encoder/left");
  r.encoder_rng[1] = base.derive("encoder/right");
  r.compass_rng = base.derive("compass");
  r.gps_rng = base.derive("gps");
  r.encoder_period = period_steps(d.encoders.sampling_period_s, m.config.dt_s);
  r.compass_period = period_steps(d.compass.sampling_period_s, m.config.dt_s);
  r.gps_period = period_steps(d.gps.sampling_period_s, m.config.dt_s);
  r.frame.distance_values.assign(d.distance_sensors.size(), 0.0);
  r.frame.has_compass = d.compass.present;
  r.frame.has_gyro = d.gyro.present;
  r.yaw_before_step = r.pose.yaw;
  r.frame.compass = {std::sin(r.pose.yaw), std::cos(r.pose.yaw), 0.0};
  r.frame.lidar_scans.resize(d.lidars.size());
  r.frame.lidar_fresh.assign(d.lidars.size(), false);
  for (std::size_t k = 0; k < r.lidars.size(); ++k) r.frame.lidar_scans[k] = r.lidars[k].latest();

  m.physics.add_robot(r.pose, d.body_radius_m, d.mass_kg);
  m.robots.push_back(std::move(r));
  m.centers.push_back(p);
  m.radii.push_back(d.body_radius_m);
  m.update_caster();
  m.sample(index, true);
  return index;
}

int Simulator::robot_count() const {
  return static_cast<int>(impl_->robots.size());
}

void Simulator::set_command(int robot, const WheelCommand& c) {
  SimRobot& r = impl_->robots.at(robot);
  const double lim = r.desc.max_wheel_speed_rad_s;
  r.command = {std::clamp(c.left_rad_s, -lim, lim), std::clamp(c.right_rad_s, -lim, lim)};
}

void Simulator::step() {
  Impl& m = *impl_;
  const double dt = m.config.dt_s;
  double travel = 0.0;  // the largest distance a robot moves this step (m)
  for (std::size_t i = 0; i < m.robots.size(); ++i) {
    SimRobot& r = m.robots[i];
    r.drive.advance(r.command, dt);
    const BodyTwist t = r.contact->twist(r.drive, m.body_velocity(static_cast<int>(i)), dt);
    m.physics.drive(static_cast<int>(i), t.linear_m_s, t.angular_rad_s);
    travel = std::max(travel, std::abs(t.linear_m_s) * dt);
    r.yaw_before_step = r.pose.yaw;
  }
  // When no robot can touch anything this step, Box2D has nothing to resolve and the step is
  // pure integration: do it directly (same arithmetic, same result, a third of the cost).
  // Clearance: own travel + the other's travel + Box2D's contact skin, with room to spare.
  bool clear = m.config.skip_contact_free_steps;
  for (std::size_t i = 0; clear && i < m.robots.size(); ++i)
    clear = m.caster.disc_is_clear(m.robots[i].pose.position,
                                   m.radii[i] + 2 * travel + kContactClearance_m,
                                   static_cast<int>(i), &m.robots[i].touching_segment);
  if (clear)
    m.physics.advance_free(dt);
  else
    m.physics.step(dt);
  ++m.step;
  for (std::size_t i = 0; i < m.robots.size(); ++i)
    m.robots[i].pose = m.physics.pose(static_cast<int>(i));
  m.collisions.clear();
  for (const BeganContact& c : m.physics.began()) m.collisions.push_back(m.to_event(c));
  m.update_caster();
  for (std::size_t i = 0; i < m.robots.size(); ++i) m.sample(static_cast<int>(i), false);
}

void Simulator::resample_sensors() {
  for (std::size_t i = 0; i < impl_->robots.size(); ++i) impl_->sample(static_cast<int>(i), true);
}

const SensorFrame& Simulator::frame(int robot) const {
  return impl_->robots.at(robot).frame;
}
Pose2 Simulator::true_pose(int robot) const {
  return impl_->robots.at(robot).pose;
}
std::optional<Vec2> Simulator::gps(int robot) const {
  return impl_->robots.at(robot).gps;
}
const std::vector<DistanceReading>& Simulator::distance_readings(int robot) const {
  return impl_->robots.at(robot).readings;
}
const std::vector<CollisionEvent>& Simulator::collisions_this_step() const {
  return impl_->collisions;
}
std::array<double, 2> Simulator::wheel_angles(int robot) const {
  return impl_->robots.at(robot).drive.angle_rad;
}
std::array<double, 2> Simulator::wheel_speeds(int robot) const {
  return impl_->robots.at(robot).drive.speed_rad_s;
}
const RobotDescription& Simulator::description(int robot) const {
  return impl_->robots.at(robot).desc;
}
std::int64_t Simulator::step_index() const {
  return impl_->step;
}
double Simulator::time_s() const {
  return impl_->time();
}
double Simulator::dt_s() const {
  return impl_->config.dt_s;
}

std::uint64_t Simulator::state_hash() const {
  std::uint64_t h = fnv1a64(&impl_->step, sizeof impl_->step);
  auto mix = [&h](double v) { h = fnv1a64(&v, sizeof v, h); };
  for (std::size_t i = 0; i < impl_->robots.size(); ++i) {
    const SimRobot& r = impl_->robots[i];
    mix(r.pose.x());
    mix(r.pose.y());
    mix(r.pose.yaw);
    const Vec2 v = impl_->physics.linear_velocity(static_cast<int>(i));
    mix(v.x);
    mix(v.y);
    mix(impl_->physics.angular_velocity(static_cast<int>(i)));
    for (int w = 0; w < 2; ++w) {
      mix(r.drive.angle_rad[w]);
      mix(r.drive.speed_rad_s[w]);
      mix(r.frame.wheel_angle_rad[w]);
    }
    for (double x : r.frame.distance_values) mix(x);
    // RNG states: a copy's next draw differs when the states differ.
    auto mix_rng = [&](Rng g) {
      const std::uint64_t x = g.next_u64();
      h = fnv1a64(&x, sizeof x, h);
    };
    for (const Rng& g : r.sensor_rng) mix_rng(g);
    for (const Rng& g : r.lidar_rng) mix_rng(g);
    mix_rng(r.encoder_rng[0]);
    mix_rng(r.encoder_rng[1]);
    mix_rng(r.compass_rng);
    mix_rng(r.gps_rng);
    if (r.desc.gyro.present) {
      mix(r.frame.gyro_z_rad_s);
      mix(r.gyro.bias_rad_s());
      mix_rng(r.gyro.rng());
    }
  }
  return h;
}

}  // namespace swarmmap::sim

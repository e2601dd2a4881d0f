#include "sim/robot_profile.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>

#include "core/angle.hpp"
#include "core/data_path.hpp"
#include "core/error.hpp"
#include "core/open_failure.hpp"
#include "core/text.hpp"
#include "sim/webots_step.hpp"

namespace swarmmap::sim {
namespace {
namespace fs = std::filesystem;
constexpr double kBig = 1e9;

std::vector<LookupRow> read_table(ConfigNode n) {
  n.require_sequence(2);
  std::vector<LookupRow> rows;
  for (const ConfigNode& r : n.items()) {
    r.require_sequence(2, 3);
    const auto v = r.as_vector<double>();
    LookupRow row{v[0], v[1], v.size() > 2 ? v[2] : 0.0};
    if (row.distance_m < 0) throw r.error("distance (first column) must be >= 0 m");
    if (row.noise < 0) throw r.error("noise (third column) must be >= 0");
    if (!rows.empty() && row.distance_m <= rows.back().distance_m)
      throw r.error("distances (first column) must increase strictly from row to row");
    rows.push_back(row);
  }
  return rows;
}

DistanceSensorType read_type(ConfigNode& n, DistanceSensorType fallback) {
  const char* names[] = {"generic", "infra-red", "sonar", "laser"};
  const std::string t = n.get_choice("type", names[static_cast<int>(fallback)],
                                     {"generic", "infra-red", "sonar", "laser"});
  for (int i = 0; i < 4; ++i)
    if (t == names[i]) return static_cast<DistanceSensorType>(i);
  return fallback;
}

// The fields a sensor entry and the defaults block share.
void read_sensor_fields(ConfigNode& n, DistanceSensorSpec& s, double& ring_radius_m) {
  ring_radius_m = n.get_in_range("ring_radius_m", ring_radius_m, 0.0, 10.0);
  s.height_m = n.get_in_range("height_m", s.height_m, 0.0, 10.0);
  if (auto t = n.find("lookup_table")) s.lookup_table = read_table(*t);
  s.type = read_type(n, s.type);
  s.number_of_rays = n.get_int_in_range("number_of_rays", s.number_of_rays, 1, 1000);
  s.aperture_rad = n.get_in_range("aperture", s.aperture_rad, 0.0, kTwoPi);
  s.gaussian_width = n.get_in_range("gaussian_width", s.gaussian_width, 1e-6, kBig);
  s.resolution = n.get_in_range("resolution", s.resolution, -1.0, kBig);
  s.sampling_period_s = n.get_in_range("sampling_period_s", s.sampling_period_s, 0.0, 3600.0);
}

Pose2 read_pose(ConfigNode n) {
  n.require_sequence(3, 3);
  const auto v = n.as_vector<double>();
  return {v[0], v[1], deg2rad(v[2])};
}

DistanceSensorSpec read_sensor(ConfigNode n, const DistanceSensorSpec& base, double ring) {
  n.require_map();
  DistanceSensorSpec s = base;
  s.name = n.get<std::string>("name");
  read_sensor_fields(n, s, ring);
  auto angle = n.find("angle_deg");
  auto pose = n.find("pose");
  if (angle && pose) throw n.error("give either 'angle_deg' (on the ring) or 'pose', not both");
  if (!angle && !pose) throw n.error("missing 'angle_deg' (on the ring) or 'pose' [x, y, yaw_deg]");
  if (angle) {
    const double a = deg2rad(angle->as<double>());
    s.mount = {Vec2::from_angle(a) * ring, wrap_angle(a)};
  } else {
    s.mount = read_pose(*pose);
  }
  if (s.type == DistanceSensorType::Laser && s.number_of_rays != 1)
    throw n.error("a laser sensor has exactly one ray (Webots); number_of_rays must be 1");
  n.finish();
  return s;
}

LidarSpec read_lidar(ConfigNode n) {
  n.require_map();
  LidarSpec l;
  l.name = n.get<std::string>("name", l.name);
  if (auto p = n.find("pose")) l.mount = read_pose(*p);
  l.height_m = n.get_in_range("height_m", l.height_m, 0.0, 10.0);
  l.min_range_m = n.get_in_range("min_range_m", l.min_range_m, 0.0, 1000.0);
  l.max_range_m = n.get_in_range("max_range_m", l.max_range_m, 0.001, 1000.0);
  if (l.min_range_m >= l.max_range_m) throw n.error("min_range_m must be below max_range_m");
  l.rate_hz = n.get_in_range("rate_hz", l.rate_hz, 0.01, 1000.0);
  l.points_per_scan = n.get_int_in_range("points_per_scan", l.points_per_scan, 1, 100000);
  l.range_noise_m = n.get_in_range("range_noise_m", l.range_noise_m, 0.0, 10.0);
  l.range_noise_rel = n.get_in_range("range_noise_rel", l.range_noise_rel, 0.0, 1.0);
  n.finish();
  return l;
}
}  // namespace

void read_motion_model(ConfigNode n, MotionModelSpec& m) {
  n.require_map();
  m.enabled = n.get<bool>("enabled", m.enabled);
  m.wheel_diameter_ratio = n.get_in_range("wheel_diameter_ratio", m.wheel_diameter_ratio, 0.5, 2.0);
  m.axle_scale = n.get_in_range("axle_scale", m.axle_scale, 0.5, 2.0);
  m.slip_variance_m2_per_m =
      n.get_in_range("slip_variance_m2_per_m", m.slip_variance_m2_per_m, 0.0, 1.0);
  m.slip_speed_scale_m_s =
      n.get_in_range("slip_speed_scale_m_s", m.slip_speed_scale_m_s, 1e-6, 1e6);
  m.slip_accel_scale_m_s2 =
      n.get_in_range("slip_accel_scale_m_s2", m.slip_accel_scale_m_s2, 1e-6, 1e6);
  n.finish();
}

void read_friction_contact(ConfigNode n, FrictionContactSpec& f) {
  n.require_map();
  f.enabled = n.get<bool>("enabled", true);
  f.coulomb_friction = n.get_in_range("coulomb_friction", f.coulomb_friction, 0.0, 100.0);
  f.max_torque_nm = n.get_in_range("max_torque_nm", f.max_torque_nm, 1e-6, 1e6);
  f.gravity_m_s2 = n.get_in_range("gravity_m_s2", f.gravity_m_s2, 1e-3, 1e3);
  f.density_kg_m3 = n.get_in_range("density_kg_m3", f.density_kg_m3, 1e-3, 1e6);
  f.body_cylinder_radius_m =
      n.get_in_range("body_cylinder_radius_m", f.body_cylinder_radius_m, 1e-4, 10.0);
  f.body_cylinder_height_m =
      n.get_in_range("body_cylinder_height_m", f.body_cylinder_height_m, 1e-4, 10.0);
  f.wheel_width_m = n.get_in_range("wheel_width_m", f.wheel_width_m, 1e-4, 10.0);
  f.caster_radius_m = n.get_in_range("caster_radius_m", f.caster_radius_m, 1e-4, 10.0);
  f.caster_offset_m = n.get_in_range("caster_offset_m", f.caster_offset_m, 0.0, 10.0);
  f.casters = n.get_int_in_range("casters", f.casters, 0, 2);
  f.wheel_contact_points = n.get_int_in_range("wheel_contact_points", f.wheel_contact_points, 1, 8);
  f.world_axis_pyramid = n.get<bool>("world_axis_pyramid", f.world_axis_pyramid);
  n.finish();
}

namespace {
constexpr std::size_t kMaxExtendsDepth = 16;

RobotProfile read_profile(ConfigNode root, const std::string& default_name,
                          std::vector<std::string>& chain);

// `extends: NAME`: a name is looked up beside the extending file first, then as any profile
// name (find_profile); a path is relative to the extending file's folder.
std::string resolve_base(ConfigNode& node) {
  const std::string name = node.as<std::string>();
  if (name.empty()) throw node.error("extends: the profile name is empty");
  const fs::path dir = fs::path(node.file()).parent_path();
  std::error_code ec;
  const bool is_path = name.find('/') != std::string::npos || fs::path(name).extension() == ".yaml";
  if (is_path) {
    const fs::path p = fs::path(name).is_absolute() ? fs::path(name) : dir / name;
    if (!fs::is_regular_file(p, ec))
      throw node.error(
          fmt::format("extends: {}: {}", quote_text(p.string()), open_failure_reason(p.string())));
    return p.string();
  }
  const fs::path beside = dir / (name + ".yaml");
  if (fs::is_regular_file(beside, ec)) return beside.string();
  try {
    return find_profile(name);
  } catch (const Error& e) {
    throw node.error(std::string("extends: ") + e.what());
  }
}

RobotProfile read_base(ConfigNode& node, std::vector<std::string>& chain) {
  const std::string file = resolve_base(node);
  std::error_code ec;
  const std::string id = fs::weakly_canonical(file, ec).string();
  if (std::find(chain.begin(), chain.end(), id) != chain.end())
    throw node.error(fmt::format("extends: {} extends itself (through {})", quote_text(file),
                                 quote_text(chain.back())));
  if (chain.size() >= kMaxExtendsDepth)
    throw node.error(fmt::format("extends: more than {} profiles deep", kMaxExtendsDepth));
  chain.push_back(id);
  RobotProfile base =
      read_profile(ConfigNode::load_file(file), fs::path(file).stem().string(), chain);
  chain.pop_back();
  return base;
}

// Reads `root` over `p`: a key given replaces the value it had; without a base every key takes
// the default of docs/robot-profiles.md and the required ones must be given.
RobotProfile read_profile(ConfigNode root, const std::string& default_name,
                          std::vector<std::string>& chain) {
  root.require_map();
  RobotProfile p;
  auto ext = root.find("extends");
  const bool extending = ext.has_value();
  if (extending) p = read_base(*ext, chain);
  p.path = root.file();
  RobotDescription& d = p.description;
  // Required without a base; with one, the base's value is the default.
  const auto need = [extending](ConfigNode& n, const char* key, double current, double lo,
                                double hi) {
    return extending ? n.get_in_range(key, current, lo, hi) : n.get_in_range(key, lo, hi);
  };
  d.name = root.get<std::string>("name", default_name);
  (void)root.find("description");  // free text for people
  if (root.has("control_step_s")) {
    p.control_step_s = root.get_in_range("control_step_s", 1e-5, 1.0);
    p.webots_basic_time_step_ms = p.webots_controller_step_ms = 0.0;
  }
  if (auto w = root.find("webots_step")) {
    // The step a Webots world gives a controller (sim/webots_step.hpp): step(controller_ms) on a
    // basicTimeStep of basic_ms runs whole basic steps.
    if (root.has("control_step_s")) throw w->error("give control_step_s or webots_step, not both");
    w->require_map();
    p.webots_basic_time_step_ms =
        w->get_in_range("basic_time_step_ms", kWebotsDefaultBasicTimeStepMs, 1.0, 1e4);
    p.webots_controller_step_ms = w->get_in_range("controller_step_ms", 1.0, 1e4);
    w->finish();
    p.control_step_s =
        webots_control_period_ms(p.webots_controller_step_ms, p.webots_basic_time_step_ms) / 1000.0;
  }
  d.point_correction_m = root.get_in_range("point_correction_m", d.point_correction_m, 0.0, 1.0);

  if (auto body = extending ? root.find("body") : std::optional<ConfigNode>(root.at("body"))) {
    body->require_map();
    d.body_radius_m = need(*body, "radius_m", d.body_radius_m, 0.001, 10.0);
    d.mass_kg = body->get_in_range("mass_kg", d.mass_kg, 1e-4, 1e4);
    body->finish();
  }
  if (auto wheels =
          extending ? root.find("wheels") : std::optional<ConfigNode>(root.at("wheels"))) {
    wheels->require_map();
    const bool axle_given = wheels->has("axle_m");
    d.wheel_radius_m = need(*wheels, "radius_m", d.wheel_radius_m, 1e-4, 10.0);
    d.axle_length_m = need(*wheels, "axle_m", d.axle_length_m, 1e-3, 10.0);
    // Default: the true axle, this file's when it gives one.
    d.odometry_axle_m = wheels->get_in_range(
        "odometry_axle_m", axle_given || !extending ? d.axle_length_m : d.odometry_axle_m, 1e-3,
        10.0);
    d.max_wheel_speed_rad_s = need(*wheels, "max_speed_rad_s", d.max_wheel_speed_rad_s, 1e-3, 1e5);
    d.max_wheel_accel_rad_s2 =
        need(*wheels, "max_accel_rad_s2", d.max_wheel_accel_rad_s2, 1e-3, 1e7);
    wheels->finish();
  }

  if (auto e = root.find("encoders")) {
    e->require_map();
    EncoderSpec& c = d.encoders;
    c.noise_rad = e->get_in_range("noise_rad", c.noise_rad, 0.0, 10.0);
    const bool res = e->has("resolution_rad"), counts = e->has("counts_per_wheel_turn");
    c.resolution_rad =
        e->get_in_range("resolution_rad", counts ? 0.0 : c.resolution_rad, 0.0, kTwoPi);
    c.counts_per_wheel_turn =
        e->get_in_range("counts_per_wheel_turn", res ? 0.0 : c.counts_per_wheel_turn, 0.0, 1e7);
    c.sampling_period_s = e->get_in_range("sampling_period_s", c.sampling_period_s, 0.0, 3600.0);
    if (c.resolution_rad > 0 && c.counts_per_wheel_turn > 0)
      throw e->error("give resolution_rad or counts_per_wheel_turn, not both");
    e->finish();
  }
  if (auto c = root.find("compass")) {
    c->require_map();
    d.compass.present = c->get<bool>("present", true);
    d.compass.noise = c->get_in_range("noise", d.compass.noise, 0.0, 10.0);
    d.compass.sampling_period_s =
        c->get_in_range("sampling_period_s", d.compass.sampling_period_s, 0.0, 3600.0);
    c->finish();
  }
  if (auto g = root.find("gyro")) {
    g->require_map();
    GyroSpec& y = d.gyro;
    y.present = g->get<bool>("present", true);
    y.noise_density_rad_s_sqrt_hz =
        g->get_in_range("noise_density_rad_s_sqrt_hz", y.noise_density_rad_s_sqrt_hz, 0.0, 10.0);
    y.bias_sigma_rad_s = g->get_in_range("bias_sigma_rad_s", y.bias_sigma_rad_s, 0.0, 100.0);
    y.bias_drift_rad_s_sqrt_s =
        g->get_in_range("bias_drift_rad_s_sqrt_s", y.bias_drift_rad_s_sqrt_s, 0.0, 100.0);
    y.resolution_rad_s = g->get_in_range("resolution_rad_s", y.resolution_rad_s, 0.0, 10.0);
    y.range_rad_s = g->get_in_range("range_rad_s", y.range_rad_s, 0.0, 1e4);
    g->finish();
  }
  const auto motion = root.find("motion_model");
  if (motion) read_motion_model(*motion, d.motion);
  const auto friction = root.find("friction_contact");
  if (friction) read_friction_contact(*friction, d.friction);
  if ((motion || friction) && d.friction.enabled && d.motion.enabled)
    throw(friction ? *friction : *motion)
        .error("friction_contact and motion_model are two wheel-floor models: enable one");
  if (auto g = root.find("gps")) {
    g->require_map();
    d.gps.present = g->get<bool>("present", true);
    d.gps.accuracy_m = g->get_in_range("accuracy_m", d.gps.accuracy_m, 0.0, 1e4);
    d.gps.sampling_period_s =
        g->get_in_range("sampling_period_s", d.gps.sampling_period_s, 0.0, 3600.0);
    g->finish();
  }
  if (auto b = root.find("bumper")) {
    b->require_map();
    d.bumper.present = b->get<bool>("present", true);
    // Without arc_deg: 90 deg, or the base's arc.
    if (b->has("arc_deg") || !extending)
      d.bumper.arc_rad = deg2rad(b->get_in_range("arc_deg", 90.0, 1.0, 360.0));
    b->finish();
  }

  // Sensors are built from the defaults (the base's, then this file's keys over them) and this
  // file's list, or the base's list when this file gives none.
  auto defaults = root.find("distance_sensor_defaults");
  if (defaults) {
    defaults->require_map();
    read_sensor_fields(*defaults, p.sensor_defaults, p.sensor_ring_radius_m);
    defaults->finish();
  }
  const auto list = root.find("distance_sensors");
  if (list) p.sensor_entries = *list;
  if (defaults && !p.sensor_entries)
    throw defaults->error("distance_sensor_defaults without distance_sensors to apply them to");
  if (list || defaults) {
    d.distance_sensors.clear();
    std::set<std::string> names;
    for (const ConfigNode& n : p.sensor_entries->items()) {
      DistanceSensorSpec s = read_sensor(n, p.sensor_defaults, p.sensor_ring_radius_m);
      if (!names.insert(s.name).second)
        throw n.error(fmt::format("duplicate sensor name {}", quote_text(s.name)));
      d.distance_sensors.push_back(std::move(s));
    }
  }
  if (auto list = root.find("lidars")) {
    d.lidars.clear();
    for (const ConfigNode& n : list->items()) d.lidars.push_back(read_lidar(n));
  }
  root.finish();
  return p;
}
}  // namespace

RobotProfile read_robot_profile(ConfigNode root, const std::string& default_name) {
  std::vector<std::string> chain;
  std::error_code ec;
  chain.push_back(fs::weakly_canonical(root.file(), ec).string());
  return read_profile(std::move(root), default_name, chain);
}

RobotProfile parse_robot_profile(const std::string& text, const std::string& name) {
  return read_robot_profile(ConfigNode::parse(text, name), fs::path(name).stem().string());
}

RobotProfile load_robot_profile(const std::string& path) {
  return read_robot_profile(ConfigNode::load_file(path), fs::path(path).stem().string());
}

std::string find_profile(const std::string& name) {
  if (name.empty()) throw Error("robot profile name is empty");
  std::error_code ec;
  if (fs::is_regular_file(name, ec)) return name;
  if (name.find('/') != std::string::npos || fs::path(name).extension() == ".yaml")
    throw Error(name, 0, open_failure_reason(name));
  const std::string file = "profiles/" + name + ".yaml";
  if (auto p = find_data_path(file); p && fs::is_regular_file(*p, ec)) return *p;
  throw Error(
      fmt::format("robot profile '{}' not found: no {} in the current directory, beside "
                  "the executable or in their parents",
                  name, file));
}

RobotProfile load_robot_profile_named(const std::string& name) {
  return load_robot_profile(find_profile(name));
}

}  // namespace swarmmap::sim

#include "runner/scenario.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <limits>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/text.hpp"

namespace swarmmap::runner {

namespace fs = std::filesystem;

namespace {

std::string resolve_path(const std::string& base_dir, const std::string& p) {
  const fs::path path(p);
  if (path.is_absolute() || base_dir.empty()) return path.lexically_normal().string();
  return (fs::path(base_dir) / path).lexically_normal().string();
}

// A profile is a path when it looks like one (a '/' or a .yaml ending), else a profile name.
std::string resolve_profile(const std::string& base_dir, const std::string& p) {
  const bool looks_like_path =
      p.find('/') != std::string::npos || (p.size() > 5 && p.substr(p.size() - 5) == ".yaml");
  return looks_like_path ? resolve_path(base_dir, p) : sim::find_profile(p);
}

ScenarioRobot read_robot(ConfigNode n, std::size_t index, const std::string& base_dir) {
  n.require_map();
  ScenarioRobot r;
  r.name = n.get<std::string>("name", fmt::format("r{}", index));
  r.profile = n.get<std::string>("profile", "thesis-webots");
  try {
    r.loaded = sim::load_robot_profile(resolve_profile(base_dir, r.profile));
  } catch (const Error& e) {
    auto at = n.find("profile");
    throw Error(n.file(), at ? at->line() : n.line(),
                fmt::format("robot '{}': profile '{}': {}", r.name, r.profile, e.what()));
  }
  // The realistic motion model, switched or tuned per robot over what its profile says.
  if (auto m = n.find("motion_model")) sim::read_motion_model(*m, r.loaded.description.motion);
  ConfigNode start = n.at("start");
  r.start_line = start.line();
  if (start.is_scalar()) {
    r.start = start.as<std::string>();
  } else {
    const auto v = start.as_vector<double>();
    if (v.size() != 3) throw start.error("start must be a start name or [x_m, y_m, yaw_rad]");
    r.start_pose = Pose2(v[0], v[1], v[2]);
  }
  r.start_index = n.get_int_in_range("start_index", 0, 0, 1000000);
  n.finish();
  return r;
}

// A path as it is written into scenario.resolved.yaml: absolute, so that the file runs again as
// it is from any directory (the reader resolves a relative path from the file's own directory,
// and the run directory is not where the scenario was).
std::string absolute_path(const std::string& p) {
  return fs::absolute(fs::path(p)).lexically_normal().string();
}

// The world and how it is loaded: `world: PATH` or `world: {file: PATH, size_m: ...}`
// (world::read_world_source), or the older spelling `world: PATH` with `world_bitmap: {size_m,
// resolution_m, boundary}` beside it (still read, never written).
void read_world(ConfigNode& root, const std::string& base_dir, Scenario& s) {
  ConfigNode w = root.at("world");
  auto legacy = root.find("world_bitmap");
  if (!legacy) {
    world::WorldSource src = world::read_world_source(w, base_dir);
    s.world = src.path;
    s.world_load = src.options;
    return;
  }
  if (w.is_map())
    throw legacy->error("give the bitmap's size under world: {file: ..., size_m: [W, H]} only");
  s.world = resolve_path(base_dir, w.as<std::string>());
  if (world::grid_world_kind(s.world) != world::GridWorldKind::Bitmap)
    throw legacy->error("world_bitmap applies to .png/.pgm worlds only");
  legacy->require_map();
  world::bitmap_load_table().read(*legacy, s.world_load);
  legacy->finish();
  const bool size = s.world_load.bitmap_width_m > 0, res = s.world_load.bitmap_resolution_m > 0;
  if (size == res)
    throw legacy->error(size ? "give size_m or resolution_m, not both"
                             : "a bitmap world needs size_m: [W, H] (m) or resolution_m (m/pixel)");
}

// The point map's ring radius and correction default to the profiles'
// (mapping/obstacle_points.hpp): when every robot's profile gives the same value, it is written
// into the settings, so that scenario.resolved.yaml lists it; otherwise each robot's extractor
// takes its own profile's.
void resolve_point_settings(Scenario& s) {
  mapping::ObstaclePointConfig& pc = s.behaviour.mapping.points;
  auto common = [&s](auto per_robot) {
    const double v = per_robot(s.robots[0].loaded.description);
    for (const ScenarioRobot& r : s.robots)
      if (per_robot(r.loaded.description) != v) return std::numeric_limits<double>::quiet_NaN();
    return v;
  };
  if (std::isnan(pc.correction_m))
    pc.correction_m = common([](const RobotDescription& d) { return d.point_correction_m; });
  if (std::isnan(pc.ring_radius_m))
    pc.ring_radius_m = common([](const RobotDescription& d) {
      if (d.distance_sensors.empty()) return 0.0;
      const double r = d.distance_sensors[0].mount.position.norm();
      for (const DistanceSensorSpec& k : d.distance_sensors)
        if (k.mount.position.norm() != r) return std::numeric_limits<double>::quiet_NaN();
      return r;
    });
}

}  // namespace

Scenario parse_scenario(const std::string& text, const std::string& name,
                        const std::string& base_dir, const std::vector<std::string>& overrides,
                        const std::vector<std::string>& flags) {
  ConfigNode parsed = ConfigNode::parse(text, name);
  parsed.require_map();  // the file's own fault, before any flag is applied to it
  YAML::Node tree = parsed.yaml();
  ConfigNode root(tree, name, "");
  for (std::size_t i = 0; i < overrides.size(); ++i) {
    const std::string& o = overrides[i];
    const std::string flag = i < flags.size() ? flags[i] : "--set " + escape_text(o);
    try {
      root.set_origin(apply_override(tree, o), flag);
    } catch (const Error& e) {
      throw Error(fmt::format("{}: {}", flag, e.message()));
    }
  }
  Scenario s;
  s.path = name;
  s.source = tree;
  s.name = root.get<std::string>("name", fs::path(name).stem().string());
  read_world(root, base_dir, s);
  const auto seed = root.get<long long>("seed", 1);
  if (seed < 0) throw root.at("seed").error("seed must be >= 0");
  s.seed = static_cast<std::uint64_t>(seed);
  s.duration_s = root.get_in_range("duration_s", 300.0, 0.0, 1e7);
  s.dt_s = root.get_in_range("dt_s", 0.0, 0.0, 1.0);
  ConfigNode robots = root.at("robots");
  robots.require_sequence(1, 10000);
  const auto items = robots.items();
  for (std::size_t i = 0; i < items.size(); ++i)
    s.robots.push_back(read_robot(items[i], i, base_dir));
  for (std::size_t i = 0; i < s.robots.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (s.robots[i].name == s.robots[j].name)
        throw items[i].error(fmt::format("robot name {} used twice", quote_text(s.robots[i].name)));
  if (auto b = root.find("behaviour")) {
    s.behaviour = agent::read_agent_config(*b, s.duration_s);
  } else {
    s.behaviour.mission = {{agent::MissionPhase::Explore, s.duration_s}};
  }
  if (auto o = root.find("outputs")) {
    o->require_map();
    s.outputs.trajectory_every_steps =
        o->get_int_in_range("trajectory_every_steps", s.outputs.trajectory_every_steps, 1, 1000000);
    s.outputs.collision_episode_gap_s =
        o->get_in_range("collision_episode_gap_s", s.outputs.collision_episode_gap_s, 0.0, 1e6);
    s.outputs.workspace = o->get<bool>("workspace", s.outputs.workspace);
    s.outputs.maps = o->get<bool>("maps", s.outputs.maps);
    s.outputs.map_cell_m = o->get_in_range("map_cell_m", s.outputs.map_cell_m, 1e-3, 10.0);
    s.outputs.node_series = o->get<bool>("node_series", s.outputs.node_series);
    s.outputs.plots = o->get<bool>("plots", s.outputs.plots);
    s.outputs.report = o->get<bool>("report", s.outputs.report);
    s.outputs.robot_files_up_to =
        o->get_int_in_range("robot_files_up_to", s.outputs.robot_files_up_to, 0, 1000000);
    s.outputs.trajectory_max_samples = o->get_int_in_range(
        "trajectory_max_samples", s.outputs.trajectory_max_samples, 1000, 100000000);
    o->finish();
  }
  if (auto sn = root.find("start_noise")) {
    sn->require_map();
    s.start_noise.position_m = sn->get_in_range("position_m", 0.0, 0.0, 1.0);
    s.start_noise.yaw_rad = sn->get_in_range("yaw_rad", 0.0, 0.0, 3.15);
    sn->finish();
  }
  if (auto t = root.find("team")) {
    t->require_map();
    // One table (sim::radio_config_table) for reading, the resolved file and docs/team.md.
    if (auto r = t->find("radio"))
      s.team.radio = sim::radio_config_table().read_map(*r, s.team.radio);
    s.team.protocol = t->get_choice("protocol", s.team.protocol, {"thesis", "dsct"});
    if (auto d = t->find("dsct")) s.team.dsct = team::dsct_config_table().read_map(*d, s.team.dsct);
    if (auto c = t->find("coordination")) {
      s.team.coordination = team::coordination_config_table().read_map(*c, s.team.coordination);
      if (s.team.protocol != "dsct")
        throw c->error("team.coordination needs team.protocol: dsct (the robots' own protocol)");
    }
    if (auto f = t->find("failures")) {
      s.team.failures = team_failures_config_table().read_map(*f, s.team.failures);
      if (s.team.failures.any() && s.team.protocol != "dsct")
        throw f->error("team.failures needs team.protocol: dsct (the robots' own protocol)");
      std::vector<std::string> names;
      for (const ScenarioRobot& r : s.robots) names.push_back(r.name);
      check_team_failures(s.team.failures, s.duration_s, names, f->file());
    }
    // Map merging: keys of the `team` map itself, and team.mlif (one table each).
    // Every key of the merge table acts on the robots' own grids only, so each is refused
    // at its line without dsct (checked once, from the table's rows, for keys added later).
    if (s.team.protocol != "dsct")
      for (const auto& row : team::team_merge_config_table().rows())
        if (auto k = t->find(row.key))
          throw k->error(fmt::format(
              "team.{} needs team.protocol: dsct (the robots' own maps)", row.key));
    team::team_merge_config_table().read(*t, s.team.merge);
    if (auto m = t->find("mlif")) {
      s.team.mlif = team::mlif_config_table().read_map(*m, s.team.mlif);
      if (s.team.mlif.enabled && s.team.protocol != "dsct")
        throw m->error("team.mlif needs team.protocol: dsct (the master's fused grid)");
    }
    if (auto f = t->find("fusion")) {
      f->require_map();
      s.team.merge_cell_m = f->get_in_range("merge_cell_m", s.team.merge_cell_m, 1e-4, 10.0);
      s.team.deadline_s = f->get_in_range("deadline_s", s.team.deadline_s, 0.0, 1e6);
      if (auto p = f->find("position")) {
        p->require_sequence(2, 2);
        const auto v = p->as_vector<double>();
        s.team.fusion_position = Vec2{v[0], v[1]};
      }
      f->finish();
    }
    t->finish();
  }
  root.finish();
  resolve_point_settings(s);
  if (s.dt_s == 0.0)
    s.dt_s = s.robots[0].loaded.control_step_s > 0 ? s.robots[0].loaded.control_step_s : 0.003;
  // The step count is bounded (docs/limits.md): dt_s 1e-300 overflowed it, 1e-9 ran for ever.
  if (!(s.duration_s / s.dt_s <= kMaxRunSteps)) {
    const std::string what = fmt::format(
        "duration_s {:g} / dt_s {:g} is {:.3g} steps, more than the limit of {:g} "
        "(docs/limits.md): lengthen dt_s or shorten the run",
        s.duration_s, s.dt_s, s.duration_s / s.dt_s, kMaxRunSteps);
    if (auto d = root.find("dt_s")) throw d->error(what);
    if (auto d = root.find("duration_s")) throw d->error(what);
    throw Error(name, 0, what);
  }
  return s;
}

Scenario load_scenario(const std::string& path, const std::vector<std::string>& overrides,
                       const std::vector<std::string>& flags) {
  const std::string text = read_file(path);
  return parse_scenario(text, path, fs::path(path).parent_path().string(), overrides, flags);
}

YAML::Node resolved_yaml(const Scenario& s) {
  YAML::Node n;
  n["name"] = s.name;
  // The plain path, or the mapping with the options of a bitmap or Moving AI map.
  n["world"] = world::world_source_yaml({absolute_path(s.world), s.world_load});
  n["seed"] = s.seed;
  n["duration_s"] = s.duration_s;
  n["dt_s"] = s.dt_s;
  for (const ScenarioRobot& r : s.robots) {
    YAML::Node y;
    y["name"] = r.name;
    y["profile"] = r.loaded.path.empty() ? r.profile : absolute_path(r.loaded.path);
    if (r.start_pose) {
      YAML::Node p;
      p.SetStyle(YAML::EmitterStyle::Flow);
      p.push_back(r.start_pose->x());
      p.push_back(r.start_pose->y());
      p.push_back(r.start_pose->yaw);
      y["start"] = p;
    } else {
      y["start"] = r.start;
    }
    y["start_index"] = r.start_index;
    // Written only when on, so runs without it keep their resolved file as it was.
    if (const MotionModelSpec& m = r.loaded.description.motion; m.enabled) {
      YAML::Node mm;
      mm["enabled"] = true;
      mm["wheel_diameter_ratio"] = m.wheel_diameter_ratio;
      mm["axle_scale"] = m.axle_scale;
      mm["slip_variance_m2_per_m"] = m.slip_variance_m2_per_m;
      mm["slip_speed_scale_m_s"] = m.slip_speed_scale_m_s;
      mm["slip_accel_scale_m_s2"] = m.slip_accel_scale_m_s2;
      y["motion_model"] = mm;
    }
    n["robots"].push_back(y);
  }
  n["behaviour"] = agent::to_yaml(s.behaviour);
  n["outputs"]["trajectory_every_steps"] = s.outputs.trajectory_every_steps;
  n["outputs"]["collision_episode_gap_s"] = s.outputs.collision_episode_gap_s;
  n["outputs"]["workspace"] = s.outputs.workspace;
  n["outputs"]["maps"] = s.outputs.maps;
  n["outputs"]["map_cell_m"] = s.outputs.map_cell_m;
  n["outputs"]["node_series"] = s.outputs.node_series;
  n["outputs"]["plots"] = s.outputs.plots;
  n["outputs"]["report"] = s.outputs.report;
  n["outputs"]["robot_files_up_to"] = s.outputs.robot_files_up_to;
  n["outputs"]["trajectory_max_samples"] = s.outputs.trajectory_max_samples;
  n["start_noise"]["position_m"] = s.start_noise.position_m;
  n["start_noise"]["yaw_rad"] = s.start_noise.yaw_rad;
  n["team"]["radio"] = sim::radio_config_table().to_yaml(s.team.radio);
  if (s.team.protocol != "thesis") {  // written when used: the thesis's files stay as they were
    n["team"]["protocol"] = s.team.protocol;
    n["team"]["dsct"] = team::dsct_config_table().to_yaml(s.team.dsct);
    n["team"]["failures"] = team_failures_config_table().to_yaml(s.team.failures);
    n["team"]["coordination"] = team::coordination_config_table().to_yaml(s.team.coordination);
    YAML::Node tn = n["team"];
    team::team_merge_config_table().write(s.team.merge, tn);
    n["team"]["mlif"] = team::mlif_config_table().to_yaml(s.team.mlif);
  }
  n["team"]["fusion"]["merge_cell_m"] = s.team.merge_cell_m;
  n["team"]["fusion"]["deadline_s"] = s.team.deadline_s;
  if (s.team.fusion_position) {
    n["team"]["fusion"]["position"].push_back(s.team.fusion_position->x);
    n["team"]["fusion"]["position"].push_back(s.team.fusion_position->y);
  }
  return n;
}

int trajectory_period_steps(const ScenarioOutputs& o, std::int64_t steps, int robots) {
  const std::int64_t samples = std::max<std::int64_t>(1, steps) * std::max(1, robots);
  const std::int64_t needed =
      (samples + o.trajectory_max_samples - 1) / std::max(1, o.trajectory_max_samples);
  return static_cast<int>(std::clamp<std::int64_t>(
      std::max<std::int64_t>(o.trajectory_every_steps, needed), 1, 1000000000));
}

}  // namespace swarmmap::runner

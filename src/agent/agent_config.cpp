#include "agent/agent_config.hpp"

#include <cmath>
#include <limits>

#include "core/error.hpp"

namespace swarmmap::agent {

namespace {

void read_explorer(ConfigNode n, explore::ThesisExplorerConfig& c) {
  n.require_map();
  n.get_choice("kind", "thesis", {"thesis"});
  c.prototype = n.get_int_in_range("prototype", static_cast<int>(c.prototype), 1, 2) == 1
                    ? explore::ThesisPrototype::One
                    : explore::ThesisPrototype::Two;
  const double inf = std::numeric_limits<double>::infinity();
  c.base_wheel_speed_rad_s =
      n.get_in_range("base_wheel_speed_rad_s", c.base_wheel_speed_rad_s, 1e-6, 1e3);
  c.ramp_start = n.get_in_range("ramp_start", c.ramp_start, 1e-6, 1.0);
  c.ramp_step = n.get_in_range("ramp_step", c.ramp_step, 1e-6, 1.0);
  c.corridor_side_cm = n.get_in_range("corridor_side_cm", c.corridor_side_cm, 1e-6, inf);
  c.ds0_min_corridor_cm = n.get_in_range("ds0_min_corridor_cm", c.ds0_min_corridor_cm, 1e-6, inf);
  c.ds0_min_open_cm = n.get_in_range("ds0_min_open_cm", c.ds0_min_open_cm, 1e-6, inf);
  c.brake_cm = n.get_in_range("brake_cm", c.brake_cm, 0.0, inf);
  c.rear_turn_front_cm = n.get_in_range("rear_turn_front_cm", c.rear_turn_front_cm, 0.0, inf);
  c.tie_break = n.get_choice("tie_break", "literal", {"literal", "random"}) == "random"
                    ? explore::TieBreak::Random
                    : explore::TieBreak::Literal;
  c.start_scan_turns = n.get_int_in_range("start_scan_turns", c.start_scan_turns, 0, 64);
  c.turn_kp = n.get_in_range("turn_kp", c.turn_kp, 1e-9, inf);
  c.turn_ki = n.get_in_range("turn_ki", c.turn_ki, 0.0, inf);
  c.turn_kd = n.get_in_range("turn_kd", c.turn_kd, 0.0, inf);
  c.turn_clamp_rad_s = n.get_in_range("turn_clamp_rad_s", c.turn_clamp_rad_s, 1e-6, 1e3);
  c.turn_tolerance_rad = n.get_in_range("turn_tolerance_rad", c.turn_tolerance_rad, 1e-6, 0.39);
  c.ring_radius_cm = n.get_in_range("ring_radius_cm", c.ring_radius_cm, 0.0, 100.0);
  n.finish();
  explore::validate(c);
}

std::vector<PhaseSpec> read_mission(ConfigNode n, double duration_s) {
  std::vector<PhaseSpec> phases;
  auto phase_named = [](const ConfigNode& at, const std::string& name) {
    const auto p = mission_phase_from(name);
    if (!p) throw at.error("unknown mission phase '" + name + "'");
    if (*p == MissionPhase::Scan)
      throw at.error(
          "mission phase 'scan' is not available (the explorer's start scan is part of "
          "'explore'); phases: explore, share, plan, follow, done");
    return *p;
  };
  const double inf = std::numeric_limits<double>::infinity();
  // Explore lasts the run by default; share and follow have no time limit by default.
  auto default_duration = [&](MissionPhase p) {
    return p == MissionPhase::Share || p == MissionPhase::Follow ? inf : duration_s;
  };
  if (n.is_scalar()) {
    const MissionPhase p = phase_named(n, n.as<std::string>());
    phases.push_back({p, default_duration(p)});
  } else {
    n.require_sequence(1);
    for (ConfigNode item : n.items()) {
      item.require_map();
      const MissionPhase p = phase_named(item, item.get<std::string>("phase"));
      double d = default_duration(p);
      if (item.has("duration_s")) {
        if (p == MissionPhase::Plan || p == MissionPhase::Done)
          throw item.error("phase '" + std::string(to_string(p)) +
                           "' takes no duration_s (plan ends when planned; done lasts)");
        d = item.get_in_range("duration_s", 0.0, 1e9);
      }
      item.finish();
      phases.push_back({p, d});
    }
  }
  return phases;
}

}  // namespace

AgentConfig read_agent_config(ConfigNode node, double duration_s) {
  AgentConfig c;
  node.require_map();
  c.mission = {{MissionPhase::Explore, duration_s}};
  if (auto m = node.find("mission")) c.mission = read_mission(*m, duration_s);
  if (auto e = node.find("explorer")) read_explorer(*e, c.explorer);
  if (auto e = node.find("estimation")) {
    e->require_map();
    c.dead_reckoning =
        e->get_choice("dead_reckoning", "segment", {"segment", "continuous"}) == "continuous"
            ? estimation::DeadReckoningMode::Continuous
            : estimation::DeadReckoningMode::Segment;
    e->finish();
  }
  if (auto m = node.find("mapping")) {
    m->require_map();
    c.point_sensors =
        m->get_choice("sensors", c.point_sensors, {"ds0", "ds024", "ds015", "front5", "all"});
    c.points.ring_radius_m = m->get_in_range("ring_radius_m", c.points.ring_radius_m, 0.0, 1.0);
    c.points.correction_m = m->get_in_range("correction_m", c.points.correction_m, 0.0, 1.0);
    c.points.skip_nothing_seen = m->get<bool>("skip_nothing_seen", c.points.skip_nothing_seen);
    c.points.nothing_seen_margin_m =
        m->get_in_range("nothing_seen_margin_m", c.points.nothing_seen_margin_m, 0.0, 1.0);
    c.point_every_steps = m->get_int_in_range("every_steps", c.point_every_steps, 1, 1000000);
    c.workspace_cell_m = m->get_in_range("cell_m", c.workspace_cell_m, 1e-3, 10.0);
    m->finish();
  }
  c.points.sensors = mapping::sensor_subset(c.point_sensors);
  if (auto n = node.find("navigation")) c.navigation = read_navigator_config(*n);
  if (auto g = node.find("goal")) c.goal = read_goal_spec(*g);
  node.finish();
  return c;
}

YAML::Node to_yaml(const AgentConfig& c) {
  YAML::Node n;
  for (const PhaseSpec& p : c.mission) {
    YAML::Node item;
    item["phase"] = to_string(p.phase);
    if (std::isfinite(p.duration_s) && p.phase != MissionPhase::Plan &&
        p.phase != MissionPhase::Done)
      item["duration_s"] = p.duration_s;
    n["mission"].push_back(item);
  }
  const auto& e = c.explorer;
  YAML::Node x;
  x["kind"] = "thesis";
  x["prototype"] = static_cast<int>(e.prototype);
  x["base_wheel_speed_rad_s"] = e.base_wheel_speed_rad_s;
  x["ramp_start"] = e.ramp_start;
  x["ramp_step"] = e.ramp_step;
  x["corridor_side_cm"] = e.corridor_side_cm;
  x["ds0_min_corridor_cm"] = e.ds0_min_corridor_cm;
  x["ds0_min_open_cm"] = e.ds0_min_open_cm;
  x["brake_cm"] = e.brake_cm;
  x["rear_turn_front_cm"] = e.rear_turn_front_cm;
  x["tie_break"] = e.tie_break == explore::TieBreak::Random ? "random" : "literal";
  x["start_scan_turns"] = e.start_scan_turns;
  x["turn_kp"] = e.turn_kp;
  x["turn_ki"] = e.turn_ki;
  x["turn_kd"] = e.turn_kd;
  x["turn_clamp_rad_s"] = e.turn_clamp_rad_s;
  x["turn_tolerance_rad"] = e.turn_tolerance_rad;
  x["ring_radius_cm"] = e.ring_radius_cm;
  n["explorer"] = x;
  n["estimation"]["dead_reckoning"] =
      c.dead_reckoning == estimation::DeadReckoningMode::Continuous ? "continuous" : "segment";
  YAML::Node m;
  m["sensors"] = c.point_sensors;
  m["ring_radius_m"] = c.points.ring_radius_m;
  m["correction_m"] = c.points.correction_m;
  m["skip_nothing_seen"] = c.points.skip_nothing_seen;
  m["nothing_seen_margin_m"] = c.points.nothing_seen_margin_m;
  m["every_steps"] = c.point_every_steps;
  m["cell_m"] = c.workspace_cell_m;
  n["mapping"] = m;
  n["navigation"] = to_yaml(c.navigation);
  n["goal"] = to_yaml(c.goal);
  return n;
}

}  // namespace swarmmap::agent

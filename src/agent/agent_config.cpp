#include "agent/agent_config.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "core/text.hpp"

namespace swarmmap::agent {

namespace {

std::vector<PhaseSpec> read_mission(ConfigNode n, double duration_s) {
  std::vector<PhaseSpec> phases;
  auto phase_named = [](const ConfigNode& at, const std::string& name) {
    const auto p = mission_phase_from(name);
    if (!p) throw at.error(fmt::format("unknown mission phase {}", quote_text(name)));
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
  auto explorer_node = node.find("explorer");
  if (explorer_node) c.explorer = explore::read_explorer_config(*explorer_node);
  auto estimation_node = node.find("estimation");
  if (estimation_node) c.estimation = estimation::read_estimation_config(*estimation_node);
  if (auto m = node.find("mapping")) c.mapping = mapping::read_map_config(*m);
  // SLAM builds the robot's map from its keyframe scans, into the occupancy grid.
  if (c.estimation.kind == "slam" && c.mapping.kind != "occupancy_grid")
    throw estimation_node->error(
        "estimation kind 'slam' needs behaviour.mapping.kind: occupancy_grid (got '" +
        c.mapping.kind + "')");
  // The frontier explorer reads free space, which only the occupancy grid keeps.
  if (c.explorer.kind == "frontier" && c.mapping.kind != "occupancy_grid")
    throw explorer_node->error(
        "explorer kind 'frontier' needs behaviour.mapping.kind: occupancy_grid (got '" +
        c.mapping.kind + "')");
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
  n["explorer"] = explore::to_yaml(c.explorer);
  n["estimation"] = estimation::to_yaml(c.estimation);
  n["mapping"] = mapping::to_yaml(c.mapping);
  n["navigation"] = to_yaml(c.navigation);
  n["goal"] = to_yaml(c.goal);
  return n;
}

}  // namespace swarmmap::agent

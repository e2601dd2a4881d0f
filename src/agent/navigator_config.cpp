#include "agent/navigator_config.hpp"

#include <limits>

#include "control/follower_factory.hpp"

namespace swarmmap::agent {

NavigatorConfig read_navigator_config(ConfigNode n) {
  NavigatorConfig c;
  n.require_map();
  const double inf = std::numeric_limits<double>::infinity();
  c.controller = n.get_choice("controller", c.controller, control::follower_names());
  c.final_pose_approach = n.get<bool>("final_pose_approach", c.final_pose_approach);
  c.max_replans = n.get_int_in_range("max_replans", c.max_replans, 0, 1000);
  c.goal_tolerance_m = n.get_in_range("goal_tolerance_m", c.goal_tolerance_m, 1e-3, 10.0);
  c.disc_margin_m = n.get_in_range("disc_margin_m", c.disc_margin_m, 0.0, 10.0);
  c.stop_distance_m = n.get_in_range("stop_distance_m", c.stop_distance_m, 0.0, 10.0);
  c.wait_s = n.get_in_range("wait_s", c.wait_s, 0.0, 3600.0);
  c.backoff_s = n.get_in_range("backoff_s", c.backoff_s, 0.0, 60.0);
  c.backoff_speed_rad_s = n.get_in_range("backoff_speed_rad_s", c.backoff_speed_rad_s, 0.0, 1e3);
  c.replan_progress_m = n.get_in_range("replan_progress_m", c.replan_progress_m, 0.0, 10.0);
  c.max_blocked_s = n.get_in_range("max_blocked_s", c.max_blocked_s, 0.0, 36000.0);
  c.cruise_wheel_speed_rad_s =
      n.get_in_range("cruise_wheel_speed_rad_s", c.cruise_wheel_speed_rad_s, 0.0, 1e3);
  c.rotate_in_place_rad = n.get_in_range("rotate_in_place_rad", c.rotate_in_place_rad, 0.0, 3.2);
  c.rotate_done_rad = n.get_in_range("rotate_done_rad", c.rotate_done_rad, 0.01, 3.2);
  c.rotate_lookahead_m = n.get_in_range("rotate_lookahead_m", c.rotate_lookahead_m, 0.0, 10.0);
  c.rotate_wheel_speed_rad_s =
      n.get_in_range("rotate_wheel_speed_rad_s", c.rotate_wheel_speed_rad_s, 0.01, 1e3);
  if (c.rotate_in_place_rad > 0 && c.rotate_done_rad >= c.rotate_in_place_rad)
    throw n.error("rotate_done_rad must be below rotate_in_place_rad");
  RoutePlanningConfig& p = c.planning;
  p.cell_m = n.get_in_range("cell_m", p.cell_m, 1e-3, 10.0);
  if (auto a = n.find("algorithm")) {
    const auto name = a->as<std::string>();
    const auto alg = planning::parse_algorithm(name);
    if (!alg) throw a->error(planning::unknown_algorithm_message(name));
    p.algorithm = *alg;
  }
  if (auto k = n.find("connectivity")) {
    const int v = k->as<int>();
    if (v != 4 && v != 8) throw k->error("connectivity must be 4 or 8");
    p.connectivity = v == 4 ? planning::Connectivity::Four : planning::Connectivity::Eight;
  }
  p.thesis_start_shift = n.get<bool>("thesis_start_shift", p.thesis_start_shift);
  p.robot_radius_m = n.get_in_range("robot_radius_m", p.robot_radius_m, 0.0, 10.0);
  p.inflation_radius_m = n.get_in_range("inflation_radius_m", p.inflation_radius_m, 0.0, 10.0);
  p.cost_scaling = n.get_in_range("cost_scaling", p.cost_scaling, 0.0, inf);
  p.cost_weight = n.get_in_range("cost_weight", p.cost_weight, 0.0, inf);
  p.smooth = n.get<bool>("smooth", p.smooth);
  p.margin_m = n.get_in_range("margin_m", p.margin_m, 0.0, 100.0);
  p.avoid_unknown = n.get<bool>("avoid_unknown", p.avoid_unknown);
  n.finish();
  return c;
}

YAML::Node to_yaml(const NavigatorConfig& c) {
  YAML::Node n;
  n["controller"] = c.controller;
  n["final_pose_approach"] = c.final_pose_approach;
  n["max_replans"] = c.max_replans;
  n["goal_tolerance_m"] = c.goal_tolerance_m;
  n["disc_margin_m"] = c.disc_margin_m;
  n["stop_distance_m"] = c.stop_distance_m;
  n["wait_s"] = c.wait_s;
  n["backoff_s"] = c.backoff_s;
  n["backoff_speed_rad_s"] = c.backoff_speed_rad_s;
  n["replan_progress_m"] = c.replan_progress_m;
  n["max_blocked_s"] = c.max_blocked_s;
  n["cruise_wheel_speed_rad_s"] = c.cruise_wheel_speed_rad_s;
  n["rotate_in_place_rad"] = c.rotate_in_place_rad;
  n["rotate_done_rad"] = c.rotate_done_rad;
  n["rotate_lookahead_m"] = c.rotate_lookahead_m;
  n["rotate_wheel_speed_rad_s"] = c.rotate_wheel_speed_rad_s;
  const RoutePlanningConfig& p = c.planning;
  n["cell_m"] = p.cell_m;
  n["algorithm"] = planning::to_string(p.algorithm);
  n["connectivity"] = p.connectivity == planning::Connectivity::Four ? 4 : 8;
  n["thesis_start_shift"] = p.thesis_start_shift;
  n["robot_radius_m"] = p.robot_radius_m;
  n["inflation_radius_m"] = p.inflation_radius_m;
  n["cost_scaling"] = p.cost_scaling;
  n["cost_weight"] = p.cost_weight;
  n["smooth"] = p.smooth;
  n["margin_m"] = p.margin_m;
  n["avoid_unknown"] = p.avoid_unknown;
  return n;
}

GoalSpec read_goal_spec(ConfigNode n) {
  GoalSpec g;
  g.line = n.line();
  if (n.is_scalar()) {
    g.name = n.as<std::string>();
    if (g.name.empty()) throw n.error("empty goal name");
    return g;
  }
  n.require_map();
  g.name = n.get<std::string>("at", "");
  if (auto c = n.find("center")) {
    c->require_sequence(2, 2);
    const auto v = c->as_vector<double>();
    g.center = Vec2{v[0], v[1]};
  }
  if (g.name.empty() == !g.center.has_value())
    throw n.error("a goal is `at: start|NAME` or `center: [x_m, y_m]`, one of the two");
  if (n.has("radius")) g.radius_m = n.get_in_range("radius", 0.0, 1e3);
  n.finish();
  return g;
}

YAML::Node to_yaml(const GoalSpec& g) {
  YAML::Node n;
  if (g.center) {
    n["center"].push_back(g.center->x);
    n["center"].push_back(g.center->y);
  } else {
    n["at"] = g.name;
  }
  if (g.radius_m) n["radius"] = *g.radius_m;
  return n;
}

}  // namespace swarmmap::agent

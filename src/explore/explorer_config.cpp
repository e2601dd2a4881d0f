#include "explore/explorer_config.hpp"

#include <fmt/format.h>

#include <limits>

#include "core/config_table.hpp"
#include "core/kind_registry.hpp"
#include "explore/explorer_registry.hpp"

namespace swarmmap::explore {

namespace {
const ConfigTable<ThesisExplorerConfig>& thesis_table() {
  static const ConfigTable<ThesisExplorerConfig> t = [] {
    const double inf = std::numeric_limits<double>::infinity();
    ConfigTable<ThesisExplorerConfig> x;
    x.custom(
        "prototype", "1 | 2", "the thesis's prototype 1 (9.1) or 2 (9.2, emergency brake)",
        [](ConfigNode& n, ThesisExplorerConfig& c) {
          c.prototype = n.get_int_in_range("prototype", static_cast<int>(c.prototype), 1, 2) == 1
                            ? ThesisPrototype::One
                            : ThesisPrototype::Two;
        },
        [](const ThesisExplorerConfig& c, YAML::Node& n) {
          n["prototype"] = static_cast<int>(c.prototype);
        });
    x.number(
        "base_wheel_speed_rad_s", [](auto& c) -> auto& { return c.base_wheel_speed_rad_s; }, 1e-6,
        1e3, "wheel speed of straight segments (rad/s); also the route follower's cruise limit");
    x.number(
        "ramp_start", [](auto& c) -> auto& { return c.ramp_start; }, 1e-6, 1.0,
        "first fraction of the base speed");
    x.number(
        "ramp_step", [](auto& c) -> auto& { return c.ramp_step; }, 1e-6, 1.0,
        "fraction added per step up to 1");
    x.number(
        "corridor_side_cm", [](auto& c) -> auto& { return c.corridor_side_cm; }, 1e-6, inf,
        "ds_2 and ds_4 below this: a corridor (cm)");
    x.number(
        "ds0_min_corridor_cm", [](auto& c) -> auto& { return c.ds0_min_corridor_cm; }, 1e-6, inf,
        "keep driving in a corridor while ds_0 exceeds this (cm)");
    x.number(
        "ds0_min_open_cm", [](auto& c) -> auto& { return c.ds0_min_open_cm; }, 1e-6, inf,
        "keep driving in the open while ds_0 exceeds this (cm)");
    x.number(
        "ds0_min_mixed_cm", [](auto& c) -> auto& { return c.ds0_min_mixed_cm; }, 1e-6, inf,
        "one side below corridor_side_cm, the other not (undefined at l.886): 100 reads it as "
        "open (the code's reading), 30 as a corridor (cm)");
    x.number(
        "brake_cm", [](auto& c) -> auto& { return c.brake_cm; }, 0.0, inf,
        "prototype 2: brake when ds_0, ds_1 or ds_5 is at most this (cm)");
    x.number(
        "rear_turn_front_cm", [](auto& c) -> auto& { return c.rear_turn_front_cm; }, 0.0, inf,
        "prototype 2: turn 180 deg when ds_3 is largest and ds_0 below this (cm); prototype 1 "
        "uses it only with p1_rear_turn_front_limit or p1_dead_end_stop");
    x.flag(
        "p1_rear_turn_front_limit", [](auto& c) -> auto& { return c.p1_rear_turn_front_limit; },
        "prototype 1: the 180 deg turn also needs ds_0 < rear_turn_front_cm (prototype 2's code; "
        "false = l.897/l.899 literally)");
    x.flag(
        "p1_dead_end_stop", [](auto& c) -> auto& { return c.p1_dead_end_stop; },
        "prototype 1: also stop when ds_3 is largest and ds_0 < rear_turn_front_cm (not in 9.1)");
    x.choice(
        "tie_break", [](auto& c) -> auto& { return c.tie_break; },
        std::vector<std::pair<std::string, TieBreak>>{{"literal", TieBreak::Literal},
                                                      {"random", TieBreak::Random}},
        "prototype 2's ds_1 == ds_5: turn right (the code) or at random");
    x.integer(
        "start_scan_turns", [](auto& c) -> auto& { return c.start_scan_turns; }, 0, 64,
        "45 deg turns in place at the start");
    x.number(
        "turn_kp", [](auto& c) -> auto& { return c.turn_kp; }, 1e-9, inf, "turn PID gain");
    x.number(
        "turn_ki", [](auto& c) -> auto& { return c.turn_ki; }, 0.0, inf, "turn PID gain");
    x.number(
        "turn_kd", [](auto& c) -> auto& { return c.turn_kd; }, 0.0, inf, "turn PID gain");
    x.number(
        "turn_clamp_rad_s", [](auto& c) -> auto& { return c.turn_clamp_rad_s; }, 1e-6, 1e3,
        "wheel speed limit while turning (rad/s)");
    x.number(
        "turn_tolerance_rad", [](auto& c) -> auto& { return c.turn_tolerance_rad; }, 1e-6, 0.39,
        "a turn is done within this of its heading (rad)");
    x.number(
        "ring_radius_cm", [](auto& c) -> auto& { return c.ring_radius_cm; }, 0.0, 100.0,
        "added to sensor distances for the rules (cm)");
    return x;
  }();
  return t;
}
}  // namespace

void read_thesis_explorer_keys(ConfigNode& n, ExplorerConfig& c) {
  thesis_table().read(n, c.thesis);
}
void write_thesis_explorer_keys(const ExplorerConfig& c, YAML::Node& n) {
  thesis_table().write(c.thesis, n);
}
std::string thesis_explorer_keys_markdown() {
  return thesis_table().markdown(ThesisExplorerConfig{}, "explorer.");
}

void read_frontier_explorer_keys(ConfigNode& n, ExplorerConfig& c) {
  c.frontier = read_frontier_explorer_config(n);
}
void write_frontier_explorer_keys(const ExplorerConfig& c, YAML::Node& n) {
  const YAML::Node f = write_frontier_explorer_config(c.frontier);
  for (const auto& kv : f)
    if (kv.first.as<std::string>() != "kind") n[kv.first.as<std::string>()] = kv.second;
}
std::string frontier_explorer_keys_markdown() {
  std::string md = "| key | default | values | meaning |\n|---|---|---|---|\n";
  for (const FrontierConfigKey& k : frontier_explorer_config_keys())
    md += fmt::format("| `explorer.{}` | {} | {} | {} |\n", k.key, k.default_value, k.range, k.doc);
  return md;
}

ExplorerConfig read_explorer_config(ConfigNode n) {
  ExplorerConfig c;
  n.require_map();
  std::vector<std::string> names;
  for (const ExplorerKind& k : explorer_kinds()) names.push_back(k.name);
  c.kind = n.get_choice("kind", c.kind, names);
  kind_named(explorer_kinds(), c.kind, "explorer").read(n, c);
  n.finish();
  validate(c.thesis);
  return c;
}

YAML::Node to_yaml(const ExplorerConfig& c) {
  YAML::Node n;
  n["kind"] = c.kind;
  if (const ExplorerKind* kind = find_kind(explorer_kinds(), c.kind)) kind->write(c, n);
  return n;
}

std::string explorer_keys_markdown() {
  std::string md;
  for (const ExplorerKind& k : explorer_kinds())
    md += fmt::format("Kind `{}`: {}.\n\n{}\n", k.name, k.meaning, k.keys_markdown());
  return md;
}

}  // namespace swarmmap::explore

#include "runner/team_failures.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"

namespace swarmmap::runner {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kMaxTime = 1e7;  // the longest duration_s a scenario may have

const ConfigTable<RobotDeathConfig>& robot_death_table() {
  static const ConfigTable<RobotDeathConfig> table = [] {
    ConfigTable<RobotDeathConfig> t;
    t.custom(
         "robot", "a robot name", "the robot that dies (\"\": off)",
         [](ConfigNode& n, RobotDeathConfig& c) { c.robot = n.get<std::string>("robot", c.robot); },
         [](const RobotDeathConfig& c, YAML::Node& n) { n["robot"] = c.robot; })
        .number(
            "at_s", [](auto& c) -> auto& { return c.at_s; }, -1.0, kMaxTime,
            "it stops moving and talking at this time (s); -1: off")
        .number(
            "back_at_s", [](auto& c) -> auto& { return c.back_at_s; }, -1.0, kMaxTime,
            "it comes back at this time (s), resuming where it stopped; -1: never");
    return t;
  }();
  return table;
}

const ConfigTable<MasterKillConfig>& master_kill_table() {
  static const ConfigTable<MasterKillConfig> table = [] {
    ConfigTable<MasterKillConfig> t;
    t.number(
         "at_s", [](auto& c) -> auto& { return c.at_s; }, -1.0, kMaxTime,
         "the robot that is master at this time dies (s); -1: off")
        .number(
            "back_at_s", [](auto& c) -> auto& { return c.back_at_s; }, -1.0, kMaxTime,
            "it comes back at this time (s); -1: never");
    return t;
  }();
  return table;
}

const ConfigTable<RadioDegradedConfig>& radio_degraded_table() {
  static const ConfigTable<RadioDegradedConfig> table = [] {
    ConfigTable<RadioDegradedConfig> t;
    t.number(
         "from_s", [](auto& c) -> auto& { return c.from_s; }, -1.0, kMaxTime,
         "the radio is degraded from this time (s); -1: off")
        .number(
            "to_s", [](auto& c) -> auto& { return c.to_s; }, -1.0, kMaxTime, "until this time (s)")
        .number(
            "loss_probability", [](auto& c) -> auto& { return c.loss_probability; }, -1.0, 1.0,
            "the loss probability meanwhile; -1: unchanged")
        .number(
            "range_m", [](auto& c) -> auto& { return c.range_m; }, -1.0, kInf,
            "the range meanwhile (m); -1: unchanged");
    return t;
  }();
  return table;
}

const ConfigTable<PartitionConfig>& partition_table() {
  static const ConfigTable<PartitionConfig> table = [] {
    ConfigTable<PartitionConfig> t;
    t.number(
         "from_s", [](auto& c) -> auto& { return c.from_s; }, -1.0, kMaxTime,
         "the team is split in two from this time (s); -1: off")
        .number(
            "to_s", [](auto& c) -> auto& { return c.to_s; }, -1.0, kMaxTime, "until this time (s)")
        .custom(
            "group", "a list of robot names",
            "one side of the partition; the other robots are the other side (out of range of "
            "each other meanwhile)",
            [](ConfigNode& n, PartitionConfig& c) {
              if (auto g = n.find("group")) {
                g->require_sequence();
                c.group = g->as_vector<std::string>();
              }
            },
            [](const PartitionConfig& c, YAML::Node& n) {
              n["group"] = YAML::Node(YAML::NodeType::Sequence);
              for (const std::string& r : c.group) n["group"].push_back(r);
            });
    return t;
  }();
  return table;
}

// A sub-map row: read with its table (its line kept for the run's checks), written whole.
template <typename T, typename Get>
void sub_row(ConfigTable<TeamFailuresConfig>& t, const std::string& key,
             const ConfigTable<T>& (*table)(), Get get, const std::string& meaning) {
  t.custom(
      key, "map", meaning,
      [key, table, get](ConfigNode& n, TeamFailuresConfig& c) {
        if (auto m = n.find(key)) {
          auto& v = get(c);
          v = table().read_map(*m, v);
          v.line = m->line();
        }
      },
      [key, table, get](const TeamFailuresConfig& c, YAML::Node& n) {
        n[key] = table().to_yaml(get(c));
      });
}

}  // namespace

const ConfigTable<TeamFailuresConfig>& team_failures_config_table() {
  static const ConfigTable<TeamFailuresConfig> table = [] {
    ConfigTable<TeamFailuresConfig> t;
    sub_row(
        t, "robot_dies", &robot_death_table, [](auto& c) -> auto& { return c.robot_dies; },
        "a robot dies (keys robot, at_s, back_at_s)");
    sub_row(
        t, "master_killed", &master_kill_table, [](auto& c) -> auto& { return c.master_killed; },
        "the master dies (keys at_s, back_at_s)");
    sub_row(
        t, "radio_degraded", &radio_degraded_table,
        [](auto& c) -> auto& { return c.radio_degraded; },
        "the radio degraded in a window (keys from_s, to_s, loss_probability, range_m)");
    sub_row(
        t, "partition", &partition_table, [](auto& c) -> auto& { return c.partition; },
        "two groups out of range in a window (keys from_s, to_s, group)");
    return t;
  }();
  return table;
}

std::string team_failures_markdown() {
  std::string md;
  const auto add = [&md](const std::string& table) {
    if (md.empty()) {
      md = table;
      return;
    }
    md += table.substr(table.find('\n', table.find('\n') + 1) + 1);  // without the header
  };
  add(robot_death_table().markdown({}, "team.failures.robot_dies."));
  add(master_kill_table().markdown({}, "team.failures.master_killed."));
  add(radio_degraded_table().markdown({}, "team.failures.radio_degraded."));
  add(partition_table().markdown({}, "team.failures.partition."));
  return md;
}

int robot_index(const std::vector<std::string>& robots, const std::string& name) {
  const auto it = std::find(robots.begin(), robots.end(), name);
  return it == robots.end() ? -1 : static_cast<int>(it - robots.begin());
}

void check_team_failures(const TeamFailuresConfig& f, double duration_s,
                         const std::vector<std::string>& robots, const std::string& file) {
  const auto time = [&](double v, const char* key, int line) {
    if (v == -1.0) return;
    if (v < 0 || v > duration_s)
      throw Error(
          file, line,
          fmt::format("team.failures.{} {} s is outside the run [0, {} s]", key, v, duration_s));
  };
  const auto robot = [&](const std::string& name, const char* key, int line) {
    if (robot_index(robots, name) < 0)
      throw Error(file, line,
                  fmt::format("team.failures.{}: no robot '{}' (robots: {})", key, name,
                              fmt::join(robots, ", ")));
  };
  const auto back = [&](double at, double back_at, const char* key, int line) {
    if (back_at != -1.0 && !(at >= 0 && back_at > at))
      throw Error(file, line,
                  fmt::format("team.failures.{}.back_at_s {} s must come after at_s ({} s)", key,
                              back_at, at));
  };
  const auto window = [&](double from, double to, const char* key, int line) {
    time(from, key, line);
    time(to, key, line);
    if ((from == -1.0) != (to == -1.0) || (from != -1.0 && !(from < to)))
      throw Error(file, line,
                  fmt::format("team.failures.{}: from_s ({}) and to_s ({}) must both be set, "
                              "from_s < to_s",
                              key, from, to));
  };
  const RobotDeathConfig& d = f.robot_dies;
  time(d.at_s, "robot_dies.at_s", d.line);
  time(d.back_at_s, "robot_dies.back_at_s", d.line);
  back(d.at_s, d.back_at_s, "robot_dies", d.line);
  if (!d.robot.empty()) robot(d.robot, "robot_dies.robot", d.line);
  if (d.robot.empty() != (d.at_s == -1.0))
    throw Error(file, d.line, "team.failures.robot_dies needs both robot and at_s");
  const MasterKillConfig& m = f.master_killed;
  time(m.at_s, "master_killed.at_s", m.line);
  time(m.back_at_s, "master_killed.back_at_s", m.line);
  back(m.at_s, m.back_at_s, "master_killed", m.line);
  const RadioDegradedConfig& r = f.radio_degraded;
  window(r.from_s, r.to_s, "radio_degraded", r.line);
  if (r.range_m < 0 && r.range_m != -1.0)
    throw Error(file, r.line, "team.failures.radio_degraded.range_m must be -1 or >= 0");
  if (r.loss_probability < 0 && r.loss_probability != -1.0)
    throw Error(file, r.line,
                "team.failures.radio_degraded.loss_probability must be -1 or in [0, 1]");
  const PartitionConfig& p = f.partition;
  window(p.from_s, p.to_s, "partition", p.line);
  for (const std::string& g : p.group) robot(g, "partition.group", p.line);
  if (p.from_s >= 0 && (p.group.empty() || p.group.size() >= robots.size()))
    throw Error(file, p.line,
                "team.failures.partition.group must name some of the robots, not none or all");
}

}  // namespace swarmmap::runner

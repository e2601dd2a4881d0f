// Failures injected into a team run on purpose (issue 12 section 5), read from the scenario's
// `team.failures` with one table per failure (team_failures_config_table: reading,
// scenario.resolved.yaml and docs/team.md come from it):
// - robot_dies: a robot stops moving and talking at at_s, and optionally comes back at back_at_s
//   (its brain and protocol state resume where they stopped: a robot that was switched off);
// - master_killed: whichever robot is master at at_s dies (optionally back at back_at_s);
// - radio_degraded: between from_s and to_s the radio's loss probability and/or range change;
// - partition: between from_s and to_s the robots of `group` and the others are out of range.
// A time of -1 leaves that failure off. check_team_failures rejects times outside [0, duration]
// and unknown robot names (file and line). The schedule (TeamFailureSchedule) says at each step
// who is dead and what the radio is; the run logs every change as an event.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/config_table.hpp"

namespace swarmmap::runner {

struct RobotDeathConfig {
  std::string robot;        ///< "" off
  double at_s = -1.0;       ///< dies (s); -1 off
  double back_at_s = -1.0;  ///< comes back (s); -1 never
  int line = 0;             ///< of the map in the scenario (for errors)
};
struct MasterKillConfig {
  double at_s = -1.0;
  double back_at_s = -1.0;
  int line = 0;
};
struct RadioDegradedConfig {
  double from_s = -1.0, to_s = -1.0;  ///< -1 off
  double loss_probability = -1.0;     ///< in the window; -1 unchanged
  double range_m = -1.0;              ///< in the window (m); -1 unchanged
  int line = 0;
};
struct PartitionConfig {
  double from_s = -1.0, to_s = -1.0;  ///< -1 off
  std::vector<std::string> group;     ///< one side; the other robots are the other side
  int line = 0;
};

struct TeamFailuresConfig {
  RobotDeathConfig robot_dies;
  MasterKillConfig master_killed;
  RadioDegradedConfig radio_degraded;
  PartitionConfig partition;
  bool any() const {
    return robot_dies.at_s >= 0 || master_killed.at_s >= 0 || radio_degraded.from_s >= 0 ||
           partition.from_s >= 0;
  }
};

const ConfigTable<TeamFailuresConfig>& team_failures_config_table();
/// Every key of team.failures (the four sub-maps' tables) as one markdown table, for docs/team.md.
std::string team_failures_markdown();

/// The checks that need the run (its duration and robots): every time set in [0, duration_s],
/// a come-back after its death, windows with from < to, robot names of the scenario, and at
/// least one failure's setting per failure. Throws Error(file, line, ...).
void check_team_failures(const TeamFailuresConfig& f, double duration_s,
                         const std::vector<std::string>& robots, const std::string& file);

/// Robot index of a name (-1 unknown).
int robot_index(const std::vector<std::string>& robots, const std::string& name);

}  // namespace swarmmap::runner

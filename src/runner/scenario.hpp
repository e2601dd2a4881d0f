// A scenario: which world, which robots (profile, start), what their brains do, for how long,
// with which seed, and what to record. Read strictly from YAML (docs/scenarios.md): every key has
// a default or is required, an unknown key or a bad value is an Error naming file, line and key.
// `--set KEY=VALUE` overrides are applied to the YAML tree before it is read, so they are checked
// the same way. Paths inside a scenario are relative to the scenario file.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "agent/agent_config.hpp"
#include "core/pose2.hpp"
#include "runner/team_failures.hpp"
#include "sim/radio_medium.hpp"
#include "sim/robot_profile.hpp"
#include "team/dsct.hpp"
#include "team/frontier_coordination.hpp"
#include "team/team_merge_settings.hpp"
#include "world/load_world.hpp"

namespace swarmmap::runner {

struct ScenarioRobot {
  std::string name;                 ///< "r0"
  std::string profile;              ///< as written (a profile name or a path)
  sim::RobotProfile loaded;         ///< the profile read
  std::string start;                ///< a start name of the world, or "" when given as a pose
  int start_index = 0;              ///< which pose of a multi-pose start set
  std::optional<Pose2> start_pose;  ///< explicit [x, y, yaw_rad]
  int start_line = 0;               ///< the scenario line of its `start` (for errors)
};

struct ScenarioOutputs {
  int trajectory_every_steps = 10;       ///< trajectory.csv sample period (steps)
  double collision_episode_gap_s = 1.0;  ///< see docs/metrics.md
  bool workspace = true;                 ///< workspace_<robot>.csv and points_<robot>.csv
  bool maps = true;                      ///< map_<robot>.pgm/.yaml, map_team (ROS map_server)
  double map_cell_m = 0.05;              ///< their cell (m)
  bool node_series = true;               ///< nodes_<robot>.csv
  bool plots = true;                     ///< plots/*.png
  bool report = true;                    ///< report.html (with the plots when they are on)
  /// Per-robot map files (map_<robot>.pgm/.yaml) and per-robot plots are written for teams of
  /// up to this many robots; a larger team writes them only when this is raised to its size.
  int robot_files_up_to = 16;
  /// At most this many trajectory samples (all robots together) are kept and written: a run
  /// that would take more samples them every ceil(steps * robots / this) steps instead.
  int trajectory_max_samples = 2000000;
};

/// The most simulation steps a run may take (duration_s / dt_s): at a 3 ms step, 35 days of
/// simulated time; a larger count is refused when the scenario is read.
inline constexpr double kMaxRunSteps = 1e9;
/// The most cells an output map (map_<robot>.pgm, map_team.pgm: the world's bounds over
/// outputs.map_cell_m) may have: 256 Mi cells, a 256 MB PGM. A run is refused before it starts.
inline constexpr double kMaxOutputMapCells = 268435456.0;

/// The trajectory sample period a run uses (steps): trajectory_every_steps, lengthened so that
/// `steps` steps of `robots` robots keep at most trajectory_max_samples samples.
int trajectory_period_steps(const ScenarioOutputs& o, std::int64_t steps, int robots);

/// The team's communication (docs/scenarios.md): the radio between robots and the fusion node,
/// and the fusion node itself. A fusion node exists when the mission has a `share` phase.
struct ScenarioTeam {
  sim::RadioConfig radio;               ///< defaults reach everywhere at once (Webots's channel)
  double merge_cell_m = 0.01;           ///< the fusion node keeps one point per cell (m)
  double deadline_s = 30.0;             ///< answer this long after the first report anyway (s)
  std::optional<Vec2> fusion_position;  ///< where the node stands (m); default: world centre
  /// thesis: the fusion node of a `share` phase (the default); dsct: every robot's brain runs
  /// the DSCT protocol and shares its occupancy grid with the elected master (docs/team.md).
  std::string protocol = "thesis";
  team::DsctConfig dsct;  ///< team.dsct (team::dsct_config_table), for protocol dsct
  /// team.failures (team_failures_config_table), for protocol dsct: failures injected.
  TeamFailuresConfig failures;
  /// team.coordination (team::coordination_config_table), for protocol dsct: the master's
  /// frontier allocation (docs/team.md).
  team::FrontierCoordinationConfig coordination;
  /// team.unknown_start_poses and its alignment keys (team::team_merge_config_table), for dsct.
  team::TeamMergeSettings merge;
  /// team.mlif (team::mlif_config_table), for dsct: the master's fused grid filtered.
  team::MlifSettings mlif;
};

/// Placement noise: each robot's start is moved by N(0, position_m) in x and y and turned by
/// N(0, yaw_rad), drawn from the seed and truncated at 2 sigma (a hand placing robots; it makes
/// seeds differ on noise-free sensor profiles). Default 0: the exact start.
struct StartNoise {
  double position_m = 0.0;
  double yaw_rad = 0.0;
};

struct Scenario {
  std::string path;  ///< the file read ("" for text)
  std::string name;
  std::string world;  ///< resolved world path
  /// How the world is loaded: `world: {file: PATH, size_m: [W, H] | resolution_m: R, boundary}`
  /// for a .png/.pgm bitmap (required), `{file: PATH, cell_m: C}` for a Moving AI map
  /// (world::read_world_source; the older `world_bitmap:` beside a plain path is still read).
  world::LoadOptions world_load;
  std::uint64_t seed = 1;
  double duration_s = 300.0;
  double dt_s = 0.0;  ///< 0 = the first robot's profile step, else 0.003 s
  std::vector<ScenarioRobot> robots;
  agent::AgentConfig behaviour;
  ScenarioOutputs outputs;
  ScenarioTeam team;
  StartNoise start_noise;
  YAML::Node source;  ///< the YAML after overrides (for the resolved file)
};

/// Reads a scenario file with overrides ("a.b=value") applied first. An error about a value an
/// override set names flags[i] (the command-line flag that gave overrides[i], for example
/// "--duration 5"; "--set a.b=value" when flags has no entry i), not a line of the file.
Scenario load_scenario(const std::string& path, const std::vector<std::string>& overrides = {},
                       const std::vector<std::string>& flags = {});
/// Reads from text; `name` stands for the file, `base_dir` resolves relative paths.
Scenario parse_scenario(const std::string& text, const std::string& name,
                        const std::string& base_dir, const std::vector<std::string>& overrides = {},
                        const std::vector<std::string>& flags = {});

/// The scenario with every default filled in (scenario.resolved.yaml).
YAML::Node resolved_yaml(const Scenario& s);

}  // namespace swarmmap::runner

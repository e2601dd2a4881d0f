// `swarmmap study team` (issue 12 section 6): teams of N = 1, 2, 3, 5, 8 robots running DSCT
// (team.protocol dsct) with frontier exploration on the fused map, on thesis maps 1 and 3 and on
// Stage's cave.png, x seeds, lossless and with failures injected (the master killed, 30 % loss,
// one robot dead). Each run is scored on the team's merged map (T50, T90, accuracy), the overlap
// of the robots' own grids, the radio bytes each robot sent and collisions; study.md holds the
// issue's targets with a verdict each. Runs in parallel; the outputs (study.md, study.csv,
// coverage.csv, plots/t90_vs_robots.png, plots/bytes_vs_robots.png) are the same for any number
// of jobs. docs/study-team.md.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/pose2.hpp"
#include "runner/explore_study.hpp"
#include "world/world.hpp"

namespace swarmmap::runner {

/// A world of the study: explore study's world (file, size, start) with the team's start area
/// (the world's start pose: robot 0 stands there, the others around it), its time limit and
/// when the failures strike.
struct TeamStudyWorld {
  ExploreStudyWorld world;
  Pose2 area;               ///< the start area's centre and heading (world frame)
  double time_limit_s = 0;  ///< simulated seconds of exploring
  double fail_at_s = 0;     ///< the master killed / the robot dead at this time (s)
};

/// The starts of n robots near `area`, deterministic: robot 0 at the area's centre, then the
/// points of a hexagonal lattice of `spacing_m` around it by distance (then angle), each kept
/// when it is at least clearance_m from every obstacle and spacing_m from every start kept, and
/// the straight line to it from the centre keeps path_clearance_m from every obstacle (so it is
/// reachable there). All take the area's heading. Error naming the world when fewer than n
/// places are found within 3 + ceil(sqrt(n)) lattice rings, or the centre is closer than
/// path_clearance_m to an obstacle.
std::vector<Pose2> team_start_poses(const world::World& world, const std::string& world_name,
                                    const Pose2& area, int n, double spacing_m = 0.3,
                                    double clearance_m = 0.15, double path_clearance_m = 0.09);

/// The variants of a cell: "lossless", then the failures ("master_killed", "loss30",
/// "robot_dead").
const std::vector<std::string>& team_study_variants();

/// One run of the grid.
struct TeamStudyCase {
  std::string world;  ///< TeamStudyWorld::world.name
  int robots = 1;
  std::string variant = "lossless";
  int seed = 1;
  double time_limit_s = 0;
  double fail_at_s = -1;  ///< master_killed, robot_dead: when; -1 otherwise
};

struct TeamStudyRun {
  TeamStudyCase c;
  std::optional<double> t50_s, t90_s;              ///< of the merged map (N = 1: the robot's map)
  double explored_fraction = 0, map_accuracy = 0;  ///< merged map, at the end
  long long overlap_cells = 0, overlap_explored_cells = 0;
  double overlap_fraction = 0;  ///< cells explored by two or more robots over those by any
  long long bytes_sent = 0;     ///< radio payload bytes every robot sent, summed
  double bytes_per_robot = 0;   ///< bytes_sent / robots
  long long bytes_max_robot = 0;
  long long radio_lost = 0;
  long long collisions = 0;  ///< collision episodes, summed over the robots
  int ended_explored = 0;    ///< robots (alive at the end) whose exploration ended `explored`
  int alive = 0;             ///< robots alive at the end
  std::string ends;          ///< "explored 2, time_up 1" (alive robots)
  double sim_time_s = 0;
  /// Failures (master_killed, robot_dead): from metrics.json `failures.deaths[0]`.
  std::optional<double> time_to_detect_s, time_to_elect_s, elect_timeouts, kept_fraction;
  long long fused_known_cells = -1, fused_cells_kept = -1;
  std::string new_master;
  std::vector<std::pair<double, double>> coverage;  ///< merged map (t_s, explored_fraction)
  double wall_time_s = 0.0;                         ///< not in study.md/csv (not deterministic)
};

struct TeamStudyOptions {
  std::string out_dir = "runs/study-team";
  int jobs = 0;  ///< 0 = the core count
  bool progress = true;
  /// The whole grid: the three worlds, N = 1, 2, 3, 5, 8, 3 seeds, the failures at N = 3 and 5.
  /// Off: the default set (docs/study-team.md): thesis map 1, N = 1, 3, 5, 1 seed, the failures
  /// at N = 3. `worlds`, `robots`, `variants` and `seeds` override either.
  bool full = false;
  int seeds = 0;                              ///< 0 = 3 with full, else 1 (seeds 1..N)
  std::vector<std::string> worlds, variants;  ///< empty = the set's
  std::vector<int> robots;                    ///< team sizes; empty = the set's
  std::vector<int> failure_robots;     ///< sizes that get the failure variants; empty = the set's
  double time_limit_s = 0;             ///< 0 = each world's (docs/study-team.md)
  double fail_at_s = 0;                ///< 0 = each world's
  std::vector<std::string> overrides;  ///< --set applied to every run, after the study's own
  bool keep_runs = false;              ///< write each run's directory under out_dir/runs/
  std::string stage_dir;               ///< "" = ../shared/datasets/stage from the data folders
};

struct TeamStudyResult {
  std::vector<TeamStudyRun> runs;  ///< in grid order (world, robots, variant, seed)
  std::vector<TeamStudyWorld> worlds;
  TeamStudyOptions options;
  double heartbeat_timeout_s = 0;  ///< of the runs' DSCT settings
  double wall_time_s = 0.0;
  int jobs = 1;
  std::string markdown_path, csv_path, coverage_path;
  std::vector<std::string> plot_paths;
};

/// The study's worlds (thesis-map1, thesis-map3, cave) that `only` names (empty = all), with
/// their start areas, time limits and failure times (options override the last two).
std::vector<TeamStudyWorld> team_study_worlds(const std::vector<std::string>& only,
                                              const TeamStudyOptions& options);

/// The cases the options select, in grid order. Error on an unknown name or a bad number.
std::vector<TeamStudyCase> team_study_cases(const TeamStudyOptions& options,
                                            const std::vector<TeamStudyWorld>& worlds);

/// Runs the study and writes its files into out_dir (each atomically, study.md last, after
/// every run succeeded). Errors (a bad option, a bad override) stop it before any run.
TeamStudyResult run_team_study(const TeamStudyOptions& options);

std::string team_study_markdown(const TeamStudyResult& result);
std::string team_study_csv(const TeamStudyResult& result);
std::string team_study_coverage_csv(const TeamStudyResult& result);

}  // namespace swarmmap::runner

// A scenario run: assembled (run_assembly.hpp: world, simulator, one Agent per robot), stepped
// through the one step loop (step_loop.hpp) with the team network (team_network.hpp: radio and
// fusion node), recorded (eval::Recorder) and written to its run directory (run_writer.hpp lists
// the files). The brain's estimate is moved into the world frame with the first GPS reading, as
// the thesis did; only the evaluation does this, the brain never sees it.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "eval/map_overlap.hpp"
#include "eval/map_score.hpp"
#include "eval/run_metrics.hpp"
#include "runner/scenario.hpp"
#include "runner/viewer_recording.hpp"

namespace swarmmap::runner {

struct RunOptions {
  std::string out_dir;  ///< "" = write nothing (tests, studies that only need metrics)
  /// An out_dir holding an earlier run is cleared and reused (studies own their run
  /// directories); false refuses it with an Error (`swarmmap run` without --force). A non-empty
  /// directory that holds no run is always refused (run_writer.hpp).
  bool replace_run = true;
  /// Write viewer.jsonl (the replay record for `swarmmap serve`, docs/viewer.md) in out_dir.
  /// Studies turn it off unless asked (`study thesis --viewer`): it is the largest file of a
  /// run (about 13 MB per simulated hour of a thesis robot) and no study result reads it.
  bool viewer_file = true;
  /// Called now and then with the fraction of the run done (0..1).
  std::function<void(double)> progress;
  /// End the run as soon as every robot's mission is done, whatever the mission (an exploring
  /// mission otherwise lasts its duration_s, as the thesis's timed runs did). For studies.
  bool stop_when_done = false;
  /// Live viewing (`swarmmap run --serve`): every viewer period's frame goes here
  /// (viewer_recording.hpp); it must not block. Empty: none.
  LiveOut live;
  /// Simulated seconds per wall second (1 = real time); 0 = as fast as possible. Pacing only
  /// sleeps between steps (step_loop.hpp Pacer): it never changes what the run computes.
  double pace = 0.0;
  /// Set (from another thread) to stop pacing and finish as fast as possible.
  const std::atomic<bool>* unpace = nullptr;
};

/// One occupancy-grid robot's map against the truth (runner/map_coverage.hpp), and why its
/// exploration ended: what metrics.json holds as robots[i].map and robots[i].exploration_end.
struct RobotMapResult {
  int robot = 0;                       ///< index into metrics.robots
  eval::MapScore score;                ///< at the run's end
  eval::CoverageTracker coverage{""};  ///< every sample (coverage.csv), t50/t90
  std::string end_reason;  ///< "explored", "time_up", "stuck" (time_up when the run ended)
  std::string end_detail;
};

/// The team's merged map against the truth (two or more occupancy-grid robots): what
/// metrics.json holds as team.map, with the overlap of the robots' own grids at the end.
struct TeamMapResult {
  eval::MapScore score;                    ///< at the run's end
  eval::CoverageTracker coverage{"team"};  ///< every sample, t50/t90 of the merged map
  eval::MapOverlap overlap;                ///< cells explored by two or more robots
};

struct RunResult {
  eval::RunMetrics metrics;
  std::uint64_t state_hash = 0;  ///< the simulator's final state hash (determinism checks)
  std::int64_t steps = 0;
  std::vector<RobotMapResult> maps;  ///< robots whose map is an occupancy grid
  std::optional<TeamMapResult> team_map;
  /// metrics.json `failures` (team.failures injected: time to detect, to elect, cells kept).
  std::optional<nlohmann::json> failures;
  /// Wall-clock split (s): setup (world, brains, run directory), the step loop, and the outputs
  /// after it (metrics, maps, plots, report). Not written to any file (wall-clock).
  double setup_wall_s = 0.0, simulation_wall_s = 0.0, outputs_wall_s = 0.0;
};

/// Runs the scenario. Errors (bad world, robot overlapping geometry, unknown start, an out_dir
/// that may not take the run) are swarmmap::Error naming the scenario file, thrown before the
/// run directory is touched; a failed write is IoError, and a run that fails after its
/// directory was made removes what it wrote.
RunResult run_scenario(const Scenario& scenario, const RunOptions& options);

/// A run's relative cost for scheduling a study's runs longest first: simulated steps times
/// (a fixed per-step cost plus the distance-sensor and lidar rays cast per step), in units of
/// one ray. Only the order of runs depends on it, never a result.
double estimated_run_cost(const Scenario& scenario);

}  // namespace swarmmap::runner

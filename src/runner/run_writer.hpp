// A run directory (DESIGN.md "Run directory"), written as the run goes:
//   scenario.resolved.yaml  every setting, defaults filled in (written first)
//   trajectory.csv          t, robot, true x y yaw, estimated x y yaw, GPS x y (line by line)
//   events.jsonl            nodes, turns, brakes, collisions, sections, phases (line by line)
// and at the end (each atomically):
//   metrics.json            docs/metrics.md
//   nodes_<robot>.csv       per node: thesis error %, position error, drift
//   points_<robot>.csv      the brain's obstacle points, in the world frame
//   workspace_<robot>.csv   the brain's thesis 0/1 matrix (north-most row first)
//   route_<robot>.csv       the first and the last route (missions that plan)
//   map_<robot>.yaml/.pgm   the brain's map as a ROS map over the world; map_team, merged_points
//                           (an occupancy grid: its trinary belief at its own cells, world frame)
//   map_team_grid.yaml/.pgm two or more grid robots: their grids merged in the world frame
//                           (MapCoverage::Team), trinary
//   coverage.csv            occupancy-grid runs: each map's score over time (MapCoverage)
//   viewer.jsonl            rays and obstacle points over time, for `swarmmap serve`
//   (docs/viewer.md) plots/, report.html     runner/run_report.hpp
// The directory must be new, empty, or (replace_run) hold an earlier run, which is cleared
// first, once the scenario has been validated: a run directory never mixes two runs' files,
// and a non-empty directory that holds no run (no scenario.resolved.yaml) is never touched. A
// run that fails after the directory was made (discard()) removes what it wrote. Write
// failures are IoError (core/io_error.hpp).
// The brain's frame is moved into the world frame with its start offset (the first GPS
// reading, as the thesis did); only the evaluation does this, the brain never sees it.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/line_file.hpp"
#include "eval/recorder.hpp"
#include "runner/estimate_track.hpp"
#include "runner/map_coverage.hpp"
#include "runner/navigation_tracker.hpp"
#include "runner/run_assembly.hpp"
#include "runner/team_network.hpp"

namespace swarmmap::runner {

class RunWriter {
 public:
  /// Checks, before anything is validated or written, that out_dir may take a run: it does not
  /// exist, is an empty directory, or holds a run and replace_run is set. Error (exit 2) naming
  /// the directory otherwise. "" passes.
  static void check_out_dir(const std::string& out_dir, bool replace_run);
  /// out_dir "" writes nothing. Clears an earlier run from the directory (check_out_dir has
  /// allowed it), creates it and writes scenario.resolved.yaml.
  RunWriter(std::string out_dir, const Scenario& scenario);
  /// Opens trajectory.csv (with its header) and events.jsonl, once the run is assembled.
  void open_lines();
  /// Writes what is buffered and closes both line files (checked).
  void close_lines();
  /// The run failed: closes the line files and removes everything this run wrote (the
  /// directory too when the run created it). Never throws.
  void discard() noexcept;
  ~RunWriter();
  RunWriter(const RunWriter&) = delete;
  RunWriter& operator=(const RunWriter&) = delete;

  /// Appends what the recorder gathered since the last call to trajectory.csv and events.jsonl.
  void drain(eval::Recorder& recorder, const std::vector<std::string>& names);
  /// Flushes both line files (an interrupted run leaves whole lines).
  void flush();
  /// Everything written at the end.
  void finish(const Scenario& scenario, const RunAssembly& run, const eval::Recorder& recorder,
              const eval::RunMetrics& metrics, const std::vector<NavigationTracker>& trackers,
              const TeamNetwork& network, const MapCoverage& coverage,
              const EstimateTrack& estimates);

 private:
  std::string path(const std::string& file) const;

  std::string dir_;
  std::string created_;  ///< the top-most directory this run made ("" when dir_ existed)
  std::optional<LineFile> trajectory_;
  std::optional<LineFile> events_;
  std::size_t trajectory_written_ = 0;
  std::string line_;
};

}  // namespace swarmmap::runner

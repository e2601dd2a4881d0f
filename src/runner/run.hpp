// The run loop: world + simulator + one Agent per robot + the Recorder, for the scenario's
// duration at its fixed step, and the run directory it writes (DESIGN.md "Run directory"):
//   scenario.resolved.yaml  every setting, defaults filled in (written first)
//   trajectory.csv          t, robot, true x y yaw, estimated x y yaw, GPS x y (line by line)
//   events.jsonl            nodes, turns, brakes, collisions, sections, phases (line by line)
//   metrics.json            docs/metrics.md (written at the end, atomically)
//   nodes_<robot>.csv       per node: thesis error %, position error, drift (atomically)
//   points_<robot>.csv      the brain's obstacle points, in the world frame (atomically)
//   workspace_<robot>.csv   the brain's thesis 0/1 matrix (north-most row first)
//   viewer.jsonl            rays and obstacle points over time, for the viewer (docs/viewer.md)
// The brain's estimate is moved into the world frame with the first GPS reading, as the thesis
// did; only the evaluator does this, the brain never sees it.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "eval/run_metrics.hpp"
#include "runner/scenario.hpp"

namespace swarmmap::runner {

struct RunOptions {
  std::string out_dir;  ///< "" = write nothing (tests, studies that only need metrics)
  /// Called now and then with the fraction of the run done (0..1).
  std::function<void(double)> progress;
};

struct RunResult {
  eval::RunMetrics metrics;
  std::uint64_t state_hash = 0;  ///< the simulator's final state hash (determinism checks)
  std::int64_t steps = 0;
};

/// Runs the scenario. Errors (bad world, robot overlapping geometry, unknown start) are
/// swarmmap::Error naming the scenario file.
RunResult run_scenario(const Scenario& scenario, const RunOptions& options);

}  // namespace swarmmap::runner

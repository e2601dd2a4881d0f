// A scenario run: assembled (run_assembly.hpp: world, simulator, one Agent per robot), stepped
// through the one step loop (step_loop.hpp) with the team network (team_network.hpp: radio and
// fusion node), recorded (eval::Recorder) and written to its run directory (run_writer.hpp lists
// the files). The brain's estimate is moved into the world frame with the first GPS reading, as
// the thesis did; only the evaluation does this, the brain never sees it.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>

#include "eval/run_metrics.hpp"
#include "runner/scenario.hpp"
#include "runner/viewer_recording.hpp"

namespace swarmmap::runner {

struct RunOptions {
  std::string out_dir;  ///< "" = write nothing (tests, studies that only need metrics)
  /// Called now and then with the fraction of the run done (0..1).
  std::function<void(double)> progress;
  /// Live viewing (`swarmmap run --serve`): every viewer period's frame goes here
  /// (viewer_recording.hpp); it must not block. Empty: none.
  LiveOut live;
  /// Simulated seconds per wall second (1 = real time); 0 = as fast as possible. Pacing only
  /// sleeps between steps (step_loop.hpp Pacer): it never changes what the run computes.
  double pace = 0.0;
  /// Set (from another thread) to stop pacing and finish as fast as possible.
  const std::atomic<bool>* unpace = nullptr;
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

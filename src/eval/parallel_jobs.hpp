// Runs N independent jobs on a pool of threads (a study's experiments). Results are stored by
// job index, so the output is the same whatever the thread count or finishing order; each job
// must be self-contained (its own seed, its own simulator).
#pragma once

#include <functional>
#include <string>

namespace swarmmap::eval {

struct JobProgress {
  int done = 0;
  int total = 0;
  int running = 0;
  double elapsed_s = 0.0;
  std::string last_finished;  ///< label of the job that just finished
};

/// Runs job(i) for i in [0, count) on `threads` threads (>= 1). `label(i)` names a job for the
/// progress callback, called after each job finishes (from one thread at a time). The first
/// exception thrown by a job is rethrown after every started job has finished.
void run_parallel(int count, int threads, const std::function<void(int)>& job,
                  const std::function<std::string(int)>& label,
                  const std::function<void(const JobProgress&)>& progress);

/// A progress bar on stderr: redrawn in place on a terminal, one line per job otherwise.
void print_progress_bar(const JobProgress& p);

}  // namespace swarmmap::eval

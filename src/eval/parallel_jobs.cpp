#include "eval/parallel_jobs.hpp"

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace swarmmap::eval {

void run_parallel(int count, int threads, const std::function<void(int)>& job,
                  const std::function<std::string(int)>& label,
                  const std::function<void(const JobProgress&)>& progress) {
  if (count <= 0) return;
  threads = std::max(1, std::min(threads, count));
  std::atomic<int> next{0};
  std::mutex mu;
  std::exception_ptr first_error;
  JobProgress state;
  state.total = count;
  const auto t0 = std::chrono::steady_clock::now();
  auto worker = [&] {
    for (;;) {
      const int i = next.fetch_add(1);
      if (i >= count) return;
      {
        std::lock_guard<std::mutex> lock(mu);
        if (first_error) return;
        ++state.running;
      }
      try {
        job(i);
      } catch (...) {
        std::lock_guard<std::mutex> lock(mu);
        if (!first_error) first_error = std::current_exception();
      }
      std::lock_guard<std::mutex> lock(mu);
      --state.running;
      ++state.done;
      state.last_finished = label ? label(i) : std::to_string(i);
      state.elapsed_s =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (progress) progress(state);
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (first_error) std::rethrow_exception(first_error);
}

void print_progress_bar(const JobProgress& p) {
  static const bool tty = ::isatty(STDERR_FILENO) != 0;
  const int width = 30;
  const int filled = p.total > 0 ? width * p.done / p.total : width;
  std::string bar(static_cast<std::size_t>(filled), '#');
  bar.resize(width, '.');
  if (tty) {
    std::fprintf(stderr, "\r[%s] %d/%d  %5.1f s  %-40.40s", bar.c_str(), p.done, p.total,
                 p.elapsed_s, p.last_finished.c_str());
    if (p.done == p.total) std::fprintf(stderr, "\n");
  } else {
    std::fprintf(stderr, "[%s] %d/%d  %.1f s  done: %s\n", bar.c_str(), p.done, p.total,
                 p.elapsed_s, p.last_finished.c_str());
  }
  std::fflush(stderr);
}

}  // namespace swarmmap::eval

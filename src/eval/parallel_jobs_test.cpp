#include "eval/parallel_jobs.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

namespace swarmmap::eval {
namespace {

TEST(RunParallel, EveryJobRunsOnceAndResultsAreByIndex) {
  for (int threads : {1, 2, 5}) {
    std::vector<int> out(37, -1);
    int calls = 0;
    run_parallel(
        37, threads, [&](int i) { out[i] = i * i; }, nullptr,
        [&](const JobProgress& p) {
          ++calls;
          EXPECT_EQ(p.done, calls);
          EXPECT_EQ(p.total, 37);
        });
    for (int i = 0; i < 37; ++i) EXPECT_EQ(out[i], i * i);
    EXPECT_EQ(calls, 37);
  }
}

TEST(RunParallel, RethrowsTheFirstError) {
  EXPECT_THROW(run_parallel(
                   10, 2,
                   [](int i) {
                     if (i == 3) throw std::runtime_error("boom");
                   },
                   nullptr, nullptr),
               std::runtime_error);
}

}  // namespace
}  // namespace swarmmap::eval

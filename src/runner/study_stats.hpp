// Small statistics and CSV helpers the studies share (study explore, study team): censored
// medians (a level never reached counts as +infinity), CSV quoting, and an explored-fraction
// curve read at a time.
#pragma once

#include <fmt/format.h>

#include <algorithm>
#include <limits>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace swarmmap::runner {

/// The median with "never reached" as +inf (a censored median: the middle value is only finite
/// when more than half the values are). +inf for no value.
inline double censored_median(std::vector<double> v) {
  if (v.empty()) return std::numeric_limits<double>::infinity();
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  if (n % 2 == 1) return v[n / 2];
  return (v[n / 2 - 1] + v[n / 2]) / 2;  // inf when either is inf
}

/// A CSV field in double quotes, its quotes doubled.
inline std::string csv_quote(const std::string& s) {
  std::string q = "\"";
  for (char ch : s) q += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return q + "\"";
}

/// explored_fraction at time t of a run's (t_s, fraction) samples: the last sample at or before
/// t (0 before the first), its final value after its end (the map stays when a run ends early:
/// it ended because exploration was done).
inline double fraction_at(const std::vector<std::pair<double, double>>& cov, double t) {
  double f = 0.0;
  for (const auto& [ts, v] : cov) {
    if (ts > t + 1e-9) break;
    f = v;
  }
  return f;
}

/// Per step_s from 0 to the last sample of any run, the median over the runs of fraction_at:
/// one study curve of runs that ended at different times.
inline std::vector<std::pair<double, double>> median_curve(
    const std::vector<const std::vector<std::pair<double, double>>*>& runs, double step_s = 1.0) {
  double t_end = 0;
  for (const auto* run : runs)
    if (!run->empty()) t_end = std::max(t_end, run->back().first);
  std::vector<std::pair<double, double>> pts;
  if (runs.empty()) return pts;
  for (double t = 0; t <= t_end + 1e-9; t += step_s) {
    std::vector<double> v;
    for (const auto* run : runs) v.push_back(fraction_at(*run, t));
    pts.emplace_back(t, censored_median(std::move(v)));
  }
  return pts;
}

/// The number of parallel runs: `jobs`, or the core count when 0.
inline int study_jobs(int jobs) {
  return jobs > 0 ? jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

/// The indices 0..n-1 by cost(i), highest first (stable): the order a study starts its runs in,
/// so that the cores finish together; the outputs do not depend on it.
template <class Cost>
std::vector<int> costliest_first(std::size_t n, Cost cost) {
  std::vector<int> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = static_cast<int>(i);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return cost(a) > cost(b); });
  return order;
}

/// timing.csv of a study (its wall times: the one file that differs between studies of the same
/// options): the jobs and the study's wall time, then per run label(run), its simulated and wall
/// time and their ratio.
template <class Run, class Label>
std::string timing_csv(int jobs, double wall_s, const std::vector<Run>& runs, Label label) {
  std::string t = fmt::format(
      "# {} jobs, {:.1f} s wall for the study\nrun,sim_time_s,wall_time_s,real_time_factor\n", jobs,
      wall_s);
  for (const Run& x : runs)
    t += fmt::format("{},{:.2f},{:.3f},{:.1f}\n", label(x), x.sim_time_s, x.wall_time_s,
                     x.wall_time_s > 0 ? x.sim_time_s / x.wall_time_s : 0.0);
  return t;
}

/// Runs grouped by a key, groups in the order their first run comes: G is default-constructible
/// with a `runs` vector of const T*; key(run) gives a comparable key, init(group, run) fills a
/// new group's fields from its first run.
template <class G, class T, class Key, class Init>
std::vector<G> groups_in_order(const std::vector<T>& items, Key key, Init init) {
  std::vector<G> out;
  std::vector<decltype(key(items.front()))> keys;
  for (const T& item : items) {
    const auto k = key(item);
    auto it = std::find(keys.begin(), keys.end(), k);
    std::size_t i = static_cast<std::size_t>(it - keys.begin());
    if (it == keys.end()) {
      keys.push_back(k);
      out.emplace_back();
      init(out.back(), item);
    }
    out[i].runs.push_back(&item);
  }
  return out;
}

}  // namespace swarmmap::runner

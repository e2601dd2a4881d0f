#include "team/frontier_allocation.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "core/error.hpp"

namespace swarmmap::team {

double visibility_probability(double d_m, double range_m) {
  if (!(range_m > 0.0)) return 0.0;
  return std::max(0.0, 1.0 - d_m / range_m);
}

namespace {

struct Pooled {
  Vec2 p;
  double gain = 0.0;
  std::map<int, double> path_cost;  ///< robot -> its own path cost (robots that reported it)
  bool assigned = false;
};

}  // namespace

std::vector<RobotAssignment> allocate_frontiers(const std::vector<RobotFrontiers>& reports,
                                                const FrontierAllocationConfig& c) {
  if (!(c.sensor_range_m > 0.0) || !std::isfinite(c.sensor_range_m))
    throw Error(
        fmt::format("frontier allocation: sensor_range_m {} must be > 0", c.sensor_range_m));
  if (!(c.beta >= 0.0) || !std::isfinite(c.beta))
    throw Error(fmt::format("frontier allocation: beta {} must be >= 0", c.beta));
  if (c.targets_per_robot < 1)
    throw Error(
        fmt::format("frontier allocation: targets_per_robot {} must be >= 1", c.targets_per_robot));
  if (!(c.keep_bonus_m2 >= 0.0) || !std::isfinite(c.keep_bonus_m2))
    throw Error(fmt::format("frontier allocation: keep_bonus_m2 {} must be >= 0", c.keep_bonus_m2));
  if (!(c.keep_factor >= 1.0) || !std::isfinite(c.keep_factor))
    throw Error(fmt::format("frontier allocation: keep_factor {} must be >= 1", c.keep_factor));
  if (!(c.merge_radius_m >= 0.0))
    throw Error(
        fmt::format("frontier allocation: merge_radius_m {} must be >= 0", c.merge_radius_m));

  // One pool of targets: the same frontier reported by two robots is one target.
  std::vector<Pooled> pool;
  std::vector<int> current(reports.size(), -1);  ///< pooled index of each robot's current goal
  for (std::size_t ri = 0; ri < reports.size(); ++ri)
    for (const FrontierCandidate& f : reports[ri].candidates) {
      const RobotFrontiers& r = reports[ri];
      if (!(f.gain_m2 > 0.0)) continue;
      auto same = std::find_if(pool.begin(), pool.end(), [&](const Pooled& q) {
        return (q.p - f.position_m).norm() <= c.merge_radius_m;
      });
      if (same == pool.end()) {
        pool.push_back({f.position_m, f.gain_m2, {}, false});
        same = pool.end() - 1;
      }
      same->gain = std::max(same->gain, f.gain_m2);
      auto [it, fresh] = same->path_cost.emplace(r.robot, f.path_cost_m);
      if (!fresh) it->second = std::min(it->second, f.path_cost_m);
      if (&f == &r.candidates.front()) current[ri] = static_cast<int>(same - pool.begin());
    }

  const std::size_t n = reports.size();
  std::vector<RobotAssignment> out(n);
  std::vector<Vec2> from(n);
  for (std::size_t i = 0; i < n; ++i) {
    out[i].robot = reports[i].robot;
    from[i] = reports[i].position_m;
  }
  // The discount sum_t P(|t' - t|) over the targets assigned so far, per pooled target.
  std::vector<double> discount(pool.size(), 0.0);
  const int k = c.targets_per_robot;
  for (;;) {
    int best_i = -1, best_t = -1;
    double best = 0.0;
    if (c.rule == AllocationRule::ValueFirst) {
      // The target of largest utility (a current goal's times keep_factor, for its robot while
      // that robot has no target yet), then the robot with the best U - beta V for it.
      double best_rank = 0.0;
      int keeper = -1;
      for (std::size_t t = 0; t < pool.size(); ++t) {
        if (pool[t].assigned) continue;
        const double u = pool[t].gain * std::max(0.0, 1.0 - discount[t]);
        double rank = u;
        int kept = -1;
        // A robot's current goal is its claim: not discounted by the targets handed out before
        // it in this round (they discount only unclaimed places). Discounted, a claim near a
        // teammate's new target lost to another place, the teammate's target moved in the next
        // round, and the claim won again: map 1, 5 robots, a robot switched between two goals
        // 2.5 m apart every second.
        for (std::size_t i = 0; i < n && kept < 0; ++i)
          if (current[i] == static_cast<int>(t) && out[i].targets_m.empty()) {
            rank = pool[t].gain * c.keep_factor;
            kept = static_cast<int>(i);
          }
        if (rank <= 1e-12) continue;
        if (best_t < 0 || rank > best_rank)
          best_rank = rank, best_t = static_cast<int>(t), keeper = kept;
      }
      if (best_t < 0) break;
      const Pooled& pt = pool[static_cast<std::size_t>(best_t)];
      best_i = keeper;
      if (best_i < 0) {
        for (std::size_t j = 0; j < n; ++j) {
          if (static_cast<int>(out[j].targets_m.size()) >= k) continue;
          double v = (pt.p - from[j]).norm();
          if (out[j].targets_m.empty())
            if (auto it = pt.path_cost.find(reports[j].robot); it != pt.path_cost.end())
              v = it->second;
          // Robots without a target first (every robot gets one before any gets a second).
          const double score = -c.beta * v - (out[j].targets_m.empty() ? 0.0 : 1e9);
          if (best_i < 0 || score > best) best = score, best_i = static_cast<int>(j);
        }
      }
      if (best_i < 0) break;
    }
    for (std::size_t i = 0; i < n && c.rule == AllocationRule::BestPair; ++i) {
      if (static_cast<int>(out[i].targets_m.size()) >= k) continue;
      for (std::size_t t = 0; t < pool.size(); ++t) {
        if (pool[t].assigned) continue;
        const double u = pool[t].gain * std::max(0.0, 1.0 - discount[t]);
        if (u <= 1e-12) continue;
        // Its own path cost for a first target it reported; the straight line otherwise.
        double v = (pool[t].p - from[i]).norm();
        if (out[i].targets_m.empty())
          if (auto it = pool[t].path_cost.find(reports[i].robot); it != pool[t].path_cost.end())
            v = it->second;
        double score = u - c.beta * v;
        if (out[i].targets_m.empty() && current[i] == static_cast<int>(t)) score += c.keep_bonus_m2;
        if (best_i < 0 || score > best) {
          best = score;
          best_i = static_cast<int>(i);
          best_t = static_cast<int>(t);
        }
      }
    }
    if (best_i < 0) break;
    Pooled& won = pool[static_cast<std::size_t>(best_t)];
    won.assigned = true;
    out[static_cast<std::size_t>(best_i)].targets_m.push_back(won.p);
    from[static_cast<std::size_t>(best_i)] = won.p;
    for (std::size_t t = 0; t < pool.size(); ++t)
      if (!pool[t].assigned)
        discount[t] += visibility_probability((pool[t].p - won.p).norm(), c.sensor_range_m);
  }

  // Each robot's targets in visiting order: ACS over straight-line distances, robot first.
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<Vec2>& ts = out[i].targets_m;
    // value_first: the first target is the robot's claim (where it drives); the tour orders the
    // others from there.
    const bool claim = c.rule == AllocationRule::ValueFirst;
    if (ts.size() < (claim ? 3u : 2u)) continue;
    std::vector<Vec2> nodes{claim ? ts.front() : reports[i].position_m};
    nodes.insert(nodes.end(), ts.begin() + (claim ? 1 : 0), ts.end());
    planning::TourProblem tp;
    tp.return_to_start = false;
    tp.distance.assign(nodes.size(), std::vector<double>(nodes.size(), 0.0));
    for (std::size_t a = 0; a < nodes.size(); ++a)
      for (std::size_t b = 0; b < nodes.size(); ++b)
        tp.distance[a][b] = (nodes[a] - nodes[b]).norm();
    const planning::Tour tour = planning::ant_colony_system_tour(tp, c.tour);
    std::vector<Vec2> ordered;
    if (claim) ordered.push_back(ts.front());
    for (std::size_t j = 1; j < tour.order.size(); ++j)
      ordered.push_back(nodes[static_cast<std::size_t>(tour.order[j])]);
    ts = std::move(ordered);
  }
  return out;
}

}  // namespace swarmmap::team

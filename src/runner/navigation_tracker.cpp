#include "runner/navigation_tracker.hpp"

#include <cmath>

namespace swarmmap::runner {

namespace {
// Tracking error is sampled every this many control steps (30 ms at 3 ms: well under 1 cm of
// travel), as the controller study samples it.
constexpr long kSampleEvery = 10;
}  // namespace

std::vector<Vec2> NavigationTracker::to_world(const std::vector<Vec2>& pts) const {
  std::vector<Vec2> out;
  out.reserve(pts.size());
  for (const Vec2& p : pts) out.push_back(p + offset_);
  return out;
}

bool NavigationTracker::following(const agent::Agent& a) const {
  return a.phase() == agent::MissionPhase::Follow && a.navigation().end_reason.empty();
}

void NavigationTracker::observe(const agent::Agent& a, const Pose2& truth) {
  if (ended_) return;
  if (!a.navigation().end_reason.empty() && a.navigation().planned) {
    ended_ = score(a, truth);
    return;
  }
  if (!following(a)) return;
  if (have_last_) driven_m_ += distance(last_, truth.position);
  last_ = truth.position;
  have_last_ = true;
  // The driven path for plots keeps a point every 5 mm of travel.
  if (driven_.empty() || distance(driven_.back(), truth.position) >= 0.005)
    driven_.push_back(truth.position);
  if (steps_++ % kSampleEvery != 0) return;
  if (a.route() != route_) {
    route_ = a.route();
    geometry_ = control::RouteGeometry(to_world(route_));
  }
  if (geometry_.empty()) return;
  const double e = geometry_.distance_to(truth.position);
  sq_sum_ += e * e;
  max_ = std::max(max_, e);
  ++samples_;
}

void NavigationTracker::contact(const agent::Agent& a, sim::ContactKind kind) {
  if (ended_ || !following(a)) return;
  ++contacts_;
  if (kind == sim::ContactKind::Robot) ++robot_contacts_;
}

eval::NavigationMetrics NavigationTracker::score(const agent::Agent& a, const Pose2& truth) const {
  eval::NavigationMetrics m;
  const agent::NavigationOutcome& o = a.navigation();
  const Vec2 goal = a.goal() + offset_;
  m.final_goal_distance_m = distance(truth.position, goal);
  m.goal_reached = m.final_goal_distance_m <= a.goal_radius_m();
  if (o.reached && o.ended_at_s >= 0) m.time_to_goal_s = o.ended_at_s - o.planned_at_s;
  m.route_length_m = o.route_length_m;
  m.driven_length_m = driven_m_;
  m.tracking_rmse_m = samples_ ? std::sqrt(sq_sum_ / static_cast<double>(samples_)) : 0.0;
  m.tracking_max_m = max_;
  m.collisions_following = contacts_;
  m.robot_collisions_following = robot_contacts_;
  m.replans = o.replans;
  m.end_reason = o.end_reason.empty() ? "the run ended while following" : o.end_reason;
  m.merged_map = o.merged_map;
  return m;
}

std::optional<eval::NavigationMetrics> NavigationTracker::finish(const agent::Agent& a,
                                                                 const Pose2& truth) const {
  if (ended_) return ended_;
  if (!a.navigation().planned) return std::nullopt;
  return score(a, truth);
}

}  // namespace swarmmap::runner

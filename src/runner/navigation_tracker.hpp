// Scores the plan-and-follow part of one robot's mission against ground truth, step by step:
// the true path driven while following, the distance of the true position to the route being
// followed (in the world frame: the brain's route plus its start offset), the contacts while
// following, and at the end whether the true position lies inside the goal disc. Evaluation
// only: the brain never sees any of it.
#pragma once

#include <optional>
#include <vector>

#include "agent/agent.hpp"
#include "control/route_geometry.hpp"
#include "eval/run_metrics.hpp"
#include "sim/simulator.hpp"

namespace swarmmap::runner {

class NavigationTracker {
 public:
  /// offset: the robot frame's origin in the world (m).
  explicit NavigationTracker(Vec2 offset) : offset_(offset) {}

  /// After the robot's brain stepped, with its true pose.
  void observe(const agent::Agent& a, const Pose2& truth);
  /// A contact of this robot during the step just simulated.
  void contact(const agent::Agent& a, sim::ContactKind kind);
  /// The metrics at the end of the run (nullopt when the mission never planned).
  std::optional<eval::NavigationMetrics> finish(const agent::Agent& a, const Pose2& truth) const;

  /// True positions while following (m, world frame), for the plots.
  const std::vector<Vec2>& driven() const { return driven_; }
  /// World-frame copies of a robot-frame polyline.
  std::vector<Vec2> to_world(const std::vector<Vec2>& pts) const;

 private:
  bool following(const agent::Agent& a) const;
  eval::NavigationMetrics score(const agent::Agent& a, const Pose2& truth) const;

  Vec2 offset_;
  std::vector<Vec2> driven_;
  double driven_m_ = 0.0;
  Vec2 last_;
  bool have_last_ = false;
  std::vector<Vec2> route_;          // the route last seen (robot frame)
  control::RouteGeometry geometry_;  // of route_ in the world frame
  double sq_sum_ = 0.0, max_ = 0.0;
  long samples_ = 0;
  long steps_ = 0;
  std::int64_t contacts_ = 0, robot_contacts_ = 0;
  std::optional<eval::NavigationMetrics> ended_;  // frozen when the navigation ended
};

}  // namespace swarmmap::runner

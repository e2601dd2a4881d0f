// Coordinated exploration (issue 12 section 4): the master's frontier allocation. Every robot
// reports where it is and the frontiers it can reach (its own explorer's candidates on its view
// of the team map); the master assigns targets so that robots do not explore the same place,
// after Burgard, Moors, Stachniss and Schneider, "Coordinated multi-robot exploration", IEEE
// Transactions on Robotics 21(3), 2005 (section IV):
//   - every candidate t starts with utility U_t = its gain (unknown area in sensor range, m^2);
//   - repeatedly the pair (robot i, target t) with the largest U_t - beta * V_t^i wins, V_t^i the
//     robot's cost to reach t (m: its own path cost for a frontier it reported, the straight line
//     from where it stands, or from its previous target, otherwise);
//   - after t is assigned, every candidate t' loses U_t' * P(|t - t'|), the probability that t'
//     is seen from t, with Burgard et al.'s linear model P(d) = max(0, 1 - d / sensor_range);
//   - until every robot has targets_per_robot targets or no candidate has utility left.
// Hysteresis (so that assignments stick across allocations): a robot's first reported
// candidate is its current goal (or, without one, its own best choice); for the robot's first
// target that candidate scores keep_bonus_m2 more, so the robot keeps it unless another target
// is better by more than that, or a teammate's claim discounted it first.
// A robot's several targets are then put in visiting order by the Ant Colony System tour
// planner (planning/ant_colony_tsp.hpp, Dorigo & Gambardella 1997), an open route from the
// robot over straight-line distances. Everything is in the common frame (m); deterministic.
#pragma once

#include <vector>

#include "core/vec2.hpp"
#include "planning/ant_colony_tsp.hpp"

namespace swarmmap::team {

/// A frontier one robot reported (common frame).
struct FrontierCandidate {
  Vec2 position_m;           ///< its goal cell (m)
  double gain_m2 = 0.0;      ///< unknown area within sensor range of it (m^2)
  double path_cost_m = 0.0;  ///< the reporting robot's path cost to it (m)
};

/// What one robot told the master.
struct RobotFrontiers {
  int robot = -1;
  Vec2 position_m;  ///< its estimated position (common frame, m)
  /// The first is the robot's current goal (or its own best choice without one).
  std::vector<FrontierCandidate> candidates;
};

/// How targets are handed out.
enum class AllocationRule {
  /// Burgard et al.'s rule as above: the pair (robot, target) with the largest U - beta V.
  BestPair,
  /// The target of largest utility first, to the robot that reaches it cheapest (U - beta V of
  /// the robots still without a target at that rank). With the path cost in the pair's score,
  /// a ToF map's many small re-opened frontiers near every robot (0.05-0.1 m^2 at 1-2 m) beat
  /// the opening into an unexplored region (1-1.5 m^2 at 3-4 m) for every robot, so a team of
  /// five swept the explored rooms while the last region waited 140 s for anyone (map 1,
  /// docs/study-team.md). By utility first, the largest unexplored place gets a robot as soon
  /// as it is seen, and the nearest robot at that.
  ValueFirst,
};

struct FrontierAllocationConfig {
  AllocationRule rule = AllocationRule::BestPair;
  /// ValueFirst's hysteresis: a robot's first reported candidate (its current goal) ranks with
  /// keep_factor x its utility, and goes to that robot, so it keeps its goal unless another
  /// target is worth keep_factor times more (>= 1).
  double keep_factor = 2.0;
  double sensor_range_m = 1.2;  ///< P(d) falls to 0 at this distance (m)
  double beta = 1.0;            ///< cost weight against gain (m^2 per m), Burgard et al.'s beta
  int targets_per_robot = 3;    ///< targets assigned per robot (>= 1)
  /// Added to the score of a robot's first reported candidate (its current goal) for its
  /// first target (m^2; 0: no hysteresis, Burgard et al.'s plain rule).
  double keep_bonus_m2 = 0.0;  // team.coordination sets 10 (docs/team.md)
  /// Candidates closer than this are one frontier seen by two robots (m); the first reported
  /// (smaller robot id) is kept, with the other's path cost remembered for that robot.
  double merge_radius_m = 0.1;
  planning::AntColonySystemParams tour;  ///< the ACS ordering of a robot's targets
};

/// One robot's targets, in visiting order.
struct RobotAssignment {
  int robot = -1;
  std::vector<Vec2> targets_m;
};

/// Burgard et al.'s P(visible) at distance d (m): max(0, 1 - d / range_m).
double visibility_probability(double d_m, double range_m);

/// The allocation above: one entry per reporting robot (in report order; a robot may get no
/// target when nothing is left for it). Error for a config out of range.
std::vector<RobotAssignment> allocate_frontiers(const std::vector<RobotFrontiers>& reports,
                                                const FrontierAllocationConfig& config);

}  // namespace swarmmap::team

// The section-6 start of the thesis's single-robot runs as a box of uncertainty, a deterministic
// sample of starts inside it, and the distribution of a row's outcomes over those starts
// (issue 15 section 5). The thesis shows that start only in a picture (Figure 61, l.980 and
// l.1092 of the seed text): docs/study-thesis.md gives the box's reasoning.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/pose2.hpp"
#include "eval/run_metrics.hpp"
#include "sim/static_geometry.hpp"
#include "world/world.hpp"

namespace swarmmap::runner {

/// A start known to within a box: the nominal pose and the half-widths around it.
struct StartBox {
  Pose2 nominal;              ///< m, m, rad
  double half_x_m = 0.0;      ///< the start lies in nominal.x +- half_x_m
  double half_y_m = 0.0;      ///< nominal.y +- half_y_m
  double half_yaw_rad = 0.0;  ///< nominal.yaw +- half_yaw_rad
  bool contains(const Pose2& p) const;
};

/// Half-widths of the section-6 box: +-0.15 m in x and y (the 0.3 m green start plate of the
/// .wbt, PLACA_1, the only mark Figure 61 shows, about which the nominal was read to 0.1 m) and
/// +-10 deg of heading (every robot of the .wbt faces +y; docs/study-thesis.md says why 10).
inline constexpr double kSection6HalfXY_m = 0.15;
inline constexpr double kSection6HalfYaw_deg = 10.0;
/// The gap (m) a sampled start keeps from every obstacle beyond the body's radius: the thesis's
/// robot started on a free plate, never touching a wall.
inline constexpr double kStartClearance_m = 0.02;

/// The section-6 box of a world: its nominal is the world's `section6` start (worlds/
/// thesis-map1.yaml, from ../shared/thesis/maps.yaml). Error when the world has no such start.
StartBox section6_start_box(const world::World& world);

/// `n` starts inside `box`, the same for the same (box, n, seed): a Latin hypercube sample (x,
/// y and heading each cut into n equal strata, one start per stratum of each, the strata paired
/// by seeded permutations; core/rng.hpp stream "thesis-study/starts"). A start whose body (a
/// disc of body_radius_m + kStartClearance_m) overlaps an obstacle of `geometry` is drawn again,
/// uniformly in the box; Error when 10,000 draws find no free place. n >= 1.
std::vector<Pose2> sample_starts(const StartBox& box, int n, std::uint64_t seed,
                                 const sim::StaticGeometry& geometry, double body_radius_m);

/// One run's outcome over a start: sections entered in order of first entry, collision
/// episodes (grazes / crashes) and the max accumulated thesis error.
struct StartRun {
  int sample = 0;  ///< index into the sample
  Pose2 start;
  eval::RobotMetrics ours;
  double sim_time_s = 0.0;
  bool matches = false;       ///< the thesis's conclusion (thesis_difference() empty)
  bool within_bound = false;  ///< the max error on the thesis's side of its bound
};

/// Runs grouped by outcome: the same sections in the same order, crashed or not, grazed or not,
/// and the max error on the same side of the thesis's bound.
struct StartOutcome {
  std::vector<std::string> sections;  ///< in order of first entry
  bool crashed = false;               ///< a crash (the thesis's seen collision) in each of its runs
  bool grazed = false;                ///< a graze in each of its runs
  bool within_bound = false;
  bool matches = false;  ///< this outcome is the thesis's conclusion
  int runs = 0;
  std::int64_t collisions_min = 0, collisions_max = 0;
  std::int64_t grazes = 0, crashes = 0;  ///< summed over the group's runs
  double error_min_pct = 0.0, error_max_pct = 0.0;
};

/// The outcomes of `runs`, most frequent first (ties: in order of their first run). The runs of
/// all outcomes add up to runs.size().
std::vector<StartOutcome> start_outcomes(const std::vector<StartRun>& runs);

}  // namespace swarmmap::runner

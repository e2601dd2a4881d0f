// Scan matching against a LikelihoodGrid: where must a scan's returns (points in the scan
// frame) be placed for them to land on likely cells?
//  - match_correlative: the exhaustive correlative search of Olson 2009 over a window around a
//    prediction, at the grid's cell lattice in translation and an angular step that moves the
//    farthest return by about one cell;
//  - match_branch_and_bound: the same optimum over a much wider window, bounded level by level
//    by PrecomputedGrids (Olson 2009 section IV, Hess et al. 2016 algorithm 3);
//  - refine: Gauss-Newton on the bilinearly interpolated grid, minimising sum (1 - M(T p))^2
//    (the smooth likelihood field), starting from a search's result.
// Scores are the mean likelihood of the returns, in [0, 1].
#pragma once

#include <span>
#include <vector>

#include "core/pose2.hpp"
#include "slam/likelihood_grid.hpp"

namespace swarmmap::slam {

struct SearchWindow {
  double linear_m = 0.1;     ///< half-width in x and in y (m)
  double angular_rad = 0.1;  ///< half-width in yaw (rad)
  /// Yaw lattice (rad); 0: angular_step(resolution, farthest return), the exact lattice. A
  /// search followed by refine() may use a coarser one (the refinement finds the rest).
  double angular_step_rad = 0;
};

struct MatchResult {
  Pose2 pose;          ///< scan pose in the grid's frame
  double score = 0;    ///< mean likelihood of the returns at that pose, [0, 1]
  bool found = false;  ///< branch and bound: a pose scored at least min_score
};

/// Angular step (rad) that moves a return at max_range_m by at most one cell (Hess et al. 2016,
/// eq. 7).
double angular_step(double resolution_m, double max_range_m);

/// Mean likelihood of the points placed at pose (nearest cell, as the searches score them).
double score_at(const LikelihoodGrid& grid, std::span<const Vec2> points, const Pose2& pose);

MatchResult match_correlative(const LikelihoodGrid& grid, std::span<const Vec2> points,
                              const Pose2& prediction, const SearchWindow& window);

MatchResult match_branch_and_bound(const PrecomputedGrids& grids, std::span<const Vec2> points,
                                   const Pose2& prediction, const SearchWindow& window,
                                   double min_score);

struct RefineResult {
  Pose2 pose;
  double score = 0;  ///< mean interpolated likelihood at pose
  int iterations = 0;
};
/// Gauss-Newton from start; never returns a pose that scores worse than start.
RefineResult refine(const LikelihoodGrid& grid, std::span<const Vec2> points, const Pose2& start,
                    int max_iterations = 10);

}  // namespace swarmmap::slam

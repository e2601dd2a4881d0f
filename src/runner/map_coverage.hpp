// The evaluator's view of the robots' occupancy grids during a run: for each robot whose map is
// an occupancy grid, the truth (the world rasterised at the grid's cell, flood-filled from the
// robot's TRUE start) and the score of its map over time (eval::score_map, eval::CoverageTracker),
// sampled every period_s of simulated time and once at the end. With two or more such robots,
// also the team's: their grids merged in the world frame (mapping::merge_grids, log-odds summed,
// each placed by its start offset) and scored against the truth reachable from any of their true
// starts, as map "team". The map is placed in the world by
// the robot's start offset (yaw 0), as every other run output. Ground truth stays here (runner/
// and eval/); the brain never sees it.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/grid.hpp"
#include "eval/map_overlap.hpp"
#include "eval/map_score.hpp"
#include "runner/run_assembly.hpp"

namespace swarmmap::runner {

class MapCoverage {
 public:
  /// Call before the first step (the simulator's poses are the true starts).
  MapCoverage(const RunAssembly& run, double period_s = 1.0);

  /// Scores every grid robot's map when period_s has passed since the last sample (cheap
  /// otherwise).
  void sample(double t_s, const RunAssembly& run);
  /// The last sample, at the run's end time.
  void finish(double t_s, const RunAssembly& run);

  struct Robot {
    int index = 0;
    eval::MapTruth truth;
    eval::CoverageTracker coverage{""};
    eval::MapScore last;
  };
  /// The team's merged map (two or more grid robots).
  struct Team {
    // A user-declared constructor: clang cannot default-construct a nested class whose
    // members have default initializers inside std::optional of the enclosing class.
    Team() : coverage("team") {}
    eval::MapTruth truth;
    eval::CoverageTracker coverage;
    eval::MapScore last;
    mapping::CellStateGrid map;  ///< the last merged map, world frame
    /// At the run's end (finish): the cells of the team's truth explored by two or more of the
    /// robots' own grids (eval::map_overlap; issue 12 section 6).
    eval::MapOverlap overlap;
    /// Who explored each cell first (the figure of each robot's area): per cell of a lattice
    /// anchored at the world origin (index (floor(x / cell) - owner_x0, ...)), the robot whose
    /// own grid held the largest |log-odds| there at the first sample the merged map knew it
    /// (ties: the smaller index); -1 before.
    Grid<std::int8_t> owner;
    int owner_x0 = 0, owner_y0 = 0;
    double cell_m = 0.0;
  };
  /// The merged map with its owners on the map's own cells (report::TeamAreaMap's data): the
  /// owner of merged cell (x, y); -1 outside or before anyone knew it.
  Grid<std::int8_t> owners_of_last_map() const;
  const std::vector<Robot>& robots() const { return robots_; }
  const std::optional<Team>& team() const { return team_; }
  bool empty() const { return robots_.empty(); }
  /// coverage.csv: CoverageTracker::csv_header(), every robot's rows, then the team's.
  std::string csv() const;

 private:
  void score(double t_s, const RunAssembly& run);
  void assign_owners(const RunAssembly& run);
  double period_s_;
  double next_s_ = 0.0;
  double last_s_ = -1.0;
  std::vector<Robot> robots_;
  std::optional<Team> team_;
};

}  // namespace swarmmap::runner

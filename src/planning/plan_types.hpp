// The one planning contract shared by every planner: a query on a grid, a status, a path and
// statistics. Cells are (x, y) = (column, row) of the grid the caller built the planner from;
// what a row means (north-up or file order) is the owner's convention, the planner never cares.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace swarmmap::planning {

/// A grid cell (x = column, y = row).
struct Cell {
  int x = 0;
  int y = 0;
  constexpr bool operator==(const Cell&) const = default;
};

/// Moves allowed between cells. Four: the axis moves only (cost 1, Manhattan heuristic);
/// Eight: plus the diagonals (cost sqrt 2, octile heuristic).
enum class Connectivity { Four = 4, Eight = 8 };

/// Outcomes, after OMPL's PlannerStatus. Expected outcomes, never exceptions.
enum class PlanStatus {
  Exact,         ///< a path to the goal
  Approximate,   ///< goal blocked or unreachable: the path to the reachable cell closest to it
  Timeout,       ///< the termination condition fired first; path empty
  InvalidStart,  ///< start outside the grid, or blocked (after the thesis shift, if enabled)
  InvalidGoal,   ///< goal outside the grid
  NoPath,        ///< a stochastic planner (ACO, PSO) found no collision-free path
};

/// "exact", "approximate", "timeout", "invalid_start", "invalid_goal", "no_path".
const char* to_string(PlanStatus status);

/// One query. Options that only some planners honour say so.
struct PlanQuery {
  Cell start;
  Cell goal;
  Connectivity connectivity = Connectivity::Eight;
  /// When false (default) a diagonal move needs both side cells free (the Moving AI rule);
  /// when true only the target cell must be free. JPS and Theta* never cut corners.
  bool corner_cutting = false;
  /// The thesis rule (FACTS.md 1.6): a blocked start moves diagonally (+1, +1) until free.
  bool thesis_start_shift = false;
  /// Fill PlanStats::time_us. It costs two clock reads per query (about 28 ns each on the
  /// development VM: a sixth of a short JPS query); callers that time batches of queries
  /// themselves, or do not need it (a robot replanning), turn it off.
  bool timed = true;
};

struct PlanStats {
  std::uint64_t expansions = 0;  ///< nodes taken off the open list and expanded (or ant/particle
                                 ///< steps for ACO/PSO: iterations x colony size)
  double time_us = 0.0;          ///< wall-clock time of solve(), microseconds (0 unless timed)
  double length_cells = 0.0;     ///< Euclidean length of the path polyline, in cell sizes
  double length_m = 0.0;         ///< length_cells x cell size (m)
};

struct PlanResult {
  PlanStatus status = PlanStatus::NoPath;
  /// Vertices of a polyline through cell centres, start first. Graph searches (Dijkstra, A*,
  /// JPS) list every cell; any-angle planners (Theta*, PSO) list only the turning points, each
  /// consecutive pair in line of sight. Empty for Timeout / Invalid* / NoPath.
  std::vector<Cell> path;
  PlanStats stats;
  Cell start_used;  ///< the start after the thesis shift (== query.start otherwise)
};

/// Euclidean length of a polyline through cell centres, in cells.
double polyline_length(const std::vector<Cell>& path);

}  // namespace swarmmap::planning

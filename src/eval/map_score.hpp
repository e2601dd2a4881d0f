// Maps scored against the ground truth (issue 10, section 6). The world is rasterised at the
// map's cell size (world::rasterize: a cell is occupied when an obstacle overlaps it), the free
// cells a robot can reach are found by flood fill from its start, and a map's trinary belief
// (mapping::CellStateGrid, the header-only contract every map kind hands out) is compared with
// that truth cell by cell. Ground truth stays here in eval/; the brain never sees it.
//
// Frames: a map lives in its robot's frame. map_to_world is the pose of that frame in the world
// (for swarmmap's robots today the start offset with yaw 0: the frame the runner moves estimates
// by, see docs/metrics.md "Frames"). Each truth cell is compared with the map cell holding its
// centre (nearest-neighbour resampling: when the two lattices are offset by a fraction of a cell
// a surface cell may compare with its neighbour; rasterising at the map's cell size keeps that
// to surface cells).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/grid.hpp"
#include "core/pose2.hpp"
#include "mapping/map_geometry.hpp"
#include "world/world.hpp"

namespace swarmmap::eval {

/// The truth a map is scored against.
struct MapTruth {
  world::SourceGrid occupied;    ///< the world rasterised at the map's cell size (1 = obstacle)
  Grid<std::uint8_t> reachable;  ///< 1 = free and 4-connected to the start cell
  Grid<std::uint8_t> surface;    ///< 1 = occupied with a reachable 8-neighbour (what can be seen)
  /// 1 = occupied but only in part (a surface crosses the cell, part of it is floor) and beside a
  /// wholly occupied cell: the face of an obstacle thicker than a cell. Scored as right whether
  /// the map holds it Free or Occupied (docs/mapping.md, "Map accuracy with the motion model
  /// off"). A wall thinner than a cell has no such cells. All 0 for a bitmap world at its own
  /// resolution (its cells are exact).
  Grid<std::uint8_t> mixed;
  std::int64_t mixed_cells = 0;
  std::int64_t reachable_cells = 0;
  std::int64_t surface_cells = 0;
};

/// Rasterises `world` at cell_m (> 0) and flood-fills (4-connected) the free cells reachable
/// from start_world (world frame, m). Errors when cell_m <= 0 or the start lies outside the
/// raster or in an occupied cell.
MapTruth make_map_truth(const world::World& world, double cell_m, Vec2 start_world);
/// The same from several starts (a team): a free cell is reachable when 4-connected to any of
/// them. Error also when `starts_world` is empty.
MapTruth make_map_truth(const world::World& world, double cell_m,
                        const std::vector<Vec2>& starts_world);
/// The same with the truth's cells on the lattice through lattice_anchor (world frame): pass the
/// map's own cell corner in the world (a robot's grid: its frame's origin, the start offset) and
/// each map cell is compared with the truth cell covering the same square. On the world's
/// lattice a map offset by a fraction of a cell compares every surface cell with a truth cell
/// half wall, half floor (docs/mapping.md, "Map accuracy with the motion model off").
MapTruth make_map_truth(const world::World& world, double cell_m,
                        const std::vector<Vec2>& starts_world, Vec2 lattice_anchor);

struct MapScore {
  std::int64_t known_cells = 0;     ///< truth cells the map knows (Free or Occupied)
  std::int64_t agreeing_cells = 0;  ///< of those, where map and truth agree
  double map_accuracy = 0.0;        ///< agreeing / known (0 when the map knows nothing)
  std::int64_t map_occupied_cells = 0;
  double occupied_precision = 0.0;    ///< map-Occupied cells that are truth-occupied (0 if none)
  double occupied_recall = 0.0;       ///< truth surface cells the map holds Occupied
  std::int64_t explored_cells = 0;    ///< reachable truth-free cells the map holds Free
  double explored_fraction = 0.0;     ///< explored_cells / reachable cells
  std::int64_t false_free_cells = 0;  ///< truth-occupied cells the map holds Free
  std::int64_t false_occupied_cells = 0;  ///< truth-free cells the map holds Occupied
};

/// How one truth cell compares with the map: the one rule score_map counts by and the map-error
/// plot (report/map_error_plot) colours by.
enum class CellAgreement : std::uint8_t {
  Unknown = 0,      ///< the map holds the cell Unknown (or the cell lies outside the map)
  CorrectFree,      ///< truth free, map Free
  CorrectOccupied,  ///< truth occupied, map Occupied
  FalseFree,        ///< truth occupied, map Free: the dangerous error
  FalseOccupied,    ///< truth free, map Occupied
};

/// Compares truth cell (x, y) (in the truth raster, in bounds) with the map cell holding its
/// centre after moving that centre into the map frame by map_to_world's inverse.
CellAgreement compare_cell(const MapTruth& truth, const mapping::CellStateGrid& map,
                           const Pose2& map_to_world, int x, int y);

/// Scores a map (its cells in the map frame) placed in the world by map_to_world.
MapScore score_map(const MapTruth& truth, const mapping::CellStateGrid& map,
                   const Pose2& map_to_world);

/// One row of coverage.csv.
struct CoverageRow {
  double t_s = 0.0;
  double explored_fraction = 0.0;
  double map_accuracy = 0.0;
  std::int64_t false_free_cells = 0;
  std::int64_t known_cells = 0;
};

/// explored_fraction over time for one map (a robot's, or a team's merged map), and the times it
/// first reached 50 % and 90 % (the time of the first record at or above; records must come in
/// time order, Error otherwise).
class CoverageTracker {
 public:
  explicit CoverageTracker(std::string map_name) : name_(std::move(map_name)) {}
  void record(double t_s, const MapScore& score);
  const std::vector<CoverageRow>& rows() const { return rows_; }
  const std::string& map_name() const { return name_; }
  std::optional<double> t50_s() const { return t50_; }
  std::optional<double> t90_s() const { return t90_; }
  /// "t_s,map,explored_fraction,map_accuracy,false_free_cells,known_cells"
  static const char* csv_header();
  /// This tracker's rows as CSV lines (each ending in '\n'), map column = map_name().
  std::string csv_rows() const;

 private:
  std::string name_;
  std::vector<CoverageRow> rows_;
  std::optional<double> t50_, t90_;
};

/// The metrics.json keys of one map (docs/metrics.md, "Maps scored against the truth"):
/// map_accuracy, map_known_cells, occupied_precision, occupied_recall, explored_fraction,
/// false_free_cells, false_occupied_cells, t50_s and t90_s (null when not reached).
nlohmann::json to_json(const MapScore& score, const CoverageTracker& coverage);

}  // namespace swarmmap::eval

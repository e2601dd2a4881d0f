// A log-odds occupancy grid (Moravec & Elfes 1985; Thrun, Burgard & Fox, Probabilistic Robotics,
// ch. 9, eq. 9.7: l_t = l_{t-1} + inverse_sensor_model - l_0, l_0 = 0) with integer cells, as
// Cartographer's probability grid and OctoMap keep them: each cell holds log(p / (1 - p)) in
// hundredths (int16), a hit adds the hit increment, a miss adds the (negative) miss increment,
// and the sum is clamped so that a cell can change its mind after a bounded number of readings.
//
// Default numbers (OctoMap, Hornung et al., Autonomous Robots 34(3), 2013, sec. 3 and 5):
//   hit p = 0.7 (+85), miss p = 0.4 (-41), clamping p in [0.12, 0.97] (-199 .. +348).
// Trinary belief: Occupied when p >= 0.65 (ROS map_saver's threshold_occupied), Free when
// p <= 0.4 (one miss on an unseen cell), Unknown between and where nothing was ever seen. So one
// reading makes a cell known; a cell with one hit and one miss (p = 0.61) is contested: Unknown.
//
// Cell indices are GLOBAL and never shift: cell (i, j) covers [i c, (i+1) c) x [j c, (j+1) c) in
// the map frame (c = cell_m), anchored at the frame's origin. The grid stores a window of them
// that grows (in whole chunks of chunk_cells, with margin_cells to spare) as readings reach new
// places; growing copies the window, a query outside it reads "never seen". geometry() says
// where the stored window lies.
//
// One update per cell per scan (Cartographer's rule): insert() stamps every cell it updates with
// the scan's number, and a cell already stamped by this scan is left alone. Hits are applied
// before misses, so a cell that one beam hits and another crosses counts as a hit.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "core/grid.hpp"
#include "core/vec2.hpp"
#include "mapping/map_geometry.hpp"

namespace swarmmap::mapping {

/// Log-odds are stored in these units: l = log(p / (1 - p)) * kLogOddsScale, rounded.
inline constexpr double kLogOddsScale = 100.0;

/// log(p / (1 - p)) * kLogOddsScale, rounded to the nearest integer (p in (0, 1)).
std::int16_t log_odds_of(double probability);
/// The probability of a stored log-odds value.
double probability_of(std::int16_t log_odds);

struct OccupancyGridConfig {
  double cell_m = 0.025;             ///< cell edge (m), > 0; 2.5 cm for the 3pi+
  double hit_probability = 0.7;      ///< p of a cell a reading ends in (OctoMap)
  double miss_probability = 0.4;     ///< p of a cell a reading passes through (OctoMap)
  double min_probability = 0.12;     ///< clamping, lower (OctoMap: l_min = -2)
  double max_probability = 0.97;     ///< clamping, upper (OctoMap: l_max = 3.5)
  double occupied_threshold = 0.65;  ///< Occupied when p >= this (map_saver's 65 %)
  double free_threshold = 0.4;       ///< Free when p <= this
  int chunk_cells = 64;              ///< the stored window's edges are multiples of this
  int margin_cells = 64;             ///< grown this far beyond what a scan needs
};

/// An inclusive-exclusive box of global cell indices [x0, x1) x [y0, y1); empty when x0 >= x1.
struct CellBox {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool empty() const { return x0 >= x1 || y0 >= y1; }
  bool contains(int x, int y) const { return x >= x0 && x < x1 && y >= y0 && y < y1; }
  /// The smallest box holding both (an empty box adds nothing).
  CellBox united(const CellBox& o) const;
  CellBox intersected(const CellBox& o) const;
  bool operator==(const CellBox&) const = default;
};

/// One scan's readings in the map frame: cells hit (occupied) and segments crossed (free). Reused
/// from scan to scan (clear() keeps the capacity), so building one allocates nothing once warm.
struct ScanUpdate {
  struct Segment {
    Vec2 from, to;  ///< map frame (m); every cell from `from`'s to `to`'s is a miss
  };
  std::vector<Vec2> hits;  ///< map frame (m); the cell holding each point is a hit
  std::vector<Segment> free;
  void clear() {
    hits.clear();
    free.clear();
  }
  bool empty() const { return hits.empty() && free.empty(); }
};

class OccupancyGrid {
 public:
  /// Errors (swarmmap::Error) on cell_m <= 0, probabilities outside
  /// 0 < min <= free < 0.5 < occupied <= max < 1 with miss < 0.5 < hit, or chunk/margin < 1.
  explicit OccupancyGrid(OccupancyGridConfig config = {});

  const OccupancyGridConfig& config() const { return config_; }
  double cell_m() const { return config_.cell_m; }

  /// The global cell holding map-frame coordinate v (m).
  int cell_index(double v) const;
  /// The stored window (cell (0, 0) of it is global cell (window().x0, window().y0)).
  const CellBox& window() const { return window_; }
  /// The stored window as a MapGeometry (origin = x0 * cell_m, y0 * cell_m).
  MapGeometry geometry() const;

  // --- Queries (global cell indices; outside the window a cell reads as never seen) ---
  std::int16_t log_odds(int x, int y) const {
    if (!window_.contains(x, y)) return 0;
    return cells_[static_cast<std::size_t>(y - window_.y0) * stride_ + (x - window_.x0)].log_odds;
  }
  double probability(int x, int y) const { return probability_of(log_odds(x, y)); }
  CellState state(int x, int y) const { return state_of(log_odds(x, y)); }
  CellState state_of(std::int16_t log_odds) const;
  /// The trinary belief over the stored window, or over `box` (cells outside the window Unknown).
  CellStateGrid snapshot() const { return snapshot(window_); }
  CellStateGrid snapshot(const CellBox& box) const;
  /// Raw log-odds over `box` (0 outside the window), row y = box.y0 first: for fusion and deltas.
  Grid<std::int16_t> log_odds_window(const CellBox& box) const;
  /// Integer thresholds the states use: Free when l <= free_log_odds(), Occupied when
  /// l >= occupied_log_odds(). Also the clamping limits and increments, in stored units.
  std::int16_t free_log_odds() const { return free_l_; }
  std::int16_t occupied_log_odds() const { return occupied_l_; }
  std::int16_t hit_log_odds() const { return hit_l_; }
  std::int16_t miss_log_odds() const { return miss_l_; }
  std::int16_t min_log_odds() const { return min_l_; }
  std::int16_t max_log_odds() const { return max_l_; }

  // --- Updates ---
  /// Applies one scan: grows the window to hold every point, then one hit per hit cell and one
  /// miss per crossed cell not already updated by this scan. Allocates only when the window grows.
  /// Error (before any cell changes) when a point is not finite or the window would grow past
  /// its limit.
  void insert(const ScanUpdate& scan);
  /// Grows the stored window to hold `box` (plus the margin, rounded out to chunks).
  void reserve(const CellBox& box);
  /// Adds another grid's log-odds cell by cell, clamped to this grid's limits (fusing maps in
  /// one frame: Thrun et al. eq. 9.7 summed over robots). The other grid must have the same cell
  /// size (Error otherwise); its global indices are the same lattice, so cells add one to one.
  void add_log_odds(const OccupancyGrid& other);
  /// The same for a raw window of log-odds whose cell (0, 0) is global cell (x0, y0).
  void add_log_odds(int x0, int y0, const Grid<std::int16_t>& cells);

  // --- Change tracking ---
  /// Increases by one with every insert() or add_log_odds() that touched cells.
  std::uint64_t version() const { return version_; }
  /// A box holding every cell changed since the last mark_clean() (it may also hold cells that
  /// were touched without changing, e.g. already at a clamping limit). Empty when none.
  const CellBox& dirty_box() const { return dirty_; }
  void mark_clean() { dirty_ = {}; }
  /// For any number of readers, each remembering the version() it last saw (a planner, each
  /// teammate's last acknowledged delta): the chunks (chunk_cells square, clipped to the window)
  /// with a change after `version`, row by row from the south-west. Conservative as dirty_box().
  std::vector<CellBox> changed_chunks_since(std::uint64_t version) const;

  /// Cells with a value other than 0 (ever seen and not back at exactly even odds).
  std::int64_t known_cells() const;

 private:
  struct Cell {
    std::int16_t log_odds = 0;
    std::uint16_t stamp = 0;  ///< number of the last scan that updated the cell
  };
  std::uint16_t next_stamp();
  Cell* cell_ptr(int x, int y) {
    return &cells_[static_cast<std::size_t>(y - window_.y0) * stride_ + (x - window_.x0)];
  }

  OccupancyGridConfig config_;
  double inv_cell_ = 0.0;
  std::int16_t hit_l_ = 0, miss_l_ = 0, min_l_ = 0, max_l_ = 0, free_l_ = 0, occupied_l_ = 0;
  CellBox window_;
  std::size_t stride_ = 0;  ///< cells per stored row = window_.x1 - window_.x0
  std::vector<Cell> cells_;
  std::uint16_t stamp_ = 0;
  std::uint64_t version_ = 0;
  CellBox dirty_;
  /// Per chunk of the window (row-major, chunk_cells square): the version of its last change.
  std::vector<std::uint64_t> chunk_version_;
  void mark_changed(const CellBox& box);
};

}  // namespace swarmmap::mapping

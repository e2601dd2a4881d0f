// Jump Point Search (Harabor & Grastien, "Online Graph Pruning for Pathfinding on Grid Maps",
// AAAI 2011), in the variant without corner cutting (a diagonal move needs both side cells
// free, the Moving AI rule), so its lengths equal 8-connected A*'s. Pruning rules of that
// variant: diagonal moves have no forced neighbours; a straight move in direction d stops at a
// cell n when a perpendicular neighbour n + p is free and the cell behind it, n - d + p, is
// blocked (n + p cannot be reached from the parent any cheaper than through n). A diagonal jump
// stops where either of its two straight sub-jumps finds a jump point. Straight jumps scan 64
// cells at a time on bit rows (row_bitset.hpp; Harabor & Grastien, ICAPS 2014): the map is kept
// as bits four times (as is, mirrored, transposed, transposed and mirrored) so that each of the
// four straight directions is an eastward scan on one of them. JumpMode::Precomputed replaces
// both scans with JPS+ table lookups (jump_distances.hpp), built once per map on the first query
// and reused by every later one; the jump points, hence paths and expansions, are the same as
// the online scans'. JumpMode::Auto (the default) takes the table on maps small enough for it
// to stay in cache and on larger maps where most free cells have a diagonal move (rooms, open
// areas, scattered obstacles); on larger maps of narrow corridors it keeps only the table's
// diagonal half (JumpMode::DiagonalTable) and scans straight jumps (docs/planning.md has the
// measurements).
// One addition to the published algorithm, in both modes: a diagonal jump that stops at a cell
// because a straight jump from there reaches the goal generates the goal too (with that cell as
// its parent), which ends the search one expansion earlier and keeps it optimal (the reasoning
// is at the call in solve()).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "planning/graph_search.hpp"
#include "planning/grid_map.hpp"
#include "planning/jump_distances.hpp"
#include "planning/plan_types.hpp"
#include "planning/row_bitset.hpp"
#include "planning/search_buffers.hpp"
#include "planning/termination.hpp"

namespace swarmmap::planning {

enum class JumpMode {
  Online,       ///< bit-row scans on every jump
  Precomputed,  ///< JPS+ distance table (falls back to Online on maps wider or taller than
                ///< JumpDistances::kMaxSide)
  /// Straight jumps by bit-row scans, diagonal jumps from the four diagonal JPS+ distances
  /// (8 bytes per cell; falls back to Online as Precomputed does)
  DiagonalTable,
  /// Precomputed on maps of at most kAutoTableCells padded cells and on larger ones where at
  /// least half the free cells have a diagonal move, else DiagonalTable
  Auto,
};

/// Largest padded map (cells) on which JumpMode::Auto always builds the JPS+ table: 16 bytes per
/// cell, so 1 MiB, the L2 cache of this kind of core. On the 49 x 49 arena the table makes JPS
/// about 2.7x faster than the bit-row scans. On larger maps Auto takes the whole table too when
/// at least half the free cells have a diagonal move (rooms64 1.3x, open 1.6x, random512-10-0
/// 1.1x faster than the diagonal half, 2026-12-17), but not on a maze of one-cell corridors
/// (maze512-1-0, no diagonal move anywhere): there the table's lookups miss the cache and were
/// 1.35x slower than the bit-row scans (0.5 byte per cell in all), so it keeps the scans for
/// straight jumps and looks diagonal jumps up (JumpMode::DiagonalTable). The table is built
/// whole in both cases (the diagonal half is derived from it), so the choice costs no build time.
inline constexpr std::size_t kAutoTableCells = 65536;

class JumpPointSearch {
 public:
  explicit JumpPointSearch(const GridMap& map, JumpMode mode = JumpMode::Auto);
  /// Always 8-connected without corner cutting (query.connectivity and corner_cutting are
  /// ignored). When the goal is not reached the closest-reachable path comes from an A* run on
  /// the same map (JPS closes only jump points); its expansions are added to the stats.
  PlanResult solve(const PlanQuery& query, Termination termination = {});
  /// Builds what JPS derives from the map (the jump table, when used) and allocates the
  /// per-query buffers now, so the first query's time is its own.
  void prepare();
  /// One jump from free cell `from` in direction (dx, dy) toward `goal` (both in the map): the
  /// jump point it stops at (possibly the goal), or nullopt when it runs into an obstacle.
  std::optional<Cell> jump(Cell from, int dx, int dy, Cell goal);
  /// Online, or Precomputed or DiagonalTable once the table is in use.
  JumpMode mode() const {
    return !table_.empty()      ? JumpMode::Precomputed
           : !diagonal_.empty() ? JumpMode::DiagonalTable
                                : JumpMode::Online;
  }

 private:
  enum Direction { kEast, kWest, kNorth, kSouth };  // +x, -x, +y, -y
  /// From padded cell (x, y) along dir: the padded index of the jump point, or 0 for none.
  std::uint32_t jump_straight(int x, int y, Direction dir) const;
  /// *to_goal is set when the jump stopped because a straight sub-jump reaches the goal.
  std::uint32_t jump_diagonal(int x, int y, int dx, int dy, bool* to_goal) const;
  /// Eastward scan in one frame: the frame x of the jump point, or -1.
  static int scan_east(const RowBitset& bits, int x, int y, int goal_x, int goal_y);
  /// The same jumps from the JPS+ table, from padded cell c = (x, y): the number of steps to
  /// the jump point, 0 for none.
  int table_straight(std::uint32_t c, int x, int y, Direction dir) const;
  int table_diagonal(std::uint32_t c, int x, int y, int dx, int dy, bool* to_goal) const;
  /// As table_diagonal, from the diagonal table; the goal test's straight jump is a scan.
  int diagonal_lookup(std::uint32_t c, int x, int y, int dx, int dy, bool* to_goal) const;
  void set_goal(Cell goal);
  /// Builds the table on first use: a Planner made for A* queries only never pays for it.
  void ensure_table() {
    if (want_table_ && table_.empty()) table_ = JumpDistances(*map_);
    if (want_diagonal_ && diagonal_.empty()) build_diagonal();
  }
  void build_diagonal();

  /// One generated jump point of the current query. JPS generates a handful of nodes per query
  /// on open maps, so they live in a small pool in creation order (one or two cache lines and
  /// pages touched, instead of a record per map cell), with their coordinates kept so that
  /// expansions and the path need no index division. 32-byte aligned so that a node's address
  /// is its index shifted (28 bytes of fields; a little faster per arena query).
  struct alignas(32) Node {
    std::uint32_t cell;      ///< padded index
    std::int32_t x, y;       ///< padded coordinates
    std::uint32_t straight;  ///< axis moves on the best path so far
    std::uint32_t diagonal;  ///< diagonal moves on it
    std::uint32_t parent;    ///< node index; the start is its own parent
    bool closed;
  };

  const GridMap* map_;
  GraphSearch fallback_;
  bool want_table_ = false;
  bool want_diagonal_ = false;
  JumpDistances table_;
  /// DiagonalTable mode: JumpDistances' entries 4 .. 7 (NE, NW, SE, SW) of every padded cell.
  std::vector<std::array<std::int16_t, 4>> diagonal_;
  // Sparse-set lookup from cell to node (Briggs & Torczon 1993): slot_[cell] is trusted only when
  // it points at a node of this query holding that cell, so a query never clears slot_.
  std::vector<std::uint32_t> slot_;
  std::vector<Node> nodes_;      // a buffer: solve() tracks how many slots are in use
  OpenList open_;                // entries name node indices
  RowBitset frames_[4];          // indexed by Direction
  int stride_ = 0;               // padded width
  int rows_ = 0;                 // padded height
  int goal_x_ = 0, goal_y_ = 0;  // padded coordinates
  std::uint32_t goal_ = 0;
};

}  // namespace swarmmap::planning

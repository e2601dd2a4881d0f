// The planners as they were before the speed work of issue 14 item 34 (commit fb9895c): a
// verbatim copy of src/planning/{search_buffers.hpp, graph_search.*, jump_distances.*,
// row_bitset.hpp, jump_point_search.*} and two helpers of search_common.cpp, moved into
// namespace swarmmap::legacy, so that planning_maps_bench can time the old and the new code on
// the same maps in the same run. Bench only; never used by the system.
#pragma once

#include <algorithm>
#include <array>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <numbers>
#include <optional>
#include <vector>

#include "core/error.hpp"
#include "planning/grid_map.hpp"
#include "planning/plan_types.hpp"
#include "planning/search_common.hpp"
#include "planning/termination.hpp"

// NOLINTBEGIN

// ---- search_buffers.hpp
// Flat per-cell state shared by the graph searches: g-value, parent and a generation stamp per
// cell in one 24-byte record (one cache line touch per relaxation), so a new query costs nothing
// to reset (a cell whose stamp is older than the query's is unseen). Unweighted searches also
// keep g exactly as (straight, diagonal) move counts, g = straight + sqrt2 * diagonal computed
// afresh each time: equal path costs then give bit-equal doubles, so ties on f are real ties and
// the tie-break below works. Open list: a binary min-heap of (f, g, cell) ordered by f, then
// larger g (deeper nodes first on ties, which saves many expansions on octile grids), in front
// of which sits a LIFO stack for entries whose f equals the f just popped: with a consistent
// heuristic no open entry has a smaller f, so they may be expanded next in any order without
// touching the heap (O(1) instead of O(log n); on octile grids most successors tie on f). The
// stack is last-in first-out, so the deepest tied node comes first, as the tie-break wants.

#include <algorithm>
#include <cstdint>
#include <vector>

namespace swarmmap::legacy {
using namespace swarmmap::planning;

struct OpenEntry {
  double f;
  float g;             ///< only breaks ties
  std::uint32_t cell;  ///< padded cell index (JPS: index into its node pool)
};

struct CellState {
  double g;
  std::uint32_t parent;
  std::uint32_t stamp;
  std::uint32_t straight;  ///< axis moves on the best path so far (unweighted searches)
  std::uint32_t diagonal;  ///< diagonal moves on it
};

class OpenList {
 public:
  void clear() { heap_.clear(), tied_.clear(); }
  bool empty() const { return heap_.empty() && tied_.empty(); }
  std::size_t size() const { return heap_.size() + tied_.size(); }
  /// An entry whose f equals the f of the entry last popped (the current minimum).
  void push_tied(OpenEntry e) { tied_.push_back(e); }
  /// push_tied when e.f == current_f (exact: the callers' f values are exact sums), else push.
  void push(OpenEntry e, double current_f) {
    if (e.f == current_f)
      tied_.push_back(e);
    else
      push(e);
  }
  void push(OpenEntry e) {
    heap_.push_back(e);
    std::size_t i = heap_.size() - 1;
    while (i > 0) {
      const std::size_t p = (i - 1) / 2;
      if (!before(e, heap_[p])) break;
      heap_[i] = heap_[p];
      i = p;
    }
    heap_[i] = e;
  }
  OpenEntry pop() {
    if (!tied_.empty()) {
      const OpenEntry e = tied_.back();
      tied_.pop_back();
      return e;
    }
    const OpenEntry top = heap_.front();
    const OpenEntry last = heap_.back();
    heap_.pop_back();
    const std::size_t n = heap_.size();
    if (n > 0) {
      std::size_t i = 0;
      for (;;) {
        std::size_t c = 2 * i + 1;
        if (c >= n) break;
        if (c + 1 < n && before(heap_[c + 1], heap_[c])) ++c;
        if (!before(heap_[c], last)) break;
        heap_[i] = heap_[c];
        i = c;
      }
      heap_[i] = last;
    }
    return top;
  }

 private:
  static bool before(const OpenEntry& a, const OpenEntry& b) {
    return a.f < b.f || (a.f == b.f && a.g > b.g);
  }
  std::vector<OpenEntry> heap_;
  std::vector<OpenEntry> tied_;
};

class SearchBuffers {
 public:
  /// Prepares for a new query on a padded grid of `size` cells.
  /// Grown only: a cell stamped by an older query reads as unseen, so a smaller grid uses the
  /// front of the buffer, and one that changes size allocates only when larger than any before.
  void begin(std::size_t size) {
    if (stamp_ >= 0xFFFFFFF0u) {
      state.assign(std::max(size, state.size()), CellState{0.0, 0, 0, 0, 0});
      stamp_ = 0;
    } else if (state.size() < size) {
      state.resize(size, CellState{0.0, 0, 0, 0, 0});
    }
    stamp_ += 2;
    open.clear();
  }
  /// Allocates for a grid of `size` cells now (a query then allocates nothing).
  void reserve(std::size_t size) {
    if (state.size() < size) state.resize(size, CellState{0.0, 0, 0, 0, 0});
  }
  bool seen(std::uint32_t i) const { return state[i].stamp >= stamp_; }
  bool closed(std::uint32_t i) const { return state[i].stamp == stamp_ + 1; }
  void mark_seen(std::uint32_t i) { state[i].stamp = stamp_; }
  void mark_closed(std::uint32_t i) { state[i].stamp = stamp_ + 1; }
  std::uint32_t current_stamp() const { return stamp_; }

  std::vector<CellState> state;
  OpenList open;

 private:
  std::uint32_t stamp_ = 0;
};

}  // namespace swarmmap::legacy

// ---- row_bitset.hpp
// A grid of bits stored row by row in 64-bit words, for scanning 64 cells per step with
// count-trailing-zeros (the block-based jumps of Harabor & Grastien, "Improving Jump Point
// Search", ICAPS 2014). Bit x of row y is cell x of that row; every row has one spare zero word
// at its end so a 64-bit window starting anywhere in the row can be read without a bounds check.

#include <cstdint>
#include <vector>

namespace swarmmap::legacy {
using namespace swarmmap::planning;

class RowBitset {
 public:
  RowBitset() = default;
  RowBitset(int rows, int bits_per_row)
      : rows_(rows),
        words_(bits_per_row / 64 + 2),
        data_(static_cast<std::size_t>(rows) * words_, 0) {}

  void set(int row, int bit) {
    data_[static_cast<std::size_t>(row) * words_ + (bit >> 6)] |= std::uint64_t{1} << (bit & 63);
  }
  /// Bits pos .. pos + 63 of the row (pos >= 0), bit 0 of the result = bit pos.
  std::uint64_t window(int row, int pos) const {
    const std::uint64_t* w = data_.data() + static_cast<std::size_t>(row) * words_ + (pos >> 6);
    const int s = pos & 63;
    return s == 0 ? w[0] : (w[0] >> s) | (w[1] << (64 - s));
  }
  int rows() const { return rows_; }

 private:
  int rows_ = 0;
  int words_ = 0;
  std::vector<std::uint64_t> data_;
};

}  // namespace swarmmap::legacy

// ---- jump_distances.hpp
// JPS+ jump distances (Harabor & Grastien, "Improving Jump Point Search", ICAPS 2014, offline
// pruning; the table layout follows the JPS+ idea they describe): for every free cell and each of
// the 8 directions, how far the goal-free jump from that cell goes, computed once per map in
// O(8 N). A value k > 0 means the jump stops at a jump point k steps away; k <= 0 means it runs
// into an obstacle after -k free steps. The rules are those of jump_point_search.hpp (no corner
// cutting): a straight jump stops at a cell with a forced neighbour, a diagonal jump at a cell
// from which either straight sub-jump stops. A query then adds only its goal: the goal ends a
// straight jump when it lies on the ray within reach, and a diagonal jump at the cell where the
// diagonal crosses the goal's row or column when a straight jump from there reaches the goal.

#include <array>
#include <cstdint>
#include <vector>

namespace swarmmap::legacy {
using namespace swarmmap::planning;

class JumpDistances {
 public:
  /// Directions, as (dx, dy) steps: E, W, N, S, NE, NW, SE, SW (N = +y).
  static constexpr std::array<std::array<int, 2>, 8> kSteps{
      {{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {1, 1}, {-1, 1}, {1, -1}, {-1, -1}}};
  /// Largest padded width or height the 16-bit table can hold.
  static constexpr int kMaxSide = 32767;

  JumpDistances() = default;
  /// Requires map.stride() and map.height() + 2 <= kMaxSide.
  explicit JumpDistances(const GridMap& map);

  /// All 8 distances of padded cell i, indexed like kSteps (one 16-byte record per cell).
  const std::array<std::int16_t, 8>& at(std::uint32_t i) const { return table_[i]; }
  bool empty() const { return table_.empty(); }

  /// Index into kSteps of the step (dx, dy), each in {-1, 0, 1}, not both 0.
  static int direction(int dx, int dy) {
    static constexpr int kIndex[3][3] = {{7, 3, 6}, {1, -1, 0}, {5, 2, 4}};  // [dy + 1][dx + 1]
    return kIndex[dy + 1][dx + 1];
  }

 private:
  std::vector<std::array<std::int16_t, 8>> table_;
};

}  // namespace swarmmap::legacy

// ---- graph_search.hpp
// Dijkstra and A* on a grid: one templated best-first search (Hart, Nilsson & Raphael 1968)
// where Dijkstra is A* with h = 0. The heuristic matches the moves so it stays consistent:
// Manhattan for 4-connected, octile (max - min + sqrt2 * min of |dx|, |dy|) for 8-connected.
// Costs: 1 per axis move, sqrt 2 per diagonal, times the entered cell's cost factor when the map
// carries a costmap. Flat arrays and generation stamps (search_buffers.hpp): no allocation or
// clearing per query once warm.

namespace swarmmap::legacy {
using namespace swarmmap::planning;

enum class Heuristic { Zero, Matching };

class GraphSearch {
 public:
  /// The map must outlive the search object.
  explicit GraphSearch(const GridMap& map) : map_(&map) {}
  /// Dijkstra with Heuristic::Zero, A* with Heuristic::Matching (Manhattan or octile).
  /// Approximate when the goal is blocked or unreachable (the search then exhausts the start's
  /// component and returns the path to the closed cell closest to the goal).
  PlanResult solve(const PlanQuery& query, Heuristic heuristic, Termination termination = {});

  /// Allocates the search's buffers for the map now, so the first query's time is its own.
  void prepare();

  /// Buffers of the last query (for planners that reuse a finished search).
  const SearchBuffers& buffers() const { return buffers_; }

 private:
  template <bool kEight, bool kHeuristic, bool kWeighted>
  PlanResult run(const PlanQuery& query, Cell start, Termination& termination);
  /// Dijkstra when every step costs 1 (4-connected, no costmap): a bucket queue with one
  /// bucket per distance (Dial 1969) degenerates to a FIFO, so this is breadth-first order,
  /// O(1) per operation instead of a heap's O(log n), with the same closed set and result.
  PlanResult run_unit_cost_dijkstra(const PlanQuery& query, Cell start, Termination& termination);
  void size_fifo();

  const GridMap* map_;
  SearchBuffers buffers_;
  // Compact state of the unit-cost search (4 bytes per cell each, so more of it stays in cache).
  std::vector<std::uint32_t> fifo_, fifo_stamp_, fifo_parent_;
  std::uint32_t fifo_generation_ = 0;
};

}  // namespace swarmmap::legacy

// ---- jump_point_search.hpp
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
// the online scans'. JumpMode::Auto (the default) takes the table only on maps small enough for
// it to stay in cache, where it is the faster (docs/planning.md has the measurements).
// One addition to the published algorithm, in both modes: a diagonal jump that stops at a cell
// because a straight jump from there reaches the goal generates the goal too (with that cell as
// its parent), which ends the search one expansion earlier and keeps it optimal (the reasoning
// is at the call in solve()).

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

namespace swarmmap::legacy {
using namespace swarmmap::planning;

enum class JumpMode {
  Online,       ///< bit-row scans on every jump
  Precomputed,  ///< JPS+ distance table (falls back to Online on maps wider or taller than
                ///< JumpDistances::kMaxSide)
  Auto,         ///< Precomputed on maps of at most kAutoTableCells padded cells, else Online
};

/// Largest padded map (cells) on which JumpMode::Auto builds the JPS+ table: 16 bytes per cell,
/// so 1 MiB, the L2 cache of this kind of core. On the 49 x 49 arena the table makes JPS about
/// 2.7x faster than the bit-row scans; on the 512 x 512 Moving AI maps (a 4 MiB table) the
/// scans over bit rows (0.5 byte per cell in all) are as fast on random512-10-0 and about 1.5x
/// faster on maze512-1-0, whose lookups miss the cache.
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
  /// Online, or Precomputed once the table is in use.
  JumpMode mode() const { return table_.empty() ? JumpMode::Online : JumpMode::Precomputed; }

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
  void set_goal(Cell goal);
  /// Builds the table on first use: a Planner made for A* queries only never pays for it.
  void ensure_table() {
    if (want_table_ && table_.empty()) table_ = JumpDistances(*map_);
  }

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
  JumpDistances table_;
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

}  // namespace swarmmap::legacy

// ---- search_common.cpp (the two helpers that use SearchBuffers)
namespace swarmmap::legacy {
using namespace swarmmap::planning;
inline std::vector<Cell> trace_path(const GridMap& map, const SearchBuffers& b,
                                    std::uint32_t target) {
  std::vector<Cell> path;
  std::uint32_t i = target;
  for (;;) {
    path.push_back(map.cell(i));
    const std::uint32_t p = b.state[i].parent;
    if (p == i) break;
    i = p;
  }
  std::reverse(path.begin(), path.end());
  return path;
}

inline std::uint32_t closest_closed_cell(const GridMap& map, const SearchBuffers& b, Cell goal) {
  std::uint32_t best = 0;
  long long best_d2 = std::numeric_limits<long long>::max();
  double best_g = std::numeric_limits<double>::infinity();
  for (int y = 0; y < map.height(); ++y)
    for (int x = 0; x < map.width(); ++x) {
      const std::uint32_t i = map.index({x, y});
      if (!b.closed(i)) continue;
      const long long dx = x - goal.x, dy = y - goal.y;
      const long long d2 = dx * dx + dy * dy;
      if (d2 < best_d2 || (d2 == best_d2 && b.state[i].g < best_g)) {
        best = i;
        best_d2 = d2;
        best_g = b.state[i].g;
      }
    }
  return best;
}
}  // namespace swarmmap::legacy

// ---- jump_distances.cpp

#include "core/error.hpp"

namespace swarmmap::legacy {
using namespace swarmmap::planning;

JumpDistances::JumpDistances(const GridMap& map) {
  const int W = map.stride(), H = map.height() + 2;
  if (W > kMaxSide || H > kMaxSide)
    throw Error(__FILE__, __LINE__, "map too large for 16-bit jump distances");
  const std::uint8_t* P = map.free_cells();
  table_.assign(map.padded_size(), std::array<std::int16_t, 8>{});
  // One step further than the value at the next cell: a jump point stays a jump point, a wall
  // one more free step away.
  auto extend = [](std::int16_t next) {
    return static_cast<std::int16_t>(next > 0 ? next + 1 : next - 1);
  };
  // Straight directions: n = c + d is a jump point when a side cell n + p is free and the cell
  // behind it, n - d + p, is blocked. Each pass visits cells against the direction, so the next
  // cell's value is ready.
  for (int k = 0; k < 4; ++k) {
    const int dx = kSteps[k][0], dy = kSteps[k][1];
    const int d = dx + dy * W, p = dx != 0 ? W : 1;  // step and its perpendicular
    for (int yi = 1; yi < H - 1; ++yi) {
      const int y = dy > 0 ? H - 1 - yi : yi;
      for (int xi = 1; xi < W - 1; ++xi) {
        const int x = dx > 0 ? W - 1 - xi : xi;
        const std::uint32_t c = static_cast<std::uint32_t>(y * W + x);
        if (!P[c]) continue;
        const std::uint32_t n = c + d;
        std::int16_t v = 0;
        if (P[n]) {
          const bool forced = (P[n + p] && !P[n - d + p]) || (P[n - p] && !P[n - d - p]);
          v = forced ? 1 : extend(table_[n][k]);
        }
        table_[c][k] = v;
      }
    }
  }
  // Diagonals: the move needs both side cells free; n stops the jump when a straight sub-jump
  // from it (horizontal kh or vertical kv) stops at a jump point.
  for (int k = 4; k < 8; ++k) {
    const int dx = kSteps[k][0], dy = kSteps[k][1];
    const int kh = direction(dx, 0), kv = direction(0, dy);
    const int d = dx + dy * W;
    for (int yi = 1; yi < H - 1; ++yi) {
      const int y = dy > 0 ? H - 1 - yi : yi;
      for (int x = 1; x < W - 1; ++x) {
        const std::uint32_t c = static_cast<std::uint32_t>(y * W + x);
        if (!P[c]) continue;
        const std::uint32_t n = c + d;
        std::int16_t v = 0;
        if (P[n] && P[c + dx] && P[c + dy * W])
          v = (table_[n][kh] > 0 || table_[n][kv] > 0) ? 1 : extend(table_[n][k]);
        table_[c][k] = v;
      }
    }
  }
}

}  // namespace swarmmap::legacy

// ---- graph_search.cpp

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <numbers>

namespace swarmmap::legacy {
using namespace swarmmap::planning;

PlanResult GraphSearch::solve(const PlanQuery& q, Heuristic h, Termination term) {
  const auto t0 =
      q.timed ? std::chrono::steady_clock::now() : std::chrono::steady_clock::time_point{};
  term.start();
  Cell start;
  PlanResult r;
  if (auto early = check_query(*map_, q, &start)) {
    r = *early;
  } else {
    const bool eight = q.connectivity == Connectivity::Eight;
    const bool heur = h == Heuristic::Matching;
    const bool w = map_->weighted();
    if (eight) {
      if (heur)
        r = w ? run<true, true, true>(q, start, term) : run<true, true, false>(q, start, term);
      else
        r = w ? run<true, false, true>(q, start, term) : run<true, false, false>(q, start, term);
    } else {
      if (heur)
        r = w ? run<false, true, true>(q, start, term) : run<false, true, false>(q, start, term);
      else
        r = w ? run<false, false, true>(q, start, term) : run_unit_cost_dijkstra(q, start, term);
    }
  }
  if (r.stats.length_cells == 0) set_lengths(*map_, &r);  // else set from the move counts
  if (q.timed)
    r.stats.time_us =
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

void GraphSearch::prepare() {
  buffers_.reserve(map_->padded_size());
  size_fifo();
}

void GraphSearch::size_fifo() {
  const GridMap& m = *map_;
  if (fifo_stamp_.size() != m.padded_size() || fifo_generation_ == 0xFFFFFFFFu) {
    fifo_stamp_.assign(m.padded_size(), 0);
    fifo_parent_.resize(m.padded_size());
    fifo_.resize(m.padded_size());
    fifo_generation_ = 0;
  }
}

PlanResult GraphSearch::run_unit_cost_dijkstra(const PlanQuery& q, Cell start, Termination& term) {
  const GridMap& m = *map_;
  const std::uint8_t* P = m.free_cells();
  const int W = m.stride();
  const std::uint32_t s = m.index(start), t = m.index(q.goal);
  size_fifo();
  const std::uint32_t gen = ++fifo_generation_;
  std::uint32_t* reached = fifo_stamp_.data();
  std::uint32_t* parent = fifo_parent_.data();
  std::uint32_t* fifo = fifo_.data();
  std::size_t head = 0, tail = 0;
  // With unit costs a cell's distance is final when it is first reached.
  reached[s] = gen;
  parent[s] = s;
  fifo[tail++] = s;
  auto trace = [&](std::uint32_t target) {
    std::vector<Cell> path;
    for (std::uint32_t i = target;; i = parent[i]) {
      path.push_back(m.cell(i));
      if (parent[i] == i) break;
    }
    std::reverse(path.begin(), path.end());
    return path;
  };
  PlanResult r;
  r.start_used = start;
  std::uint64_t expansions = 0;
  while (head < tail) {
    const std::uint32_t c = fifo[head++];
    if (c == t) {
      r.status = PlanStatus::Exact;
      r.path = trace(t);
      r.stats.expansions = expansions;
      return r;
    }
    if (term.should_stop(expansions)) {
      r.status = PlanStatus::Timeout;
      r.stats.expansions = expansions;
      return r;
    }
    ++expansions;
    for (const int d : {1, -1, W, -W}) {
      const std::uint32_t n = c + d;
      if (!P[n] || reached[n] == gen) continue;
      reached[n] = gen;
      parent[n] = c;
      fifo[tail++] = n;
    }
  }
  // The FIFO lists reached cells by nondecreasing distance, so the first closest one found
  // is also the nearest to the start among the closest (the tie rule of closest_closed_cell).
  std::uint32_t best = s;
  long long best_d2 = -1;
  for (std::size_t i = 0; i < tail; ++i) {
    const Cell c = m.cell(fifo[i]);
    const long long dx = c.x - q.goal.x, dy = c.y - q.goal.y, d2 = dx * dx + dy * dy;
    if (best_d2 < 0 || d2 < best_d2) best = fifo[i], best_d2 = d2;
  }
  r.status = PlanStatus::Approximate;
  r.path = trace(best);
  r.stats.expansions = expansions;
  return r;
}

template <bool kEight, bool kHeuristic, bool kWeighted>
PlanResult GraphSearch::run(const PlanQuery& q, Cell start, Termination& term) {
  const GridMap& m = *map_;
  const std::uint8_t* P = m.free_cells();
  const float* F = kWeighted ? m.cost_factors().data() : nullptr;
  const int W = m.stride();
  const std::uint32_t s = m.index(start), t = m.index(q.goal);
  // Goal in padded coordinates, so neighbour coordinates need no conversion.
  const int gx = q.goal.x + 1, gy = q.goal.y + 1;
  const bool cut = q.corner_cutting;

  // h as exact (straight, diagonal) counts, so f = g + h compares exactly (search_buffers.hpp).
  auto h_counts = [&](int x, int y, std::uint32_t* hs, std::uint32_t* hd) {
    if constexpr (!kHeuristic) {
      (void)x, (void)y;
      *hs = 0, *hd = 0;
    } else {
      const int dx = std::abs(x - gx), dy = std::abs(y - gy);
      if constexpr (kEight) {
        const int mn = dx < dy ? dx : dy, mx = dx < dy ? dy : dx;
        *hs = static_cast<std::uint32_t>(mx - mn), *hd = static_cast<std::uint32_t>(mn);
      } else {
        *hs = static_cast<std::uint32_t>(dx + dy), *hd = 0;
      }
    }
  };
  auto value = [](std::uint32_t straight, std::uint32_t diagonal) {
    return double(straight) + std::numbers::sqrt2 * double(diagonal);
  };

  SearchBuffers& b = buffers_;
  b.begin(m.padded_size());
  CellState* st = b.state.data();
  st[s].g = 0;
  st[s].parent = s;
  st[s].straight = st[s].diagonal = 0;
  b.mark_seen(s);
  {
    std::uint32_t hs, hd;
    h_counts(start.x + 1, start.y + 1, &hs, &hd);
    b.open.push({value(hs, hd), 0.0f, s});
  }

  PlanResult r;
  r.start_used = start;
  std::uint64_t expansions = 0;
  while (!b.open.empty()) {
    const OpenEntry e = b.open.pop();
    const std::uint32_t c = e.cell;
    if (b.closed(c)) continue;
    b.mark_closed(c);
    if (c == t) {
      r.status = PlanStatus::Exact;
      r.path = trace_path(m, b, t);
      if constexpr (!kWeighted) {
        // The length from the exact move counts, without a pass over the path.
        r.stats.length_cells = value(st[t].straight, st[t].diagonal);
        r.stats.length_m = r.stats.length_cells * m.cell_size_m();
      }
      r.stats.expansions = expansions;
      return r;
    }
    if (term.should_stop(expansions)) {
      r.status = PlanStatus::Timeout;
      r.stats.expansions = expansions;
      return r;
    }
    ++expansions;
    const int cy = static_cast<int>(c) / W, cx = static_cast<int>(c) - cy * W;
    const double gc = st[c].g;
    const std::uint32_t cs = st[c].straight, cd = st[c].diagonal;
    auto relax = [&](std::uint32_t n, int nx, int ny, bool diag) {
      if (b.closed(n)) return;
      CellState& sn = st[n];
      if constexpr (kWeighted) {
        const double ng = gc + (diag ? std::numbers::sqrt2 : 1.0) * F[n];
        if (!b.seen(n) || ng < sn.g) {
          sn.g = ng;
          sn.parent = c;
          b.mark_seen(n);
          std::uint32_t hs, hd;
          h_counts(nx, ny, &hs, &hd);
          b.open.push({ng + value(hs, hd), static_cast<float>(ng), n});
        }
      } else {
        const std::uint32_t ns = cs + (diag ? 0 : 1), nd = cd + (diag ? 1 : 0);
        const double ng = value(ns, nd);
        if (!b.seen(n) || ng < sn.g) {
          sn.g = ng;
          sn.parent = c;
          sn.straight = ns;
          sn.diagonal = nd;
          b.mark_seen(n);
          std::uint32_t hs, hd;
          h_counts(nx, ny, &hs, &hd);
          b.open.push({value(ns + hs, nd + hd), static_cast<float>(ng), n}, e.f);
        }
      }
    };
    const bool e_ = P[c + 1], w_ = P[c - 1], n_ = P[c + W], s_ = P[c - W];
    if (e_) relax(c + 1, cx + 1, cy, false);
    if (w_) relax(c - 1, cx - 1, cy, false);
    if (n_) relax(c + W, cx, cy + 1, false);
    if (s_) relax(c - W, cx, cy - 1, false);
    if constexpr (kEight) {
      if (P[c + 1 + W] && (cut || (e_ && n_))) relax(c + 1 + W, cx + 1, cy + 1, true);
      if (P[c - 1 + W] && (cut || (w_ && n_))) relax(c - 1 + W, cx - 1, cy + 1, true);
      if (P[c + 1 - W] && (cut || (e_ && s_))) relax(c + 1 - W, cx + 1, cy - 1, true);
      if (P[c - 1 - W] && (cut || (w_ && s_))) relax(c - 1 - W, cx - 1, cy - 1, true);
    }
  }
  // Goal blocked or in another component: the thesis returns the route that got closest.
  r.status = PlanStatus::Approximate;
  r.path = trace_path(m, b, closest_closed_cell(m, b, q.goal));
  r.stats.expansions = expansions;
  return r;
}

}  // namespace swarmmap::legacy

// ---- jump_point_search.cpp

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <numbers>

namespace swarmmap::legacy {
using namespace swarmmap::planning;
namespace {
constexpr std::uint32_t kNone = 0;  // padded index 0 is a border cell, never a jump point
int sign(int v) {
  return (v > 0) - (v < 0);
}
}  // namespace

JumpPointSearch::JumpPointSearch(const GridMap& map, JumpMode mode)
    : map_(&map),
      fallback_(map),
      want_table_((mode == JumpMode::Precomputed ||
                   (mode == JumpMode::Auto && map.padded_size() <= kAutoTableCells)) &&
                  map.stride() <= JumpDistances::kMaxSide &&
                  map.height() + 2 <= JumpDistances::kMaxSide),
      stride_(map.stride()),
      rows_(map.height() + 2) {
  frames_[kEast] = RowBitset(rows_, stride_);
  frames_[kWest] = RowBitset(rows_, stride_);
  frames_[kNorth] = RowBitset(stride_, rows_);
  frames_[kSouth] = RowBitset(stride_, rows_);
  const std::uint8_t* P = map.free_cells();
  for (int y = 0; y < rows_; ++y)
    for (int x = 0; x < stride_; ++x) {
      if (!P[static_cast<std::size_t>(y) * stride_ + x]) continue;
      frames_[kEast].set(y, x);
      frames_[kWest].set(y, stride_ - 1 - x);
      frames_[kNorth].set(x, y);
      frames_[kSouth].set(x, rows_ - 1 - y);
    }
}

// Cell x' of row y is a jump point when free and a side neighbour (row y +- 1) is free at x'
// but blocked at x' - 1; the scan ends without one at the first blocked cell.
int JumpPointSearch::scan_east(const RowBitset& b, int x, int y, int gx, int gy) {
  for (int x0 = x + 1;; x0 += 64) {
    const std::uint64_t blocked = ~b.window(y, x0);
    const std::uint64_t up = b.window(y + 1, x0), up_behind = b.window(y + 1, x0 - 1);
    const std::uint64_t dn = b.window(y - 1, x0), dn_behind = b.window(y - 1, x0 - 1);
    const std::uint64_t forced = (up & ~up_behind) | (dn & ~dn_behind);
    const int kb = blocked ? __builtin_ctzll(blocked) : 64;
    const int kf = forced ? __builtin_ctzll(forced) : 64;
    if (y == gy && gx >= x0 && gx - x0 < kb && gx - x0 <= kf) return gx;
    if (kf < kb) return x0 + kf;
    if (kb < 64) return -1;
  }
}

void JumpPointSearch::prepare() {
  ensure_table();
  if (slot_.size() != map_->padded_size()) slot_.assign(map_->padded_size(), 0);
  if (nodes_.size() < 64) nodes_.resize(64);
  fallback_.prepare();
}

void JumpPointSearch::set_goal(Cell goal) {
  goal_ = map_->index(goal);
  goal_x_ = goal.x + 1, goal_y_ = goal.y + 1;
}

std::optional<Cell> JumpPointSearch::jump(Cell from, int dx, int dy, Cell goal) {
  ensure_table();
  set_goal(goal);
  const int x = from.x + 1, y = from.y + 1;
  std::uint32_t j;
  bool to_goal = false;
  if (dx != 0 && dy != 0)
    j = jump_diagonal(x, y, dx, dy, &to_goal);
  else
    j = jump_straight(x, y, dx > 0 ? kEast : dx < 0 ? kWest : dy > 0 ? kNorth : kSouth);
  if (j == kNone) return std::nullopt;
  return map_->cell(j);
}

// A straight jump from the table: the goal ends it when on the ray within reach (the free
// cells up to the jump point, or up to the obstacle).
// Both table lookups are forced inline into the expansion loop (see the lambdas in solve()).
[[gnu::always_inline]] inline int JumpPointSearch::table_straight(std::uint32_t c, int x, int y,
                                                                  Direction dir) const {
  const int k = table_.at(c)[dir];
  const int reach = k > 0 ? k : -k;
  const int dx = JumpDistances::kSteps[dir][0], dy = JumpDistances::kSteps[dir][1];
  // Steps along the ray to the goal (<= 0 when the goal is off the ray or behind), written
  // without branches: on open maps the goal test fails for almost every jump but unpredictably.
  const int along =
      dx != 0 ? int(y == goal_y_) * (goal_x_ - x) * dx : int(x == goal_x_) * (goal_y_ - y) * dy;
  // 1 <= along <= reach in one unsigned comparison.
  if (static_cast<unsigned>(along - 1) < static_cast<unsigned>(reach)) return along;
  return k > 0 ? k : 0;
}

// A diagonal jump from the table. Its straight sub-jumps can reach the goal only from the
// diagonal cell on the goal's row or column (m steps on); it stops there when they do.
[[gnu::always_inline]] inline int JumpPointSearch::table_diagonal(std::uint32_t c, int x, int y,
                                                                  int dx, int dy,
                                                                  bool* to_goal) const {
  const int dir = JumpDistances::direction(dx, dy);
  const int k = table_.at(c)[dir];
  const int reach = k > 0 ? k : -k;
  const int step = dx + dy * stride_;
  const int ex = (goal_x_ - x) * dx, ey = (goal_y_ - y) * dy;
  const int m = ex < ey ? ex : ey;
  // Goal ahead on both axes and its row or column crossed within reach: 1 <= m <= reach.
  if (static_cast<unsigned>(m - 1) < static_cast<unsigned>(reach)) {
    const std::uint32_t n = c + static_cast<std::uint32_t>(m * step);
    if (ex == ey) return m;  // the goal itself
    const int rest = ex < ey ? ey - m : ex - m;
    const int sub = table_.at(n)[ex < ey ? (dy > 0 ? kNorth : kSouth) : (dx > 0 ? kEast : kWest)];
    if (rest <= (sub > 0 ? sub : -sub)) {
      *to_goal = true;
      return m;
    }
  }
  return k > 0 ? k : 0;
}

std::uint32_t JumpPointSearch::jump_straight(int x, int y, Direction dir) const {
  if (!table_.empty()) {
    const std::uint32_t c = static_cast<std::uint32_t>(y * stride_ + x);
    const int k = table_straight(c, x, y, dir);
    const int step = JumpDistances::kSteps[dir][0] + JumpDistances::kSteps[dir][1] * stride_;
    return k > 0 ? c + static_cast<std::uint32_t>(k * step) : kNone;
  }
  const auto idx = [&](int px, int py) { return static_cast<std::uint32_t>(py * stride_ + px); };
  int j;
  switch (dir) {
    case kEast:
      j = scan_east(frames_[kEast], x, y, goal_x_, goal_y_);
      return j < 0 ? kNone : idx(j, y);
    case kWest:
      j = scan_east(frames_[kWest], stride_ - 1 - x, y, stride_ - 1 - goal_x_, goal_y_);
      return j < 0 ? kNone : idx(stride_ - 1 - j, y);
    case kNorth:
      j = scan_east(frames_[kNorth], y, x, goal_y_, goal_x_);
      return j < 0 ? kNone : idx(x, j);
    case kSouth:
      j = scan_east(frames_[kSouth], rows_ - 1 - y, x, rows_ - 1 - goal_y_, goal_x_);
      return j < 0 ? kNone : idx(x, rows_ - 1 - j);
  }
  return kNone;
}

std::uint32_t JumpPointSearch::jump_diagonal(int x, int y, int dx, int dy, bool* to_goal) const {
  if (!table_.empty()) {
    const std::uint32_t c = static_cast<std::uint32_t>(y * stride_ + x);
    const int k = table_diagonal(c, x, y, dx, dy, to_goal);
    return k > 0 ? c + static_cast<std::uint32_t>(k * (dx + dy * stride_)) : kNone;
  }
  const std::uint8_t* P = map_->free_cells();
  const Direction hx = dx > 0 ? kEast : kWest, vy = dy > 0 ? kNorth : kSouth;
  std::uint32_t c = static_cast<std::uint32_t>(y * stride_ + x);
  const int step = dx + dy * stride_;
  for (;;) {
    if (!(P[c + dx] && P[c + dy * stride_] && P[c + step])) return kNone;
    c += step;
    x += dx, y += dy;
    if (c == goal_) return c;
    const std::uint32_t h = jump_straight(x, y, hx), v = jump_straight(x, y, vy);
    if (h != kNone || v != kNone) {
      *to_goal = h == goal_ || v == goal_;
      return c;
    }
  }
}

PlanResult JumpPointSearch::solve(const PlanQuery& query, Termination term) {
  const auto t0 =
      query.timed ? std::chrono::steady_clock::now() : std::chrono::steady_clock::time_point{};
  term.start();
  PlanQuery q = query;
  q.connectivity = Connectivity::Eight;
  q.corner_cutting = false;
  Cell start;
  PlanResult r;
  auto finish = [&]() {
    if (r.stats.length_cells == 0) set_lengths(*map_, &r);  // else set from the move counts
    if (query.timed)
      r.stats.time_us =
          std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
  };
  if (auto early = check_query(*map_, q, &start)) {
    r = *early;
    finish();
    return r;
  }
  ensure_table();
  const GridMap& m = *map_;
  const std::uint8_t* P = m.free_cells();
  const int W = m.stride();
  const std::uint32_t s = m.index(start);
  set_goal(q.goal);
  const int gx = goal_x_, gy = goal_y_;
  const bool table = !table_.empty();
  // Octile distances as exact (straight, diagonal) counts (search_buffers.hpp).
  auto counts = [](int dx, int dy, std::uint32_t* cs, std::uint32_t* cd) {
    dx = std::abs(dx), dy = std::abs(dy);
    const int mn = dx < dy ? dx : dy, mx = dx < dy ? dy : dx;
    *cs = static_cast<std::uint32_t>(mx - mn), *cd = static_cast<std::uint32_t>(mn);
  };
  auto value = [](std::uint32_t cs, std::uint32_t cd) {
    return double(cs) + std::numbers::sqrt2 * double(cd);
  };

  if (slot_.size() != m.padded_size()) slot_.assign(m.padded_size(), 0);
  std::uint32_t* slot = slot_.data();
  // The pool is used as a buffer of nodes_.size() slots of which `count` hold this query's
  // nodes, so the pointer and count stay in registers; it doubles when full.
  if (nodes_.size() < 64) nodes_.resize(64);
  Node* nodes = nodes_.data();
  std::uint32_t capacity = static_cast<std::uint32_t>(nodes_.size());
  std::uint32_t count = 0;
  open_.clear();
  // The node of `cell` in this query, or kNoNode.
  constexpr std::uint32_t kNoNode = 0xFFFFFFFFu;
  auto node_of = [&](std::uint32_t cell) {
    const std::uint32_t k = slot[cell];
    return k < count && nodes[k].cell == cell ? k : kNoNode;
  };
  nodes[count++] = Node{s, start.x + 1, start.y + 1, 0, 0, 0, false};
  slot[s] = 0;
  {
    std::uint32_t hs, hd;
    counts(start.x + 1 - gx, start.y + 1 - gy, &hs, &hd);
    open_.push({value(hs, hd), 0.0f, 0});
  }
  r.start_used = start;
  std::uint64_t expansions = 0;

  std::uint32_t goal_node = kNoNode;
  while (!open_.empty()) {
    const OpenEntry e = open_.pop();
    const std::uint32_t ni = e.cell;
    if (nodes[ni].closed) continue;
    nodes[ni].closed = true;
    if (nodes[ni].cell == goal_) {
      goal_node = ni;
      break;
    }
    if (term.should_stop(expansions)) {
      r.status = PlanStatus::Timeout;
      r.stats.expansions = expansions;
      finish();
      return r;
    }
    ++expansions;
    const std::uint32_t c = nodes[ni].cell;
    const int cx = nodes[ni].x, cy = nodes[ni].y;
    const std::uint32_t c_s = nodes[ni].straight, c_d = nodes[ni].diagonal;
    // Jump point j = (jx, jy) reached with move counts (ns, nd). The lambdas are forced inline:
    // called from up to 16 sites per expansion, the compiler left them as calls, and inlining
    // them cut the instructions of an arena query by a fifth (callgrind). The wall-clock time
    // did not measurably change on the development machine (docs/planning.md).
    // Returns the node's index when this path is its best so far (it was pushed), else kNoNode.
    auto add = [&](std::uint32_t j, int jx, int jy, std::uint32_t ns, std::uint32_t nd,
                   std::uint32_t parent) __attribute__((always_inline)) {
      std::uint32_t k = node_of(j);
      if (k != kNoNode && nodes[k].closed) return kNoNode;
      const double ng = value(ns, nd);
      if (k == kNoNode) {
        if (count == capacity) {
          nodes_.resize(2 * nodes_.size());
          nodes = nodes_.data();
          capacity = static_cast<std::uint32_t>(nodes_.size());
        }
        k = count++;
        nodes[k] = Node{j, jx, jy, ns, nd, parent, false};
        slot[j] = k;
      } else if (ng < value(nodes[k].straight, nodes[k].diagonal)) {
        Node& o = nodes[k];
        o.straight = ns, o.diagonal = nd, o.parent = parent;
      } else {
        return kNoNode;
      }
      std::uint32_t hs, hd;
      counts(jx - gx, jy - gy, &hs, &hd);
      open_.push({value(ns + hs, nd + hd), static_cast<float>(ng), k}, e.f);
      return k;
    };
    // A diagonal jump that stopped at n = (jx, jy) because a straight jump from n reaches the
    // goal (on n's row or column) also generates the goal, with n as its parent. n's own f
    // equals the goal's (h(n) is that straight distance) and the goal's g is larger, so the goal
    // is taken off the open list before n, and the search ends one expansion (n's) earlier. It
    // stays optimal: a cheaper path to n would give n a smaller f, so n would be expanded first
    // and would improve the goal as before. Skipping n's other successors loses nothing, since
    // none of them leads to the goal more cheaply than the straight line from n.
    auto add_goal_after = [&](std::uint32_t n) __attribute__((always_inline)) {
      if (n == kNoNode) return;
      const std::uint32_t rest =
          static_cast<std::uint32_t>(std::abs(gx - nodes[n].x) + std::abs(gy - nodes[n].y));
      add(goal_, gx, gy, nodes[n].straight + rest, nodes[n].diagonal, n);
    };
    // From the table a jump comes as a step count k along its direction, so the jump point's
    // coordinates and move counts need no division or octile split; the online scans give an
    // index.
    auto add_index = [&](std::uint32_t j) __attribute__((always_inline)) {
      if (j == kNone) return kNoNode;
      const int jy = static_cast<int>(j) / W, jx = static_cast<int>(j) - jy * W;
      std::uint32_t ds, dd;
      counts(jx - cx, jy - cy, &ds, &dd);
      return add(j, jx, jy, c_s + ds, c_d + dd, ni);
    };
    auto straight = [&](Direction d) __attribute__((always_inline)) {
      if (table) {
        const int k = table_straight(c, cx, cy, d);
        const int dx = JumpDistances::kSteps[d][0], dy = JumpDistances::kSteps[d][1];
        if (k > 0)
          add(c + static_cast<std::uint32_t>(k * (dx + dy * W)), cx + k * dx, cy + k * dy,
              c_s + static_cast<std::uint32_t>(k), c_d, ni);
      } else {
        add_index(jump_straight(cx, cy, d));
      }
    };
    auto diagonal = [&](int dx, int dy) __attribute__((always_inline)) {
      bool to_goal = false;
      if (table) {
        const int k = table_diagonal(c, cx, cy, dx, dy, &to_goal);
        if (k > 0) {
          const std::uint32_t n =
              add(c + static_cast<std::uint32_t>(k * (dx + dy * W)), cx + k * dx, cy + k * dy, c_s,
                  c_d + static_cast<std::uint32_t>(k), ni);
          if (to_goal) add_goal_after(n);
        }
      } else {
        const std::uint32_t j = jump_diagonal(cx, cy, dx, dy, &to_goal);
        const std::uint32_t n = add_index(j);
        if (to_goal) add_goal_after(n);
      }
    };
    if (ni == 0) {
      straight(kEast), straight(kWest), straight(kNorth), straight(kSouth);
      diagonal(1, 1), diagonal(-1, 1), diagonal(1, -1), diagonal(-1, -1);
      continue;
    }
    const Node& par = nodes[nodes[ni].parent];
    const int dx = sign(cx - par.x), dy = sign(cy - par.y);
    const Direction hx = dx > 0 ? kEast : kWest, vy = dy > 0 ? kNorth : kSouth;
    if (dx != 0 && dy != 0) {
      straight(hx);
      straight(vy);
      diagonal(dx, dy);
    } else if (dx != 0) {
      straight(hx);
      if (P[c + W] && !P[c - dx + W]) straight(kNorth), diagonal(dx, 1);
      if (P[c - W] && !P[c - dx - W]) straight(kSouth), diagonal(dx, -1);
    } else {
      straight(vy);
      if (P[c + 1] && !P[c + 1 - dy * W]) straight(kEast), diagonal(1, dy);
      if (P[c - 1] && !P[c - 1 - dy * W]) straight(kWest), diagonal(-1, dy);
    }
  }

  if (goal_node == kNoNode) {
    // JPS closes only jump points, so the closest reachable cell comes from a full A* run.
    r = fallback_.solve(q, Heuristic::Matching, term);
    r.stats.expansions += expansions;
    finish();
    return r;
  }
  // Jump points to cells, written back to front into a path of known size (the goal's move
  // counts): every segment between jump points is straight or diagonal.
  const Node& goal = nodes[goal_node];
  r.status = PlanStatus::Exact;
  r.path.resize(static_cast<std::size_t>(goal.straight + goal.diagonal) + 1);
  Cell* out = r.path.data() + r.path.size() - 1;
  *out = Cell{goal.x - 1, goal.y - 1};
  for (std::uint32_t k = goal_node; k != 0;) {
    const Node& to = nodes[nodes[k].parent];
    Cell at = *out;
    const int sx = sign(to.x - 1 - at.x), sy = sign(to.y - 1 - at.y);
    // The segment's length in moves is the difference of the two nodes' move counts.
    for (std::uint32_t n = nodes[k].straight + nodes[k].diagonal - to.straight - to.diagonal; n > 0;
         --n) {
      at.x += sx, at.y += sy;
      *--out = at;
    }
    k = nodes[k].parent;
  }
  // The length from the exact move counts, without a pass over the path.
  r.stats.length_cells = value(goal.straight, goal.diagonal);
  r.stats.length_m = r.stats.length_cells * m.cell_size_m();
  r.stats.expansions = expansions;
  finish();
  return r;
}

}  // namespace swarmmap::legacy

// NOLINTEND

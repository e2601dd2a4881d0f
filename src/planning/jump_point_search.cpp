#include "planning/jump_point_search.hpp"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <numbers>

#include "planning/search_common.hpp"

namespace swarmmap::planning {
namespace {
constexpr std::uint32_t kNone = 0;  // padded index 0 is a border cell, never a jump point
int sign(int v) {
  return (v > 0) - (v < 0);
}
// Whether JumpMode::Auto takes the whole JPS+ table on a map larger than kAutoTableCells: when
// at least kAutoDiagonalShare of the free cells have a diagonal move (its cell and both side
// cells free). Maps of rooms and open areas (and random512-10-0: 0.97) have one from almost
// every cell; a maze of one-cell corridors (maze512-1-0: 0.0) from none, and there the whole
// table's straight entries miss the cache where the bit-row scans do not (docs/planning.md).
constexpr double kAutoDiagonalShare = 0.5;
bool mostly_diagonal(const GridMap& map) {
  const std::uint8_t* P = map.free_cells();
  const int W = map.stride(), rows = map.height() + 2;
  std::size_t free = 0, diagonal = 0;
  for (int y = 1; y + 1 < rows; ++y)
    for (int x = 1; x + 1 < W; ++x) {
      const std::size_t c = static_cast<std::size_t>(y) * W + x;
      if (!P[c]) continue;
      ++free;
      const bool e = P[c + 1], w = P[c - 1], n = P[c + W], s = P[c - W];
      diagonal += (e && n && P[c + 1 + W]) || (w && n && P[c - 1 + W]) ||
                  (e && s && P[c + 1 - W]) || (w && s && P[c - 1 - W]);
    }
  return free > 0 &&
         static_cast<double>(diagonal) >= kAutoDiagonalShare * static_cast<double>(free);
}
}  // namespace

JumpPointSearch::JumpPointSearch(const GridMap& map, JumpMode mode)
    : map_(&map),
      fallback_(map),
      want_table_((mode == JumpMode::Precomputed ||
                   (mode == JumpMode::Auto &&
                    (map.padded_size() <= kAutoTableCells || mostly_diagonal(map)))) &&
                  map.stride() <= JumpDistances::kMaxSide &&
                  map.height() + 2 <= JumpDistances::kMaxSide),
      want_diagonal_((mode == JumpMode::DiagonalTable ||
                      (mode == JumpMode::Auto && map.padded_size() > kAutoTableCells &&
                       !mostly_diagonal(map))) &&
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

void JumpPointSearch::build_diagonal() {
  // The diagonal distances depend on the straight ones, so the whole table is built once and
  // its diagonal half kept (on the first query only; never in a warm query).
  const JumpDistances full(*map_);
  diagonal_.resize(map_->padded_size());
  for (std::uint32_t i = 0; i < diagonal_.size(); ++i) {
    const auto& a = full.at(i);
    diagonal_[i] = {a[4], a[5], a[6], a[7]};
  }
}

// The diagonal jump from the diagonal table: as table_diagonal, except that whether the goal is
// reached straight from the crossing cell comes from a bit-row scan.
[[gnu::always_inline]] inline int JumpPointSearch::diagonal_lookup(std::uint32_t c, int x, int y,
                                                                   int dx, int dy,
                                                                   bool* to_goal) const {
  // A diagonal blocked at its first step (most of them on narrow corridors) is answered from
  // the map's bytes, which are in cache, without touching the table, which often is not.
  const std::uint8_t* P = map_->free_cells();
  if (!(P[c + dx] && P[c + dy * stride_] && P[c + dx + dy * stride_])) return 0;
  const int k = diagonal_[c][JumpDistances::direction(dx, dy) - 4];
  const int reach = k > 0 ? k : -k;
  const int ex = (goal_x_ - x) * dx, ey = (goal_y_ - y) * dy;
  const int m = ex < ey ? ex : ey;
  if (static_cast<unsigned>(m - 1) < static_cast<unsigned>(reach)) {
    if (ex == ey) return m;  // the goal itself
    const Direction d = ex < ey ? (dy > 0 ? kNorth : kSouth) : (dx > 0 ? kEast : kWest);
    if (jump_straight(x + m * dx, y + m * dy, d) == goal_) {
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
  if (!diagonal_.empty()) {
    const std::uint32_t c = static_cast<std::uint32_t>(y * stride_ + x);
    const int k = diagonal_lookup(c, x, y, dx, dy, to_goal);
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
  const bool table = !table_.empty(), diagonal_table = !diagonal_.empty();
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
    // Returns the node's index when this path is its best so far (it was pushed, or with
    // kPush false only recorded), else kNoNode.
    auto record = [&]<bool kPush>(std::uint32_t j, int jx, int jy, std::uint32_t ns,
                                  std::uint32_t nd, std::uint32_t parent)
        __attribute__((always_inline)) {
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
      if constexpr (kPush) {
        std::uint32_t hs, hd;
        counts(jx - gx, jy - gy, &hs, &hd);
        open_.push({value(ns + hs, nd + hd), static_cast<float>(ng), k}, e.f);
      }
      return k;
    };
    auto add = [&](std::uint32_t j, int jx, int jy, std::uint32_t ns, std::uint32_t nd,
                   std::uint32_t parent) __attribute__((always_inline)) {
      return record.template operator()<true>(j, jx, jy, ns, nd, parent);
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
    // Where a jump starts: the expanded node, or an intermediate diagonal jump point.
    struct From {
      std::uint32_t c;
      int x, y;
      std::uint32_t s, d, node;
    };
    // From the table a jump comes as a step count k along its direction, so the jump point's
    // coordinates and move counts need no division or octile split; the online scans give an
    // index.
    auto straight = [&](const From& o, Direction d) __attribute__((always_inline)) {
      if (table) {
        const int k = table_straight(o.c, o.x, o.y, d);
        const int dx = JumpDistances::kSteps[d][0], dy = JumpDistances::kSteps[d][1];
        if (k > 0)
          add(o.c + static_cast<std::uint32_t>(k * (dx + dy * W)), o.x + k * dx, o.y + k * dy,
              o.s + static_cast<std::uint32_t>(k), o.d, o.node);
      } else {
        const std::uint32_t j = jump_straight(o.x, o.y, d);
        if (j == kNone) return;
        const int jy = static_cast<int>(j) / W, jx = static_cast<int>(j) - jy * W;
        add(j, jx, jy, o.s + static_cast<std::uint32_t>(std::abs(jx - o.x) + std::abs(jy - o.y)),
            o.d, o.node);
      }
    };
    // Intermediate diagonal jump points are expanded where they are found, not pushed (Harabor
    // & Grastien, "Improving Jump Point Search", ICAPS 2014, section "pruning intermediate jump
    // points"; their jps2 / jps2+): a node reached diagonally has only its two straight jumps
    // and the diagonal's continuation as successors (no forced neighbours without corner
    // cutting), so they are generated at once, with the node recorded as their parent, and the
    // diagonal goes on from it. The node is not closed: a cheaper path found later pushes it as
    // usual and it is expanded again. Optimality is kept: every generated g is a real path's
    // cost, and a node on an optimal path that is reached with its optimal g has its successors
    // generated with theirs, whether it was pushed or expanded at once.
    auto diagonal = [&](From o, int dx, int dy) __attribute__((always_inline)) {
      const Direction hx = dx > 0 ? kEast : kWest, vy = dy > 0 ? kNorth : kSouth;
      for (;;) {
        bool to_goal = false;
        std::uint32_t j;
        int jx, jy, k;
        if (table || diagonal_table) {
          k = table ? table_diagonal(o.c, o.x, o.y, dx, dy, &to_goal)
                    : diagonal_lookup(o.c, o.x, o.y, dx, dy, &to_goal);
          if (k <= 0) return;
          j = o.c + static_cast<std::uint32_t>(k * (dx + dy * W));
          jx = o.x + k * dx, jy = o.y + k * dy;
        } else {
          j = jump_diagonal(o.x, o.y, dx, dy, &to_goal);
          if (j == kNone) return;
          jy = static_cast<int>(j) / W, jx = static_cast<int>(j) - jy * W;
          k = std::abs(jx - o.x);
        }
        const std::uint32_t ns = o.s, nd = o.d + static_cast<std::uint32_t>(k);
        if (to_goal || j == goal_) {
          add_goal_after(add(j, jx, jy, ns, nd, o.node));
          return;
        }
        std::uint32_t hs, hd;
        counts(jx - gx, jy - gy, &hs, &hd);
        if (value(ns + hs, nd + hd) != e.f) {  // not next in line: pushed as usual
          add(j, jx, jy, ns, nd, o.node);
          return;
        }
        const std::uint32_t n = record.template operator()<false>(j, jx, jy, ns, nd, o.node);
        if (n == kNoNode) return;  // reached before as cheaply: its successors were generated
        o = From{j, jx, jy, ns, nd, n};
        straight(o, hx);
        straight(o, vy);
      }
    };
    const From here{c, cx, cy, c_s, c_d, ni};
    if (ni == 0) {
      straight(here, kEast), straight(here, kWest), straight(here, kNorth), straight(here, kSouth);
      diagonal(here, 1, 1), diagonal(here, -1, 1), diagonal(here, 1, -1), diagonal(here, -1, -1);
      continue;
    }
    const Node& par = nodes[nodes[ni].parent];
    const int dx = sign(cx - par.x), dy = sign(cy - par.y);
    const Direction hx = dx > 0 ? kEast : kWest, vy = dy > 0 ? kNorth : kSouth;
    if (dx != 0 && dy != 0) {
      straight(here, hx);
      straight(here, vy);
      diagonal(here, dx, dy);
    } else if (dx != 0) {
      straight(here, hx);
      if (P[c + W] && !P[c - dx + W]) straight(here, kNorth), diagonal(here, dx, 1);
      if (P[c - W] && !P[c - dx - W]) straight(here, kSouth), diagonal(here, dx, -1);
    } else {
      straight(here, vy);
      if (P[c + 1] && !P[c + 1 - dy * W]) straight(here, kEast), diagonal(here, 1, dy);
      if (P[c - 1] && !P[c - 1 - dy * W]) straight(here, kWest), diagonal(here, -1, dy);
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

}  // namespace swarmmap::planning

#include "explore/frontier_explorer.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include <fmt/format.h>

#include "core/angle.hpp"
#include "planning/costmap.hpp"
#include "planning/search_common.hpp"

namespace swarmmap::explore {

using mapping::CellState;
using planning::Cell;

const char* to_string(FrontierStatus s) {
  switch (s) {
    case FrontierStatus::Candidate:
      return "candidate";
    case FrontierStatus::Chosen:
      return "chosen";
    case FrontierStatus::Unreachable:
      return "unreachable";
    case FrontierStatus::Beyond:
      return "beyond";
    case FrontierStatus::Blacklisted:
      return "blacklisted";
    case FrontierStatus::GivenUp:
      return "given_up";
    case FrontierStatus::TooSmall:
      return "too_small";
    case FrontierStatus::Enclosed:
      return "enclosed";
  }
  return "unknown";
}

const char* to_string(EndReason r) {
  switch (r) {
    case EndReason::None:
      return "none";
    case EndReason::Explored:
      return "explored";
    case EndReason::TimeUp:
      return "time_up";
    case EndReason::Stuck:
      return "stuck";
  }
  return "unknown";
}

FrontierExplorer::FrontierExplorer(const FrontierExplorerConfig& config) : config_(config) {
  validate(config_);
}

// ---------------------------------------------------------------------------------------------
// The map. Working grids carry a ring of one Unknown cell around the snapshot: a free cell on the
// snapshot's border then has a frontier neighbour (the map ends there, the world does not), and
// the ring is always blocked, so no path leaves the working grid.

void FrontierExplorer::sync_map(const mapping::CellStateGrid& map,
                                std::optional<std::uint64_t> version) {
  ++stats_.map_reads;
  const mapping::MapGeometry& mg = map.geometry;
  mapping::MapGeometry g{{mg.origin_m.x - mg.cell_m, mg.origin_m.y - mg.cell_m},
                         mg.cell_m,
                         mg.width + 2,
                         mg.height + 2};
  const int W = g.width, H = g.height;
  if (have_map_ && !(g == geometry_) && shift_into(g)) {
    // Grown (or moved) by whole cells: what was derived stays valid where it was, and the new
    // cells are compared below like any change.
  } else if (!have_map_ || !(g == geometry_)) {
    geometry_ = g;
    cells_ = Grid<CellState>(W, H, CellState::Unknown);
    for (int y = 0; y < mg.height; ++y)
      std::memcpy(&cells_(1, y + 1), &map.cells(0, y), static_cast<std::size_t>(mg.width));
    occupied_ = Grid<std::uint8_t>(W, H, 0);
    blocked_ = Grid<std::uint8_t>(W, H, 1);
    row_unknown_ = Grid<std::int32_t>(W + 1, H, 0);
    label_ = Grid<std::int32_t>(W, H, 0);
    looks_ = Grid<std::uint8_t>(W, H, 0);
    known_cells_ = 0;
    fx0_ = W, fy0_ = H, fx1_ = 0, fy1_ = 0;
    for (int y = 0; y < H; ++y) {
      std::int32_t unknown = 0;
      for (int x = 0; x < W; ++x) {
        const CellState s = cells_(x, y);
        if (s == CellState::Free) grow_free_box(x, y);
        occupied_(x, y) = s == CellState::Occupied;
        blocked_(x, y) = s != CellState::Free;
        row_unknown_(x, y) = unknown;
        unknown += s == CellState::Unknown;
      }
      row_unknown_(W, y) = unknown;
      known_cells_ += W - unknown;
    }
    planning::InflationParams ip{g.cell_m, config_.robot_radius_m, config_.inflation_radius_m,
                                 config_.cost_scaling_factor};
    costmap_ = planning::inflate(occupied_, ip);
    frontier_.assign(W, H, 0);
    refresh_frontier(0, 0, W, H);
    have_map_ = true;
    map_changed_ = true;
    version_ = version;
    return;
  }
  if (version && version_ && *version == *version_) return;
  version_ = version;
  // Changed rows and the columns they changed in, by comparing with the last snapshot.
  int x0 = W, x1 = -1, y0 = H, y1 = -1;      // any change
  int ox0 = W, ox1 = -1, oy0 = H, oy1 = -1;  // occupancy changes (the costmap's input)
  changed_rows_.clear();
  for (int y = 0; y < mg.height; ++y) {
    const CellState* src = &map.cells(0, y);
    CellState* dst = &cells_(1, y + 1);
    if (std::memcmp(src, dst, static_cast<std::size_t>(mg.width)) == 0) continue;
    const int iy = y + 1;
    std::int32_t unknown = 0;
    int rx0 = W, rx1 = -1;
    for (int x = 0; x < W; ++x) {
      if (x >= 1 && x <= mg.width && src[x - 1] != dst[x - 1]) {
        const CellState was = dst[x - 1], now = src[x - 1];
        dst[x - 1] = now;
        x0 = std::min(x0, x), x1 = std::max(x1, x);
        rx0 = std::min(rx0, x), rx1 = std::max(rx1, x);
        if ((was == CellState::Occupied) != (now == CellState::Occupied)) {
          occupied_(x, iy) = now == CellState::Occupied;
          ox0 = std::min(ox0, x), ox1 = std::max(ox1, x);
          oy0 = std::min(oy0, iy), oy1 = std::max(oy1, iy);
        }
        blocked_(x, iy) = now != CellState::Free;
        if (now == CellState::Free) grow_free_box(x, iy);
      }
      row_unknown_(x, iy) = unknown;
      unknown += cells_(x, iy) == CellState::Unknown;
    }
    known_cells_ += (W - unknown) - (W - row_unknown_(W, iy));
    row_unknown_(W, iy) = unknown;
    y0 = std::min(y0, iy), y1 = std::max(y1, iy);
    if (rx1 >= 0) changed_rows_.push_back({iy, rx0, rx1});
  }
  if (y1 < 0) return;
  // A cell's frontier flag depends on it and its 4-neighbours: redo the changed cells of each
  // row and their neighbours (every cell is up to date by now).
  for (const ChangedRow& r : changed_rows_)
    refresh_frontier(std::max(0, r.x0 - 1), std::max(0, r.y - 1), std::min(W, r.x1 + 2),
                     std::min(H, r.y + 2));
  map_changed_ = true;
  if (oy1 >= 0) rebuild_costs(ox0, oy0, ox1 + 1, oy1 + 1);
}

bool FrontierExplorer::shift_into(const mapping::MapGeometry& g) {
  const mapping::MapGeometry& o = geometry_;
  if (g.cell_m != o.cell_m) return false;
  const double fx = (o.origin_m.x - g.origin_m.x) / g.cell_m;
  const double fy = (o.origin_m.y - g.origin_m.y) / g.cell_m;
  const int dx = static_cast<int>(std::lround(fx)), dy = static_cast<int>(std::lround(fy));
  if (std::abs(fx - dx) > 1e-6 || std::abs(fy - dy) > 1e-6) return false;
  if (dx < 0 || dy < 0 || dx + o.width > g.width || dy + o.height > g.height) return false;
  const int W = g.width, H = g.height, ow = o.width;
  auto move = [&](auto& grid, auto fill) {
    std::remove_reference_t<decltype(grid)> n(W, H, fill);
    for (int y = 0; y < o.height; ++y)
      std::memcpy(&n(dx, y + dy), &grid(0, y), static_cast<std::size_t>(ow) * sizeof(fill));
    grid = std::move(n);
  };
  move(cells_, CellState::Unknown);
  move(occupied_, std::uint8_t{0});
  move(blocked_, std::uint8_t{1});
  move(costmap_, std::uint8_t{0});
  move(looks_, std::uint8_t{0});
  label_ = Grid<std::int32_t>(W, H, 0);
  row_unknown_ = Grid<std::int32_t>(W + 1, H, 0);
  known_cells_ = 0;
  for (int y = 0; y < H; ++y) {
    std::int32_t unknown = 0;
    for (int x = 0; x < W; ++x) {
      row_unknown_(x, y) = unknown;
      unknown += cells_(x, y) == CellState::Unknown;
    }
    row_unknown_(W, y) = unknown;
    known_cells_ += W - unknown;
  }
  if (fx1_ > fx0_) fx0_ += dx, fx1_ += dx, fy0_ += dy, fy1_ += dy;
  geometry_ = g;
  frontier_.assign(W, H, 0);  // (after geometry_: the rule reads the new bounds)
  refresh_frontier(0, 0, W, H);
  frontiers_.clear();  // their cells were in the old frame
  goal_cell_ = {goal_cell_.x + dx, goal_cell_.y + dy};
  map_changed_ = true;
  ++stats_.map_shifts;
  return true;
}

void FrontierExplorer::rebuild_costs(int x0, int y0, int x1, int y1) {
  // Costs change only within the inflation radius of a changed cell, and those depend only on
  // occupied cells within the radius again: inflate that outer window alone and copy the inner.
  const int W = geometry_.width, H = geometry_.height;
  const int r = static_cast<int>(std::ceil(config_.inflation_radius_m / geometry_.cell_m)) + 1;
  const int ix0 = std::max(0, x0 - r), iy0 = std::max(0, y0 - r);
  const int ix1 = std::min(W, x1 + r), iy1 = std::min(H, y1 + r);
  const int sx0 = std::max(0, ix0 - r), sy0 = std::max(0, iy0 - r);
  const int sx1 = std::min(W, ix1 + r), sy1 = std::min(H, iy1 + r);
  Grid<std::uint8_t>& window = inflate_in_;  // kept buffers: no allocation once warm
  window.assign(sx1 - sx0, sy1 - sy0, 0);
  for (int y = sy0; y < sy1; ++y)
    std::memcpy(&window(0, y - sy0), &occupied_(sx0, y), static_cast<std::size_t>(sx1 - sx0));
  planning::InflationParams ip{geometry_.cell_m, config_.robot_radius_m, config_.inflation_radius_m,
                               config_.cost_scaling_factor};
  Grid<std::uint8_t>& cost = inflate_out_;
  planning::inflate_into(window, ip, cost, inflate_scratch_);
  for (int y = iy0; y < iy1; ++y)
    std::memcpy(&costmap_(ix0, y), &cost(ix0 - sx0, y - sy0), static_cast<std::size_t>(ix1 - ix0));
}

// ---------------------------------------------------------------------------------------------
// Retiring cells that cannot be observed. A frontier cell the robot has had in view, near and
// with nothing known in between but free space, from several viewpoints, and that the map still
// does not know, is one the sensors do not resolve (a wall's surface between its free and
// occupied cells, a cell under the minimum range, a gap in a ring of narrow cones): driving to it
// again would reveal nothing, and it would keep the exploration from ending. Retired for good,
// so it cannot come back and loop.

bool FrontierExplorer::line_of_sight(int x0, int y0, int x1, int y1, int wall_cells) const {
  // The cells strictly between (Bresenham) must not be occupied, and at most two unknown: a
  // line at a slant to a wall runs along the band of unresolved cells in front of it (the free
  // space of a range reading stops short of its hit), which hides nothing.
  const int dx = std::abs(x1 - x0), dy = -std::abs(y1 - y0);
  const int sx = x0 < x1 ? 1 : -1, sy = y0 < y1 ? 1 : -1;
  int err = dx + dy, x = x0, y = y0, unknown = 0;
  if (x0 == x1 && y0 == y1) return true;
  for (;;) {
    const int e2 = 2 * err;
    if (e2 >= dy) err += dy, x += sx;
    if (e2 <= dx) err += dx, y += sy;
    if (x == x1 && y == y1) return true;
    const CellState c = cells_(x, y);
    if (c == CellState::Occupied) {
      if (std::max(std::abs(x - x1), std::abs(y - y1)) > wall_cells) return false;
    } else if (c == CellState::Unknown && ++unknown > 2) {
      return false;
    }
  }
}

bool FrontierExplorer::sees_frontier(int x, int y, const Frontier& f) const {
  for (const Cell& c : f.cells)
    if (line_of_sight(x, y, c.x, c.y, 0)) return true;
  return false;
}

// A frontier cell inside a wall's thickness (a free cell in the wall's face, a flicker of the
// noisy surface, opens it to the free space) is hidden from the robot by the wall cells right
// next to it, and no viewpoint ever shows it: occupied cells within this many cells of the
// looked-at cell do not block the look. A true opening is in sight without them.
constexpr int kWallCells = 2;

void FrontierExplorer::look(const Pose2& pose) {
  if (config_.retire_radius_m <= 0) return;
  // (1e-9: a move of exactly the spacing counts, whatever the rounding of the positions)
  if (have_look_ &&
      (pose.position - last_look_.position).norm() < config_.retire_look_spacing_m - 1e-9 &&
      std::abs(wrap_angle(pose.yaw - last_look_.yaw)) < config_.retire_look_turn_rad - 1e-9)
    return;
  const int W = geometry_.width, H = geometry_.height;
  const int rx = geometry_.cell_x(pose.position.x), ry = geometry_.cell_y(pose.position.y);
  if (rx < 0 || ry < 0 || rx >= W || ry >= H || cells_(rx, ry) != CellState::Free) return;
  have_look_ = true;
  last_look_ = pose;
  ++stats_.looks;
  const double rc = config_.retire_radius_m / geometry_.cell_m;
  const int r = static_cast<int>(std::floor(rc));
  for (int y = std::max(0, ry - r); y <= std::min(H - 1, ry + r); ++y)
    for (int x = std::max(0, rx - r); x <= std::min(W - 1, rx + r); ++x) {
      if ((x - rx) * (x - rx) + (y - ry) * (y - ry) > rc * rc) continue;
      if (!is_frontier(x, y) || !line_of_sight(rx, ry, x, y, kWallCells)) continue;
      if (++looks_(x, y) >= config_.retire_looks) {
        frontier_(x, y) = 0;  // retired: no frontier cell any more (frontier_rule)
        ++stats_.retired_cells;
        map_changed_ = true;  // the frontiers change: detect again at the next choice
      }
    }
}

// ---------------------------------------------------------------------------------------------
// Detection.

bool FrontierExplorer::frontier_rule(int x, int y) const {
  if (cells_(x, y) != CellState::Unknown) return false;
  if (config_.retire_radius_m > 0 && looks_(x, y) >= config_.retire_looks) return false;
  const int W = geometry_.width, H = geometry_.height;
  return (x > 0 && cells_(x - 1, y) == CellState::Free) ||
         (x + 1 < W && cells_(x + 1, y) == CellState::Free) ||
         (y > 0 && cells_(x, y - 1) == CellState::Free) ||
         (y + 1 < H && cells_(x, y + 1) == CellState::Free);
}

void FrontierExplorer::refresh_frontier(int x0, int y0, int x1, int y1) {
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) frontier_(x, y) = frontier_rule(x, y) ? 1 : 0;
}

long long FrontierExplorer::frontier_cache_mismatches() const {
  long long n = 0;
  if (frontier_.width() != geometry_.width || frontier_.height() != geometry_.height) return -1;
  for (int y = 0; y < geometry_.height; ++y)
    for (int x = 0; x < geometry_.width; ++x) n += (frontier_(x, y) != 0) != frontier_rule(x, y);
  return n;
}

void FrontierExplorer::detect_frontiers() {
  frontiers_.clear();
  const int W = geometry_.width, H = geometry_.height;
  const double cell = geometry_.cell_m;
  const int min_cells =
      std::max(1, static_cast<int>(std::ceil(config_.min_frontier_length_m / cell - 1e-9)));
  std::vector<Cell> dropped;  // labelled cells of groups too small, to reset
  int label = 0;
  // Frontier cells touch free cells: the box of free cells plus one holds them all.
  const int sx0 = std::max(0, fx0_ - 1), sx1 = std::min(W, fx1_ + 1);
  for (int y = std::max(0, fy0_ - 1); y < std::min(H, fy1_ + 1); ++y) {
    const std::uint8_t* row = &frontier_(0, y);
    for (int x = sx0; x < sx1; ++x) {
      // Most cells are no frontier cells: skip them eight at a time.
      if (x + 8 <= sx1) {
        std::uint64_t word;
        std::memcpy(&word, row + x, sizeof word);
        if (word == 0) {
          x += 7;
          continue;
        }
      }
      if (!row[x] || label_(x, y) != 0) continue;
      // Flood fill over 8-connected frontier cells.
      ++label;
      Frontier f;
      stack_.clear();
      stack_.push_back(static_cast<std::uint32_t>(y * W + x));
      label_(x, y) = label;
      double sx = 0, sy = 0;
      while (!stack_.empty()) {
        const std::uint32_t i = stack_.back();
        stack_.pop_back();
        const int cx = static_cast<int>(i) % W, cy = static_cast<int>(i) / W;
        f.cells.push_back({cx, cy});
        sx += cx, sy += cy;
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            const int nx = cx + dx, ny = cy + dy;
            if ((dx == 0 && dy == 0) || nx < 0 || ny < 0 || nx >= W || ny >= H) continue;
            if (label_(nx, ny) != 0 || !is_frontier(nx, ny)) continue;
            label_(nx, ny) = label;
            stack_.push_back(static_cast<std::uint32_t>(ny * W + nx));
          }
      }
      f.size_cells = static_cast<int>(f.cells.size());
      if (f.size_cells < min_cells) {
        dropped.insert(dropped.end(), f.cells.begin(), f.cells.end());
        continue;
      }
      const double n = f.size_cells;
      f.centroid_m = {geometry_.origin_m.x + (sx / n + 0.5) * cell,
                      geometry_.origin_m.y + (sy / n + 0.5) * cell};
      frontiers_.push_back(std::move(f));
    }
  }
  for (const Cell& c : dropped) label_(c.x, c.y) = 0;
  for (const Frontier& f : frontiers_)
    for (const Cell& c : f.cells) label_(c.x, c.y) = 0;
}

std::vector<Frontier> FrontierExplorer::frontiers() const {
  // Working cells are shifted by the ring of one cell.
  std::vector<Frontier> out = frontiers_;
  for (Frontier& f : out) {
    for (Cell& c : f.cells) c = {c.x - 1, c.y - 1};
    f.goal_cell = {f.goal_cell.x - 1, f.goal_cell.y - 1};
  }
  return out;
}

std::vector<Frontier> FrontierExplorer::detect(const mapping::CellStateGrid& map) {
  sync_map(map, std::nullopt);
  detect_frontiers();
  return frontiers();
}

// ---------------------------------------------------------------------------------------------
// Path cost: one Dijkstra (planning::CostField) from the robot over the inflated known-free
// cells of a window, to exhaustion or to the cost bound; it then holds the cost of every cell
// reached (the same costs as the GraphSearch flood it replaced, bit for bit).

bool FrontierExplorer::find_start(const Vec2& robot_m, Cell* start) const {
  const int W = geometry_.width, H = geometry_.height;
  auto passable = [&](int x, int y) {
    return x >= 0 && y >= 0 && x < W && y < H && !blocked_(x, y) &&
           costmap_(x, y) < planning::kInscribedCost;
  };
  const int rx = geometry_.cell_x(robot_m.x), ry = geometry_.cell_y(robot_m.y);
  if (passable(rx, ry)) {
    *start = {rx, ry};
    return true;
  }
  const int r = static_cast<int>(std::floor(config_.start_snap_radius_m / geometry_.cell_m));
  long long best = std::numeric_limits<long long>::max();
  for (int y = std::max(0, ry - r); y <= std::min(H - 1, ry + r); ++y)
    for (int x = std::max(0, rx - r); x <= std::min(W - 1, rx + r); ++x) {
      const long long d2 = 1LL * (x - rx) * (x - rx) + 1LL * (y - ry) * (y - ry);
      if (d2 <= 1LL * r * r && d2 < best && passable(x, y)) best = d2, *start = {x, y};
    }
  return best != std::numeric_limits<long long>::max();
}

bool FrontierExplorer::plan_window(Cell start, double bound_cells) {
  // Every cell whose path cost is at most the bound lies within that (Euclidean) distance of
  // the start, as no step costs less than its length: a window of that half-width holds all of
  // their optimal paths, so their costs in the window are exact.
  // No path leaves the box of known-free cells, so the window is clipped to it (plus the
  // blocked cell around), and a window that holds the whole box makes the search exhaustive.
  const int W = geometry_.width, H = geometry_.height;
  const int bx0 = std::max(0, fx0_ - 1), by0 = std::max(0, fy0_ - 1);
  const int bx1 = std::min(W, fx1_ + 1), by1 = std::min(H, fy1_ + 1);
  const int r = bound_cells >= W + H ? W + H : static_cast<int>(std::ceil(bound_cells)) + 1;
  const int x0 = std::max(bx0, start.x - r), y0 = std::max(by0, start.y - r);
  const int x1 = std::min(bx1, start.x + r + 1), y1 = std::min(by1, start.y + r + 1);
  win_full_ = x0 == bx0 && y0 == by0 && x1 == bx1 && y1 == by1;
  build_window(x0, y0, x1, y1);
  // A window smaller than the box may stop at the bound: evaluate() counts no cost above it.
  planning::CostFieldOptions o;
  o.connectivity = planning::Connectivity::Eight;
  if (!win_full_) o.bound = bound_cells;
  search_valid_ = field_.compute({start.x - x0, start.y - y0}, o);
  return search_valid_;
}

void FrontierExplorer::build_window(int x0, int y0, int x1, int y1) {
  const int w = x1 - x0, h = y1 - y0;
  if (win_blocked_.width() != w || win_blocked_.height() != h) {
    win_blocked_ = Grid<std::uint8_t>(w, h, 0);
    win_cost_ = Grid<std::uint8_t>(w, h, 0);
  }
  for (int y = y0; y < y1; ++y) {
    std::memcpy(&win_blocked_(0, y - y0), &blocked_(x0, y), static_cast<std::size_t>(w));
    std::memcpy(&win_cost_(0, y - y0), &costmap_(x0, y), static_cast<std::size_t>(w));
  }
  // The window's corner is blocked, as the flood that CostField replaced needed an unreachable
  // goal. It changes no cost that counts: it lies beyond the bound, or outside the box of
  // known-free cells (never free) when the window is the whole box; keep_goal's A* keeps its
  // routes as they were.
  win_blocked_(0, 0) = 1;
  win_x0_ = x0, win_y0_ = y0;
  grid_map_.assign(win_blocked_, win_cost_, config_.cost_weight, geometry_.cell_m);  // in place
}

bool FrontierExplorer::keep_goal(const Pose2& pose, double t_s, FrontierDecision* out) {
  // A periodic choice with a goal: the current goal stays while a frontier is still next to it
  // (the same-frontier rule of the full choice), so only that and a fresh route are needed:
  // an A* in the box around robot and goal, not the Dijkstra over everything.
  const double cell = geometry_.cell_m;
  const double reach = config_.blacklist_radius_m + 1.5 * cell;
  const Frontier* near = nullptr;
  double nd = reach;
  for (const Frontier& f : frontiers_)
    for (const Cell& c : f.cells) {
      const double d = (geometry_.center(c.x, c.y) - goal_m_).norm();
      if (d <= nd) nd = d, near = &f;
    }
  if (!near) {  // the goal's frontier is gone: a full choice
    choice_reason_ = "frontier_gone";
    return false;
  }
  Cell start;
  if (!find_start(pose.position, &start)) {
    choice_reason_ = "no_start";
    return false;
  }
  const int W = geometry_.width, H = geometry_.height;
  const Cell g = goal_cell_;
  const int margin = std::max(static_cast<int>(std::ceil(1.0 / cell)),
                              std::max(std::abs(g.x - start.x), std::abs(g.y - start.y)) / 2);
  const int x0 = std::max({0, fx0_ - 1, std::min(start.x, g.x) - margin});
  const int y0 = std::max({0, fy0_ - 1, std::min(start.y, g.y) - margin});
  const int x1 = std::min({W, fx1_ + 1, std::max(start.x, g.x) + margin + 1});
  const int y1 = std::min({H, fy1_ + 1, std::max(start.y, g.y) + margin + 1});
  build_window(x0, y0, x1, y1);
  planning::PlanQuery q;
  q.start = {start.x - x0, start.y - y0};
  q.goal = {g.x - x0, g.y - y0};
  q.connectivity = planning::Connectivity::Eight;
  q.timed = false;
  search_valid_ = false;
  const planning::PlanResult res = search_.solve(q, planning::Heuristic::Matching);
  if (res.status != planning::PlanStatus::Exact) {  // blocked now: a full choice
    choice_reason_ = "route_blocked";
    return false;
  }
  goal_path_m_.clear();
  for (const Cell& c : res.path) goal_path_m_.push_back(geometry_.center(c.x + x0, c.y + y0));
  ++stats_.route_refreshes;
  (void)t_s;
  *out = current_decision();
  out->new_goal = false;
  return true;
}

double FrontierExplorer::closed_cost(int x, int y) const {
  const Cell c{x - win_x0_, y - win_y0_};
  if (!search_valid_ || !grid_map_.in_bounds(c)) return -1.0;
  return field_.cost(grid_map_.index(c));
}

std::vector<Vec2> FrontierExplorer::trace(std::uint32_t target) const {
  std::vector<Vec2> path;
  for (const Cell& c : field_.path_to(target))
    path.push_back(geometry_.center(c.x + win_x0_, c.y + win_y0_));
  return path;
}

int FrontierExplorer::unknown_in_disc(int cx, int cy, double rc) const {
  return disc_spans_.count(row_unknown_, cx, cy, rc);  // row half-widths computed once per rc
}

// ---------------------------------------------------------------------------------------------
// Blacklist.

const FrontierExplorer::BlacklistEntry* FrontierExplorer::blacklist_hit(const Vec2& p) const {
  for (const BlacklistEntry& e : blacklist_)
    if ((e.position_m - p).norm() <= config_.blacklist_radius_m) return &e;
  return nullptr;
}

void FrontierExplorer::add_blacklist(const Vec2& p, double t_s, bool failed_to_reach,
                                     bool count_attempt) {
  ++stats_.blacklist_entries;
  for (BlacklistEntry& e : blacklist_)
    if ((e.position_m - p).norm() <= config_.blacklist_radius_m) {
      e.until_s = t_s + config_.blacklist_time_s;
      e.attempts += count_attempt;
      e.failed_to_reach = failed_to_reach;
      return;
    }
  blacklist_.push_back({p, t_s + config_.blacklist_time_s, 1, failed_to_reach});
}

void FrontierExplorer::count_visit(const Vec2& p) {
  // Every arrival at a place counts as an attempt there, cleared or not: a frontier that comes
  // back where the robot has already stood max_goal_attempts times (the map flickering at a
  // wall, a frontier beyond it) is given up, so arrivals cannot shuttle between two places.
  for (BlacklistEntry& e : blacklist_)
    if ((e.position_m - p).norm() <= config_.blacklist_radius_m) {
      ++e.attempts;
      e.failed_to_reach = false;
      return;
    }
  blacklist_.push_back({p, -1e300, 1, false});  // counted, not active
}

// ---------------------------------------------------------------------------------------------
// Steps.

void FrontierExplorer::finish(EndReason reason, double t_s, const Vec2& where,
                              const std::string& why) {
  end_.reason = reason;
  end_.t_s = t_s;
  end_.where_m = where;
  end_.why = why;
  end_.frontiers_left.clear();
  end_.unreachable_frontiers = end_.given_up_frontiers = end_.enclosed_frontiers = 0;
  for (const Frontier& f : frontiers_) {
    end_.frontiers_left.push_back({f.centroid_m, f.size_cells, f.status});
    end_.unreachable_frontiers += f.status == FrontierStatus::Unreachable;
    end_.given_up_frontiers += f.status == FrontierStatus::GivenUp;
    end_.enclosed_frontiers += f.status == FrontierStatus::Enclosed;
  }
  has_goal_ = false;
}

void FrontierExplorer::count_statuses(FrontierEvent& e, bool chosen_is_candidate) const {
  for (const Frontier& o : frontiers_) {
    ++e.frontiers;
    e.candidates += o.status == FrontierStatus::Candidate ||
                    (chosen_is_candidate && o.status == FrontierStatus::Chosen);
    e.blacklisted += o.status == FrontierStatus::Blacklisted;
    e.unreachable += o.status == FrontierStatus::Unreachable;
    e.beyond += o.status == FrontierStatus::Beyond;
    e.given_up += o.status == FrontierStatus::GivenUp;
    e.enclosed += o.status == FrontierStatus::Enclosed;
  }
}

void FrontierExplorer::note_wait(const Pose2& pose, double t_s, const char* reason) {
  if (wait_why_ == last_wait_why_) return;
  last_wait_why_ = wait_why_;
  FrontierEvent e;
  e.kind = FrontierEvent::Kind::Wait;
  e.t_s = t_s;
  e.robot_m = pose.position;
  e.reason = reason;
  e.why = wait_why_;
  e.previous_goal_id = goal_id_;
  count_statuses(e, false);
  events_.push_back(std::move(e));
  choice_reason_ = "wait_over";
  choice_why_.clear();
}

FrontierDecision FrontierExplorer::current_decision() const {
  FrontierDecision d;
  if (done()) {
    d.action = FrontierDecision::Action::Done;
    d.why = std::string(to_string(end_.reason)) + ": " + end_.why;
  } else if (has_goal_) {
    d.action = FrontierDecision::Action::Goal;
    d.goal_m = goal_m_;
    d.path_m = goal_path_m_;
    d.goal_id = goal_id_;
  } else {
    d.action = FrontierDecision::Action::Wait;
    d.why = wait_why_;
  }
  return d;
}

bool FrontierExplorer::choice_due(const Pose2& pose, double t_s) const {
  if (done()) return false;
  if (!have_map_ || goal_reached_ || force_full_choice_) return true;
  if (t_s - last_choice_t_s_ >= config_.replan_period_s) return true;
  if (!has_goal_ && t_s >= next_expiry_s_) return true;
  if (has_goal_) {
    if ((pose.position - goal_m_).norm() <= config_.goal_tolerance_m) return true;
    if (t_s - last_progress_t_s_ >= config_.stall_timeout_s) return true;
  }
  return false;
}

bool FrontierExplorer::wants_map(const Pose2& pose, double t_s) const {
  return choice_due(pose, t_s);
}

void FrontierExplorer::fail_goal(double t_s, bool stalled) {
  add_blacklist(goal_m_, t_s, true);
  if (stalled) {
    ++stats_.stalls;
    choice_reason_ = "stalled";
    choice_why_ = fmt::format("no progress for {} s", config_.stall_timeout_s);
  } else {
    ++stats_.navigator_failures;
    choice_reason_ = "navigator_failed";
  }
  ++consecutive_failures_;
  has_goal_ = false;
}

void FrontierExplorer::set_team_targets(std::vector<Vec2> targets_m, double radius_m,
                                        double release_utility) {
  if (targets_m == team_targets_m_ && radius_m == team_radius_m_) return;
  team_targets_m_ = std::move(targets_m);
  team_radius_m_ = radius_m > 0 ? radius_m : config_.sensor_range_m;
  if (release_utility > 1.0 || !has_goal_ || team_utility(goal_m_) < release_utility)
    force_full_choice_ = true;
}

void FrontierExplorer::set_assigned_target(std::optional<Vec2> target_m) {
  if (target_m == assigned_m_) return;
  assigned_m_ = target_m;
  if (assigned_m_ && (!has_goal_ || (goal_m_ - *assigned_m_).norm() > config_.blacklist_radius_m))
    force_full_choice_ = true;
}

double FrontierExplorer::team_utility(const Vec2& p) const {
  double u = 1.0;
  for (const Vec2& t : team_targets_m_) u -= std::max(0.0, 1.0 - (p - t).norm() / team_radius_m_);
  return std::max(0.0, u);
}

void FrontierExplorer::report_goal_failed(double t_s, const std::string& why) {
  if (!has_goal_ || done()) return;
  wait_why_ = "goal failed: " + why;
  fail_goal(t_s, false);
  choice_why_ = why;
  last_choice_t_s_ = -1e300;  // choose at the next update
}

const FrontierDecision& FrontierExplorer::update(const mapping::CellStateGrid& map,
                                                 const Pose2& pose, double t_s,
                                                 std::optional<std::uint64_t> map_version) {
  // Between choices the last decision is handed back as it is (no copy, no allocation).
  decision_.new_goal = false;
  if (done()) return decision_;
  if (!started_) {
    started_ = true;
    t_start_s_ = t_s;
    last_progress_t_s_ = t_s;
  }
  if (config_.time_limit_s > 0 && t_s - t_start_s_ >= config_.time_limit_s) {
    finish(EndReason::TimeUp, t_s, pose.position,
           fmt::format("time limit of {} s reached with {} frontiers left", config_.time_limit_s,
                       frontiers_.size()));
    decision_ = current_decision();
    return decision_;
  }
  if (has_goal_) {
    const double d = (pose.position - goal_m_).norm();
    if (d < best_goal_dist_m_ - config_.progress_min_m) {
      best_goal_dist_m_ = d;
      last_progress_t_s_ = t_s;
    }
    if (d <= config_.goal_tolerance_m) {
      goal_reached_ = true;
      reached_goal_m_ = goal_m_;
      has_goal_ = false;
      ++stats_.goals_reached;
      count_visit(goal_m_);
      choice_reason_ = "reached";
      choice_why_.clear();
      consecutive_failures_ = 0;
    }
  }
  // Looks between choices use the map as last read: a cell that became known since is no
  // frontier cell at the next read anyway.
  if (!choice_due(pose, t_s)) {
    if (have_map_) look(pose);
    return decision_;
  }
  sync_map(map, map_version);
  look(pose);
  if (known_cells_ >= progress_known_cells_ + config_.progress_min_cells) {
    progress_known_cells_ = known_cells_;
    last_progress_t_s_ = t_s;
  }
  if (has_goal_ && t_s - last_progress_t_s_ >= config_.stall_timeout_s) {
    wait_why_ = "goal stalled";
    fail_goal(t_s, true);
  }
  choose(pose, t_s, &decision_);
  return decision_;
}

void FrontierExplorer::set_goal(const Frontier& f, const Pose2& pose, double t_s,
                                bool same_frontier, FrontierDecision* out) {
  const Vec2 old = goal_m_;
  has_goal_ = true;
  goal_cell_ = f.goal_cell;
  goal_m_ = f.goal_m;
  goal_path_m_ = trace(grid_map_.index({f.goal_cell.x - win_x0_, f.goal_cell.y - win_y0_}));
  if (!same_frontier) {
    FrontierEvent e;
    e.kind = FrontierEvent::Kind::Goal;
    e.t_s = t_s;
    e.robot_m = pose.position;
    e.reason = choice_reason_;
    e.why = choice_why_;
    e.previous_goal_id = goal_id_;
    e.goal_id = goal_id_ + 1;
    e.goal_m = f.goal_m;
    e.goal_cell = {f.goal_cell.x - 1, f.goal_cell.y - 1};
    e.centroid_m = f.centroid_m;
    e.size_cells = f.size_cells;
    e.path_cost_m = f.path_cost_m;
    e.gain = f.gain;
    e.utility = f.utility;
    e.score = f.score;
    count_statuses(e, true);
    events_.push_back(std::move(e));
    choice_why_.clear();
    last_wait_why_.clear();
    ++goal_id_;
    ++stats_.goals_chosen;
    best_goal_dist_m_ = (pose.position - goal_m_).norm();
    last_progress_t_s_ = t_s;
    progress_known_cells_ = known_cells_;
  } else if (!(old == goal_m_)) {
    best_goal_dist_m_ = std::min(best_goal_dist_m_, (pose.position - goal_m_).norm());
  }
  choice_reason_ = "periodic";  // the next new goal's reason is set by what ends this one
  *out = current_decision();
  out->new_goal = !same_frontier;
}

void FrontierExplorer::evaluate(bool have_start, bool exhaustive, double bound_cells) {
  const double cell = geometry_.cell_m;
  const int W = geometry_.width, H = geometry_.height;
  for (Frontier& f : frontiers_) {
    f.has_goal = false;
    f.path_cost_m = f.gain = f.score = 0.0;
    f.utility = 1.0;
    f.status = exhaustive || !have_start ? FrontierStatus::Unreachable : FrontierStatus::Beyond;
    if (!have_start) continue;
    // The free frontier-adjacent reachable cell nearest the centroid (ties: smaller cost); in a
    // bounded search only cells whose cost is exact (within the bound) count.
    const double cx = (f.centroid_m.x - geometry_.origin_m.x) / cell - 0.5;
    const double cy = (f.centroid_m.y - geometry_.origin_m.y) / cell - 0.5;
    double best_d2 = std::numeric_limits<double>::infinity(), best_g = best_d2;
    auto consider = [&](int x, int y, bool fallback = false) {
      const double g = closed_cost(x, y);
      if (g < 0 || (!exhaustive && g > bound_cells)) return;
      const double d2 = (x - cx) * (x - cx) + (y - cy) * (y - cy);
      if (!(d2 < best_d2 || (d2 == best_d2 && g < best_g))) return;
      // A fallback goal must see its frontier: one behind a wall (free cells a beam put beyond
      // it) is not reached by standing on the wall's near side, and would never clear.
      if (fallback && !sees_frontier(x, y, f)) return;
      {
        best_d2 = d2, best_g = g;
        f.goal_cell = {x, y};
        f.has_goal = true;
      }
    };
    for (const Cell& c : f.cells)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) consider(c.x + dx, c.y + dy);
    if (!f.has_goal) {
      const int r = static_cast<int>(std::floor(config_.goal_fallback_radius_m / cell));
      const int icx = static_cast<int>(std::lround(cx)), icy = static_cast<int>(std::lround(cy));
      for (int y = std::max(0, icy - r); y <= std::min(H - 1, icy + r); ++y)
        for (int x = std::max(0, icx - r); x <= std::min(W - 1, icx + r); ++x)
          if ((x - icx) * (x - icx) + (y - icy) * (y - icy) <= r * r) consider(x, y, true);
    }
    if (!f.has_goal) continue;
    f.goal_m = geometry_.center(f.goal_cell.x, f.goal_cell.y);
    f.path_cost_m = best_g * cell;
    f.gain = config_.gain == FrontierGain::UnknownArea
                 ? visible_.count_unknown(cells_, f.goal_cell.x, f.goal_cell.y,
                                          config_.sensor_range_m / cell) *
                       cell * cell
                 : f.size_cells * cell;
    f.utility = team_utility(f.goal_m);
    f.score = config_.gain_scale * f.gain * f.utility - config_.potential_scale * f.path_cost_m;
    f.status = f.gain < config_.min_gain ? FrontierStatus::TooSmall : FrontierStatus::Candidate;
    if (config_.enclosed_test) {
      // What min_gain needs, in cells (an area: only for the unknown_area gain), at least one.
      const bool area = config_.gain == FrontierGain::UnknownArea && config_.min_gain > 0;
      const int cap =
          area ? std::max(1, static_cast<int>(std::ceil(config_.min_gain / (cell * cell) - 1e-9)))
               : 1;
      f.enterable_cells = enterable_unknown(f, cap);
      if (f.enterable_cells == 0)
        f.status = FrontierStatus::Enclosed;
      else if (area && f.enterable_cells < cap)
        f.status = FrontierStatus::TooSmall;
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Enclosed unknown. The visible-disc gain counts Unknown cells in sight of the goal, and sight
// passes through any gap in a wall's face that the map holds Free (a noisy reading, a cone's
// grazing ray): the Unknown inside a wall or a box, and beyond the arena's outer wall, then
// makes a frontier look worth the drive, and standing at it never clears it (the sensors cannot
// see inside an obstacle), so the run went on to its time limit. What tells such a frontier from
// an open door is the robot: a door it can pass has cells at least robot_radius_m from every
// Occupied cell, the same cells the path cost may use; a gap narrower than the robot, the band of
// unresolved cells in front of a face, the inside of a wall has none. The test is optimistic
// about what is unknown (an Unknown cell counts as passable), as the map would be if it were all
// free, so it never closes a way the robot might still find open.

bool FrontierExplorer::enterable(int x, int y) const {
  return x >= 0 && y >= 0 && x < geometry_.width && y < geometry_.height &&
         cells_(x, y) == CellState::Unknown && costmap_(x, y) < planning::kInscribedCost;
}

int FrontierExplorer::enterable_unknown(const Frontier& f, int cap) {
  const int W = geometry_.width, H = geometry_.height;
  if (reach_mark_.width() != W || reach_mark_.height() != H) reach_mark_.assign(W, H, 0);
  auto index = [W](int x, int y) { return static_cast<std::uint32_t>(y * W + x); };
  auto passable_free = [&](int x, int y) {
    return x >= 0 && y >= 0 && x < W && y < H && !blocked_(x, y) &&
           costmap_(x, y) < planning::kInscribedCost;
  };
  reach_stack_.clear();
  reach_seen_.clear();
  for (const Cell& c : f.cells) {
    if (reach_mark_(c.x, c.y) || !enterable(c.x, c.y)) continue;
    if (!passable_free(c.x - 1, c.y) && !passable_free(c.x + 1, c.y) &&
        !passable_free(c.x, c.y - 1) && !passable_free(c.x, c.y + 1))
      continue;
    reach_mark_(c.x, c.y) = 1;
    reach_seen_.push_back(index(c.x, c.y));
    reach_stack_.push_back(index(c.x, c.y));
  }
  // Bounded flood over enterable Unknown cells (4-connected): stops once cap cells are counted.
  int n = 0;
  while (!reach_stack_.empty() && n < cap) {
    const std::uint32_t i = reach_stack_.back();
    reach_stack_.pop_back();
    ++n;
    const int x = static_cast<int>(i) % W, y = static_cast<int>(i) / W;
    const int nb[4][2] = {{x + 1, y}, {x - 1, y}, {x, y + 1}, {x, y - 1}};
    for (const auto& q : nb)
      if (enterable(q[0], q[1]) && !reach_mark_(q[0], q[1])) {
        reach_mark_(q[0], q[1]) = 1;
        reach_seen_.push_back(index(q[0], q[1]));
        reach_stack_.push_back(index(q[0], q[1]));
      }
  }
  for (const std::uint32_t i : reach_seen_) reach_mark_.data()[i] = 0;
  return n;
}

void FrontierExplorer::choose(const Pose2& pose, double t_s, FrontierDecision* out) {
  ++stats_.choices;
  last_choice_t_s_ = t_s;
  const bool changed = map_changed_;
  map_changed_ = false;
  if (changed || frontiers_.empty()) detect_frontiers();
  const bool forced = force_full_choice_;
  force_full_choice_ = false;
  if (forced && has_goal_) choice_reason_ = "team_targets";
  if (has_goal_ && !goal_reached_ && !forced && keep_goal(pose, t_s, out)) return;
  // A goal whose route the map has closed since it was chosen (a gap in a wall that a later
  // reading filled): if the full choice below does not find it again, its place counts an
  // attempt. A gap that opens and closes with the readings (a thin wall's face flickering
  // between Free and Occupied) otherwise lures the robot back without end: each closure is a
  // new choice and no place is ever given up (map 1 ToF seed 2: 50 such goals in 600 s).
  const bool route_blocked = has_goal_ && choice_reason_ == "route_blocked";
  const Vec2 blocked_goal = goal_m_;
  const double cell = geometry_.cell_m;
  Cell start;
  const bool have_start = find_start(pose.position, &start);
  // The largest gain any frontier can have: the whole sensor disc unknown, or the longest
  // frontier. A frontier costlier than bound_m then scores at most
  // gain_scale * gain_max - potential_scale * bound_m.
  double gain_max = 0.0;
  if (config_.gain == FrontierGain::UnknownArea) {
    const double rc = config_.sensor_range_m / cell;
    for (int dy = -static_cast<int>(rc); dy <= static_cast<int>(rc); ++dy)
      gain_max += 2 * std::floor(std::sqrt(std::max(0.0, rc * rc - dy * dy))) + 1;
    // Tighter, when it is cheap enough: a goal is an 8-neighbour of a frontier cell (within
    // sqrt 2 cells), so its disc lies in the disc of rc + 1.5 around that cell; a fallback goal
    // lies within goal_fallback_radius_m of the centroid. The largest such count bounds every
    // frontier's gain (which counts only the disc's Unknown cells in sight, fewer still).
    long long cells_total = 0;
    for (const Frontier& f : frontiers_) cells_total += f.size_cells;
    const double rc_cell = rc + 1.5;
    const double rc_fall = rc + config_.goal_fallback_radius_m / cell + 1.5;
    if (cells_total * static_cast<long long>(2 * rc_cell + 1) <= 400000) {
      int most = 0;
      for (const Frontier& f : frontiers_) {
        for (const Cell& c : f.cells) most = std::max(most, unknown_in_disc(c.x, c.y, rc_cell));
        if (config_.goal_fallback_radius_m > 0)
          most = std::max(most, unknown_in_disc(geometry_.cell_x(f.centroid_m.x),
                                                geometry_.cell_y(f.centroid_m.y), rc_fall));
      }
      gain_max = std::min(gain_max, static_cast<double>(most));
    }
    gain_max *= cell * cell;
  } else {
    for (const Frontier& f : frontiers_) gain_max = std::max(gain_max, f.size_cells * cell);
  }
  // First bound: gain_scale * gain_max / potential_scale, past which a frontier cannot score
  // above 0, so one search suffices whenever the best score is positive (at least 1 m).
  double bound_cells =
      std::max(1.0, config_.gain_scale * gain_max / std::max(config_.potential_scale, 1e-12)) /
      cell;
  if (config_.potential_scale <= 0) bound_cells = std::numeric_limits<double>::infinity();
  const Frontier* best = nullptr;
  bool same = false;
  double next_expiry = std::numeric_limits<double>::infinity();
  for (;;) {
    bool exhaustive = true;
    if (have_start) {
      plan_window(start, bound_cells);
      exhaustive = win_full_ || !search_valid_;
    }
    ++stats_.searches;
    evaluate(have_start && search_valid_, exhaustive, bound_cells);
    // A goal reached while a frontier stays there would be chosen again and again: blacklist
    // it. (It lies at the robot, well within the first bound.)
    if (goal_reached_) {
      goal_reached_ = false;
      for (const Frontier& f : frontiers_)
        if (f.has_goal && (f.goal_m - reached_goal_m_).norm() <= config_.blacklist_radius_m) {
          add_blacklist(reached_goal_m_, t_s, false, false);  // the arrival was counted
          ++stats_.reached_not_cleared;
          choice_reason_ = "reached_not_cleared";
          break;
        }
    }
    next_expiry = std::numeric_limits<double>::infinity();
    for (Frontier& f : frontiers_) {
      // A frontier too small to go to is never chosen, blacklisted or not (nor waited for).
      if (!f.has_goal || f.status == FrontierStatus::TooSmall ||
          f.status == FrontierStatus::Enclosed)
        continue;
      if (const BlacklistEntry* e = blacklist_hit(f.goal_m)) {
        if (e->attempts >= config_.max_goal_attempts) {
          f.status = FrontierStatus::GivenUp;
        } else if (t_s < e->until_s) {
          f.status = FrontierStatus::Blacklisted;
          next_expiry = std::min(next_expiry, e->until_s);
        }
      }
    }
    // The current goal stays while its frontier is a candidate (the one whose goal lies
    // nearest, within the blacklist radius), so periodic choices do not flip between near-equal
    // frontiers.
    best = nullptr;
    same = false;
    if (has_goal_ && !forced) {
      double bd = config_.blacklist_radius_m;
      for (const Frontier& f : frontiers_)
        if (f.status == FrontierStatus::Candidate && (f.goal_m - goal_m_).norm() <= bd)
          bd = (f.goal_m - goal_m_).norm(), best = &f, same = true;
    }
    if (!best)
      for (const Frontier& f : frontiers_) {
        if (f.status != FrontierStatus::Candidate) continue;
        if (!best || f.score > best->score ||
            (f.score == best->score && f.path_cost_m < best->path_cost_m))
          best = &f;
      }
    // The master's assignment, when a candidate is there, over the own best; until the search
    // is exhaustive it may still lie beyond the bound.
    bool assigned_found = false;
    if (assigned_m_ && !same) {
      double ad = config_.blacklist_radius_m;
      for (const Frontier& f : frontiers_)
        if (f.status == FrontierStatus::Candidate && (f.goal_m - *assigned_m_).norm() <= ad)
          ad = (f.goal_m - *assigned_m_).norm(), best = &f, assigned_found = true;
    }
    if (exhaustive || same || assigned_found) break;
    if (assigned_m_) {
      bound_cells *= 2;
      continue;
    }
    // Branch and bound: a frontier beyond the bound cannot beat the best one found when
    // potential_scale * bound_m >= gain_scale * gain_max - best score.
    if (best) {
      const double needed_m =
          (config_.gain_scale * gain_max - best->score) / config_.potential_scale;
      if (needed_m <= bound_cells * cell) break;
      bound_cells = std::max(2 * bound_cells, 1.05 * needed_m / cell);
    } else {
      bound_cells *= 2;
    }
  }
  next_expiry_s_ = 1e300;
  if (route_blocked && !same) {
    add_blacklist(blocked_goal, t_s, false);
    ++stats_.routes_blocked;
  }
  if (consecutive_failures_ >= config_.max_consecutive_failures) {
    finish(EndReason::Stuck, t_s, pose.position,
           fmt::format("{} goals in a row not reached (stalled or navigator failed); robot at "
                       "({:.3f}, {:.3f}) m",
                       consecutive_failures_, pose.position.x, pose.position.y));
    *out = current_decision();
    return;
  }
  if (best) {
    if (!same && has_goal_ && best->goal_m == goal_m_) same = true;  // forced, same place
    no_start_since_s_ = -1.0;
    Frontier& chosen = frontiers_[static_cast<std::size_t>(best - frontiers_.data())];
    chosen.status = FrontierStatus::Chosen;
    set_goal(chosen, pose, t_s, same, out);
    return;
  }
  has_goal_ = false;
  if (!have_start) {
    if (no_start_since_s_ < 0) no_start_since_s_ = t_s;
    const std::string where =
        fmt::format("robot at ({:.3f}, {:.3f}) m has no traversable known-free cell within {} m",
                    pose.position.x, pose.position.y, config_.start_snap_radius_m);
    if (t_s - no_start_since_s_ >= config_.stall_timeout_s) {
      finish(EndReason::Stuck, t_s, pose.position,
             where + fmt::format(" for {} s", config_.stall_timeout_s));
    } else {
      wait_why_ = where;
      note_wait(pose, t_s, "no_start");
    }
    *out = current_decision();
    return;
  }
  no_start_since_s_ = -1.0;
  if (std::isfinite(next_expiry)) {
    int n = 0;
    for (const Frontier& f : frontiers_) n += f.status == FrontierStatus::Blacklisted;
    wait_why_ = fmt::format("{} reachable frontiers all blacklisted; first entry expires at {} s",
                            n, next_expiry);
    next_expiry_s_ = next_expiry;
    note_wait(pose, t_s, "blacklisted");
    *out = current_decision();
    return;
  }
  // Nothing reachable is left. A place the robot could not get to in max_goal_attempts tries is
  // a failure of the robot (stuck); a place reached without clearing its frontier is not.
  for (const Frontier& f : frontiers_) {
    if (f.status != FrontierStatus::GivenUp) continue;
    const BlacklistEntry* e = blacklist_hit(f.goal_m);
    if (e && e->failed_to_reach) {
      finish(EndReason::Stuck, t_s, f.goal_m,
             fmt::format("goal ({:.3f}, {:.3f}) m not reached in {} attempts; robot at ({:.3f}, "
                         "{:.3f}) m",
                         f.goal_m.x, f.goal_m.y, e->attempts, pose.position.x, pose.position.y));
      *out = current_decision();
      return;
    }
  }
  int unreachable = 0, given_up = 0, too_small = 0, enclosed = 0;
  for (const Frontier& f : frontiers_) {
    unreachable += f.status == FrontierStatus::Unreachable;
    given_up += f.status == FrontierStatus::GivenUp;
    too_small += f.status == FrontierStatus::TooSmall;
    enclosed += f.status == FrontierStatus::Enclosed;
  }
  std::string why = too_small > 0
                        ? fmt::format(
                              "no reachable frontier left worth {} ({} unreachable, {} reached "
                              "without clearing, {} gaining less",
                              config_.min_gain, unreachable, given_up, too_small)
                        : fmt::format(
                              "no reachable frontier left ({} unreachable, {} reached without "
                              "clearing",
                              unreachable, given_up);
  if (enclosed > 0) why += fmt::format(", {} enclosed", enclosed);
  finish(EndReason::Explored, t_s, pose.position, why + ")");
  *out = current_decision();
}

}  // namespace swarmmap::explore

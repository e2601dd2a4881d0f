// Frontier exploration (Yamauchi 1997) on the robot's own map: frontier cells are unknown cells
// with a free 4-neighbour, grouped 8-connected; each frontier gets a reachable goal cell, a path
// cost from one Dijkstra from the robot over the inflated known-free space (planning::CostField
// on a planning::GridMap built from planning::inflate), and a gain (unknown area
// within the sensor range, or frontier length); the largest gain_scale * gain - potential_scale *
// cost wins. Goals that fail (stall, navigator failure, or reached without the frontier going
// away) are blacklisted for a while, and given up after max_goal_attempts. The run always ends
// for a written reason: explored (no reachable frontier left; unreachable ones listed), time_up,
// or stuck (where and why). docs/exploration.md has the rules, the formula and the keys.
//
// All positions are in the map's frame (the robot's own frame, as the map's geometry); the
// explorer never sees ground truth. It holds its working grids and search buffers, so a warm
// explorer allocates only when the map's geometry changes or frontiers are (re)listed.
#pragma once

#include <algorithm>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/grid.hpp"
#include "core/pose2.hpp"
#include "core/vec2.hpp"
#include "explore/disc_spans.hpp"
#include "explore/frontier_explorer_config.hpp"
#include "explore/visible_disc.hpp"
#include "mapping/map_geometry.hpp"
#include "planning/cost_field.hpp"
#include "planning/costmap.hpp"
#include "planning/graph_search.hpp"
#include "planning/grid_map.hpp"
#include "planning/plan_types.hpp"

namespace swarmmap::explore {

/// What became of a frontier at the last choice.
enum class FrontierStatus {
  Candidate,    ///< reachable and not blacklisted: competed for the choice
  Chosen,       ///< the current goal
  Unreachable,  ///< no goal cell on the robot's traversable component (exhaustive search)
  Beyond,       ///< not reached within the cost bound this choice needed: cannot win (below)
  Blacklisted,  ///< its goal lies in an active blacklist entry (expires)
  GivenUp,      ///< its goal lies where max_goal_attempts failed
  TooSmall,     ///< reachable, but its gain is below min_gain: not worth the drive
  Enclosed,     ///< reachable, but the robot cannot enter its unknown side (enclosed_test)
};
const char* to_string(FrontierStatus status);

struct Frontier {
  std::vector<planning::Cell> cells;  ///< the unknown frontier cells (map cells)
  int size_cells = 0;
  Vec2 centroid_m;           ///< mean of the cell centres (m, map frame)
  bool has_goal = false;     ///< a reachable goal cell exists
  planning::Cell goal_cell;  ///< free and traversable (valid when has_goal)
  Vec2 goal_m;               ///< its centre (m)
  double path_cost_m = 0.0;  ///< Dijkstra cost to the goal (m, costmap-weighted)
  double gain = 0.0;         ///< m^2 (unknown_area) or m (frontier_length)
  /// Unknown cells the robot could enter from this frontier (enclosed_test's bounded flood,
  /// counted up to what min_gain needs, at least 1); 0: enclosed.
  int enterable_cells = 0;
  double utility = 1.0;  ///< 1 less the team discount around teammates' targets (set_team_targets)
  double score = 0.0;    ///< gain_scale * gain * utility - potential_scale * path_cost_m
  FrontierStatus status = FrontierStatus::Unreachable;
};

enum class EndReason { None, Explored, TimeUp, Stuck };
const char* to_string(EndReason reason);  ///< "none", "explored", "time_up", "stuck"

/// A frontier left at the end, as it was last seen.
struct FrontierSummary {
  Vec2 centroid_m;
  int size_cells = 0;
  FrontierStatus status = FrontierStatus::Unreachable;
};

struct FrontierEnd {
  EndReason reason = EndReason::None;
  double t_s = 0.0;
  Vec2 where_m;     ///< the robot's position, or for a given-up goal that goal (m)
  std::string why;  ///< one line, for events and the run summary
  std::vector<FrontierSummary> frontiers_left;  ///< every frontier left, unreachable included
  int unreachable_frontiers = 0;
  int given_up_frontiers = 0;
  int enclosed_frontiers = 0;  ///< reachable, but no way for the robot into their unknown side
};

struct FrontierExplorerStats {
  int goals_chosen = 0;     ///< distinct goals handed out
  int choices = 0;          ///< frontier choices run
  int searches = 0;         ///< Dijkstra runs (a choice widens its cost bound when it must)
  int route_refreshes = 0;  ///< periodic choices that kept the goal: only an A* for its route
  int map_shifts = 0;  ///< snapshots whose window grew or moved by whole cells (no full rebuild)
  int map_reads = 0;   ///< snapshots compared
  int goals_reached = 0;
  int reached_not_cleared = 0;  ///< reached, but a frontier stayed there: blacklisted
  int stalls = 0;               ///< goals failed by the stall rule
  int navigator_failures = 0;   ///< goals failed by report_goal_failed
  int blacklist_entries = 0;    ///< entries made (repeats at one place counted)
  int routes_blocked = 0;       ///< goals left because the map closed their route (blacklisted)
  int looks = 0;          ///< viewpoints at which frontier cells near the robot were looked at
  int retired_cells = 0;  ///< frontier cells retired: looked at retire_looks times, unknown
};

/// Something the explorer decided, for events.jsonl (take_events): a new goal, a wait, the end.
struct FrontierEvent {
  enum class Kind {
    Goal,  ///< a new goal was chosen (a goal kept, or moved along its frontier, is not an event)
    Wait,  ///< the explorer began to wait (or waits for another reason than before)
  };
  Kind kind = Kind::Goal;
  double t_s = 0.0;
  Vec2 robot_m;  ///< the estimated position (m, map frame)
  /// Goal: why a new choice was made: start, reached, reached_not_cleared, stalled,
  /// navigator_failed, frontier_gone, route_blocked, no_start, team_targets, wait_over.
  /// Wait: blacklisted (every reachable frontier) or no_start.
  std::string reason;
  std::string why;  ///< one line for people (the navigator's reason, the wait's)
  // Goal only: the chosen frontier and the choice's figures.
  int goal_id = 0;
  int previous_goal_id = 0;  ///< 0: none
  Vec2 goal_m;
  planning::Cell goal_cell;  ///< in the snapshot's cells
  Vec2 centroid_m;
  int size_cells = 0;
  double path_cost_m = 0.0;
  double gain = 0.0;
  double utility = 1.0;
  double score = 0.0;
  // Every frontier of this choice by status (the chosen one counted as candidate).
  int frontiers = 0, candidates = 0, blacklisted = 0, unreachable = 0, beyond = 0, given_up = 0;
  int enclosed = 0;
};

/// What the robot should do now.
struct FrontierDecision {
  enum class Action {
    Goal,  ///< drive to goal_m (path_m is a route on the inflated grid, robot first)
    Wait,  ///< stand still: why says for what (blacklist expiry, no free space yet); bounded
    Done,  ///< exploration ended: see FrontierExplorer::end()
  };
  Action action = Action::Wait;
  Vec2 goal_m;
  std::vector<Vec2> path_m;  ///< cell centres from the robot's cell to the goal (m)
  bool new_goal = false;     ///< the goal differs from the previous decision's
  int goal_id = 0;           ///< 1, 2, ... per distinct goal
  std::string why;
};

class FrontierExplorer {
 public:
  explicit FrontierExplorer(const FrontierExplorerConfig& config);
  // The search holds a pointer to the explorer's own grid.
  FrontierExplorer(const FrontierExplorer&) = delete;
  FrontierExplorer& operator=(const FrontierExplorer&) = delete;

  const FrontierExplorerConfig& config() const { return config_; }

  /// True when update() at this pose and time will read the map (a choice is due). A caller
  /// whose snapshots are costly builds one only then; otherwise it may pass its last snapshot.
  bool wants_map(const Pose2& pose, double t_s) const;

  /// One step. `map` is the robot's current map; `pose` the estimated pose in its frame; t_s the
  /// run's time (s, nondecreasing). `map_version`, when given, must change whenever a cell
  /// changes (the map is then not compared cell by cell). Cheap unless a choice is due.
  /// The reference stays valid until the next call. Between choices it is the last decision
  /// with new_goal false, handed back without a copy (no allocation on the per-step path).
  const FrontierDecision& update(const mapping::CellStateGrid& map, const Pose2& pose, double t_s,
                                 std::optional<std::uint64_t> map_version = std::nullopt);

  /// Targets teammates are heading to (m, map frame), for coordinated exploration (Burgard et
  /// al. 2005): a frontier's gain is scaled by its utility max(0, 1 - sum_t P(|goal - t|)),
  /// P(d) = max(0, 1 - d / radius_m) (radius_m: the sensor range, say), so robots spread out.
  /// Changing them forces a full choice at the next update when the current goal's utility
  /// under the new targets is below release_utility (above 1, the default: always); otherwise
  /// the goal is kept and the new discount counts from the next full choice (hysteresis: a
  /// teammate's new plan does not pull a robot off a goal nobody else is heading to). An empty
  /// list turns it off.
  void set_team_targets(std::vector<Vec2> targets_m, double radius_m, double release_utility = 2.0);
  /// The place the team's master assigned this robot (m, map frame; nullopt: none), for
  /// coordinated exploration that follows the assignment: a full choice takes the candidate
  /// frontier whose goal lies nearest it, within blacklist_radius_m, over its own best (its own
  /// choice when no candidate is there). A new place away from the current goal forces a full
  /// choice at the next update.
  void set_assigned_target(std::optional<Vec2> target_m);
  /// The goal being driven to (m, map frame), if any.
  std::optional<Vec2> current_goal() const {
    return has_goal_ ? std::optional<Vec2>(goal_m_) : std::nullopt;
  }
  /// The team utility of a point under the current teammates' targets, in [0, 1].
  double team_utility(const Vec2& p) const;

  /// The navigator could not follow the route to the current goal: blacklist it and choose
  /// anew at the next update.
  void report_goal_failed(double t_s, const std::string& why);

  /// The events since the last call (oldest first), and clears them.
  std::vector<FrontierEvent> take_events() { return std::exchange(events_, {}); }
  bool has_events() const { return !events_.empty(); }

  bool done() const { return end_.reason != EndReason::None; }
  const FrontierEnd& end() const { return end_; }
  const FrontierExplorerStats& stats() const { return stats_; }
  /// The map geometry of the last choice: frontiers()'s cells are cells of it.
  const mapping::MapGeometry& geometry() const { return geometry_; }
  /// The frontiers of the last choice (statuses set; cells in the map's cells, see detect()),
  /// for plots, tests and team allocation.
  std::vector<Frontier> frontiers() const;

  struct BlacklistEntry {
    Vec2 position_m;
    double until_s = 0.0;  ///< active while t < until_s
    int attempts = 0;      ///< times blacklisted here; >= max_goal_attempts: given up for good
    bool failed_to_reach = false;  ///< last cause: not reached (stall/navigator), not "reached"
  };
  const std::vector<BlacklistEntry>& blacklist() const { return blacklist_; }

  /// Detection alone on `map` (no path cost): frontiers with cells, size and centroid, as the
  /// choice sees them (minimum size applied). For tests and the benchmark.
  std::vector<Frontier> detect(const mapping::CellStateGrid& map);

  /// For tests: cells whose cached frontier flag differs from the rule recomputed from the map
  /// as last read (0 when the cache is right; -1 when its shape is wrong).
  long long frontier_cache_mismatches() const;

  /// Frontier cells are given in the map's cells; a free cell on the map's border has its
  /// frontier cell just outside (x = -1 or width, y = -1 or height): the map ends there, so
  /// what lies beyond is unknown.

 private:
  void sync_map(const mapping::CellStateGrid& map, std::optional<std::uint64_t> version);
  void rebuild_costs(int x0, int y0, int x1, int y1);
  bool shift_into(const mapping::MapGeometry& g);
  void detect_frontiers();
  bool find_start(const Vec2& robot_m, planning::Cell* start) const;
  bool plan_window(planning::Cell start, double bound_cells);
  void build_window(int x0, int y0, int x1, int y1);
  bool keep_goal(const Pose2& pose, double t_s, FrontierDecision* out);
  double closed_cost(int x, int y) const;  ///< cells of cost, or -1 when not reached
  void choose(const Pose2& pose, double t_s, FrontierDecision* out);
  void evaluate(bool have_start, bool exhaustive, double bound_cells);
  void add_blacklist(const Vec2& p, double t_s, bool failed_to_reach, bool count_attempt = true);
  void count_visit(const Vec2& p);
  const BlacklistEntry* blacklist_hit(const Vec2& p) const;
  void finish(EndReason reason, double t_s, const Vec2& where, const std::string& why);
  void set_goal(const Frontier& f, const Pose2& pose, double t_s, bool same_frontier,
                FrontierDecision* out);
  FrontierDecision current_decision() const;
  bool choice_due(const Pose2& pose, double t_s) const;
  void fail_goal(double t_s, bool stalled);
  /// enclosed_test: Unknown cells of f the robot could enter, and the Unknown cells it could
  /// reach from them, counted up to cap (>= 1). See frontier_explorer.cpp.
  int enterable_unknown(const Frontier& f, int cap);
  bool enterable(int x, int y) const;
  Grid<std::uint8_t> reach_mark_;  ///< enterable_unknown's visited cells (reset after use)
  std::vector<std::uint32_t> reach_stack_, reach_seen_;
  /// Unknown cells whose centres lie within rc cells of cell (cx, cy)'s centre.
  int unknown_in_disc(int cx, int cy, double rc) const;
  /// frontier_rule, as cached in frontier_ (kept up to date where the map or looks change).
  bool is_frontier(int x, int y) const { return frontier_(x, y) != 0; }
  bool frontier_rule(int x, int y) const;
  std::vector<Vec2> trace(std::uint32_t target) const;

  FrontierExplorerConfig config_;
  // The map as last read, and what is derived from it.
  mapping::MapGeometry geometry_;
  Grid<mapping::CellState> cells_;
  std::optional<std::uint64_t> version_;
  bool have_map_ = false;
  bool map_changed_ = false;  ///< since the last choice
  long long known_cells_ = 0;
  // Box of every cell ever free [fx0_, fx1_) x [fy0_, fy1_) (working cells; grows only): no
  // path and no frontier lies outside it plus one cell.
  int fx0_ = 0, fy0_ = 0, fx1_ = 0, fy1_ = 0;
  void grow_free_box(int x, int y) {
    fx0_ = std::min(fx0_, x), fy0_ = std::min(fy0_, y);
    fx1_ = std::max(fx1_, x + 1), fy1_ = std::max(fy1_, y + 1);
  }
  Grid<std::uint8_t> occupied_;     ///< 1 = Occupied (the inflation's input)
  Grid<std::uint8_t> costmap_;      ///< planning::inflate of occupied_, kept up to date by windows
  Grid<std::uint8_t> blocked_;      ///< 1 = not Free (unknown is never traversable)
  Grid<std::int32_t> row_unknown_;  ///< per row, unknown cells in [0, x) (width + 1 per row)
  DiscSpans disc_spans_;            ///< unknown_in_disc's row half-widths
  VisibleDisc visible_;             ///< the gain's Unknown cells in sight of the goal
  // The Dijkstra runs on a window of the working grid around the robot (the whole grid when the
  // bound demands it); window cell (0, 0) is working cell (win_x0_, win_y0_).
  Grid<std::uint8_t> win_blocked_, win_cost_;
  int win_x0_ = 0, win_y0_ = 0;
  bool win_full_ = false;  ///< the window is the whole grid: the search was exhaustive
  planning::GridMap grid_map_;
  planning::CostField field_{grid_map_};     ///< the frontier choice's costs from the robot
  planning::GraphSearch search_{grid_map_};  ///< keep_goal's A* route
  bool search_valid_ = false;
  std::vector<Frontier> frontiers_;
  Grid<std::int32_t> label_;  ///< frontier label + 1 per cell, 0 = none (reset after use)
  Grid<std::uint8_t> looks_;  ///< times each unknown cell was looked at (retired at retire_looks)
  bool have_look_ = false;
  Pose2 last_look_;
  void look(const Pose2& pose);
  /// The cells between (x0, y0) and (x1, y1) hide nothing: no Occupied cell farther than
  /// wall_cells (Chebyshev) from (x1, y1), at most two Unknown ones.
  bool line_of_sight(int x0, int y0, int x1, int y1, int wall_cells) const;
  bool sees_frontier(int x, int y, const Frontier& f) const;
  std::vector<std::uint32_t> stack_;
  // Goal state.
  bool has_goal_ = false;
  Vec2 goal_m_;
  planning::Cell goal_cell_;
  std::vector<Vec2> goal_path_m_;
  int goal_id_ = 0;
  double best_goal_dist_m_ = 0.0;
  double last_progress_t_s_ = 0.0;
  long long progress_known_cells_ = 0;
  bool goal_reached_ = false;
  Vec2 reached_goal_m_;
  std::string wait_why_;
  int consecutive_failures_ = 0;
  double last_choice_t_s_ = -1e300;
  double t_start_s_ = 0.0;
  bool started_ = false;
  double no_start_since_s_ = -1.0;
  double next_expiry_s_ = 1e300;  ///< waiting on the blacklist: choose again at this time
  std::vector<BlacklistEntry> blacklist_;
  FrontierExplorerStats stats_;
  FrontierEnd end_;
  FrontierDecision decision_;  ///< what update() hands back
  std::vector<Vec2> team_targets_m_;
  double team_radius_m_ = 1.0;
  std::optional<Vec2> assigned_m_;  ///< set_assigned_target
  bool force_full_choice_ = false;
  // Events.
  std::vector<FrontierEvent> events_;
  std::string choice_reason_ = "start";  ///< why the next new goal is chosen
  std::string choice_why_;
  std::string last_wait_why_;  ///< the wait last reported ("" while not waiting)
  void note_wait(const Pose2& pose, double t_s, const char* reason);
  // e.frontiers and the per-status counts of frontiers_ an event carries (a goal event counts
  // its Chosen frontier among the candidates).
  void count_statuses(FrontierEvent& e, bool chosen_is_candidate) const;

  // Working buffers of the internals (speed only: no state of the exploration).
  Grid<std::uint8_t> inflate_in_, inflate_out_;  ///< rebuild_costs' window and its costs
  planning::InflationScratch inflate_scratch_;
  // is_frontier's cache: 1 where frontier_rule holds; refreshed around every changed cell.
  Grid<std::uint8_t> frontier_;
  void refresh_frontier(int x0, int y0, int x1, int y1);  ///< cells [x0, x1) x [y0, y1)
  struct ChangedRow {
    int y, x0, x1;  ///< working row and its changed columns [x0, x1]
  };
  std::vector<ChangedRow> changed_rows_;  ///< sync_map's, kept for its capacity
};

}  // namespace swarmmap::explore
